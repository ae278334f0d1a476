#pragma once
// The scenes of study 4 as the robot sees them: coloured points in the table frame of the
// support plane it fitted, with every point's true object, from the synthetic coloured table
// tops (rendered by study 3's stereo head) or from recorded clouds (mOSD, YCB-Video).
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "segment_entropy/options.hpp"
#include "tabletop/core/image.hpp"
#include "tabletop/synth/coloured_scene.hpp"

namespace tabletop::studies::segment_entropy {

struct SceneData {
  std::string name;
  std::vector<Eigen::Vector3f> points;  // finite points, the fitted table frame (z up) [m]
  std::vector<Rgb> colours;
  std::vector<int> object;    // per point: its object (>= 0), -1 table or none
  std::vector<int> pixel;     // per point: its image index v * width + u
  int width = 0, height = 0;  // the image the points came from
  Eigen::Vector3d camera = Eigen::Vector3d::Zero();  // camera centre, table frame [m]
  std::vector<int> above;                            // indices of the points above the table
  // Pairs of objects whose points come within the touch distance (their union: incorrect).
  std::vector<std::pair<int, int>> touching;
};

/// The stereo head's image of a coloured scene (its stereo noise and colour draws seeded by
/// `render_seed`), fixating the objects' mean centre; the table fitted to the points, the points
/// above it found, the touching pairs of objects from the points.
SceneData render_scene(const synth::ColouredScene& scene, const Options& o,
                       std::uint64_t render_seed, const std::string& name);

/// The objects as the segmenter can see them: each point's object where the point is above the
/// table (SceneData::above), -1 elsewhere. The purity rule and the scripted person judge a
/// hypothesis against these, so an object's coverage counts only points a segment can hold.
std::vector<int> seen_objects(const SceneData& s);

/// A synthetic scene's geometry and colours: scene i of the stream `stream` ("scene",
/// "training").
synth::ColouredScene synthetic_scene(const Options& o, std::uint64_t seed,
                                     const std::string& stream, std::size_t i);

/// A labelled, coloured mOSD cloud (label 10 k + j: object k; 1-9 table). DataError naming the
/// file without labels or colours.
SceneData mosd_scene(const std::filesystem::path& file, const Options& o, std::uint64_t seed);

/// A YCB-Video frame: the depth back-projected with the intrinsics, colours from the colour
/// image, each pixel's object from the label image. DataError naming the file.
SceneData ycb_video_scene(const std::filesystem::path& dir, const std::string& id, const Options& o,
                          std::uint64_t seed);

}  // namespace tabletop::studies::segment_entropy
