#pragma once
// The options of study 4 (segment-entropy): every configuration key is a field here, declared
// once in options.cpp with its doc and range; its default is the field's initial value.
#include <string>
#include <vector>

#include "recorded/recorded_scenes.hpp"
#include "tabletop/core/options.hpp"
#include "tabletop/learn/svm.hpp"
#include "tabletop/segment/dialog.hpp"
#include "tabletop/segment/entropy_features.hpp"
#include "tabletop/segment/hypotheses.hpp"
#include "tabletop/segment/resegment.hpp"

namespace tabletop::studies::segment_entropy {

/// Where the scenes come from: the synthetic coloured table tops, or recorded clouds.
const std::vector<std::string>& source_names();  // synthetic, mosd, ycb_video
/// The repair methods of the method table (methods.cpp), in its order.
const std::vector<std::string>& repair_names();  // none, clicks, dialog

struct SceneOptions {
  int min_objects = 2;
  int max_objects = 4;
  std::vector<std::string> placements{"next_to", "in_front_of", "on_top_of"};
  double max_gap_m = 0.004;
  bool similar_colours = false;
  double similar_hue_deg = 20;
  double texture_deg = 10;
  double hue_noise_deg = 3;
};

struct CameraOptions {
  int width = 320;  // pixels of a crop of the 525 px focal-length camera
  int height = 240;
  double disparity_noise_px = 0.3;
};

struct SegmentationOptions {
  double plane_inlier_m = 0.02;  // support plane RANSAC inlier distance (2 x the depth noise)
  double min_height_m = 0.02;    // points this far above the plane are object points
  double max_height_m = 0.6;
  segment::ClusterParams cluster{.tolerance_m = 0.02};  // 2 x the depth noise at 1.2 m
  double touch_distance_m = 0.02;  // objects closer than this touch: the cluster tolerance
};

struct RecordedOptions {
  recorded::Folder mosd;                    // recorded.dir, recorded.max_scenes: the mOSD clouds
  std::string ycb_video_dir = "ycb_video";  // frames/ and models/ under it
  int stride = 2;                           // every stride-th pixel in u and v
};

struct DetectionOptions {
  int train_per_class = 25;
  int splits = 5;
  int min_test_per_class = 5;  // a transfer's test set needs this many of each class
  learn::SvmGridParams svm{.log2_c = {-1, 1, 3, 5, 7, 9, 11}, .log2_gamma = {-7, -5, -3, -1, 1, 3}};
};

struct RepairOptions {
  std::vector<std::string> methods = repair_names();
  int training_scenes = 12;      // synthetic scenes whose segments train the ranking classifier
  double click_radius_m = 0.02;  // the mouse-click baseline's seed balls
  segment::DialogParams dialog;
  segment::OracleParams oracle;  // its seed is replaced per scene
};

struct Options {
  std::vector<std::string> sources{"synthetic"};
  int scenes = 40;             // synthetic scenes (each source's recorded scenes: all found)
  int alone_orientations = 8;  // each synthetic object also alone in this many orientations
  SceneOptions scene;
  CameraOptions camera;
  SegmentationOptions segmentation;
  segment::PurityParams purity;
  segment::EntropyParams features;
  RecordedOptions recorded;
  DetectionOptions detection;
  RepairOptions repair;
  int example_scene = 0;  // the scene whose repair is drawn and whose transcript is shown
};

const OptionSchema<Options>& options();
/// Cross-key checks (Params::fail naming the key).
void check(const Options& o, const Params& p);

}  // namespace tabletop::studies::segment_entropy
