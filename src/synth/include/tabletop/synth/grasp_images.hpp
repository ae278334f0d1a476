#pragma once
// Synthetic labelled grasp images (study 7, after Saxena et al.'s rendered set): procedural
// meshes of the thesis's 8 object classes, each face marked when it belongs to the class's grasp
// region, rendered by a z-buffer rasteriser in a random pose, scale, lighting, texture and
// background at 640 x 480, with the object mask and the visible grasp region as labels.
#include <cstdint>
#include <string>
#include <vector>

#include "tabletop/core/image.hpp"
#include "tabletop/core/mesh.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/synth/stereo_camera.hpp"

namespace tabletop::synth {

enum class GraspClass { kBook, kCerealBowl, kEraser, kMartiniGlass, kCup, kPencil, kMug, kStapler };
/// "book", "cereal_bowl", "eraser", "martini_glass", "cup", "pencil", "mug", "stapler".
const std::vector<std::string>& grasp_class_names();
/// The class of a name; std::invalid_argument listing the names otherwise.
GraspClass grasp_class(const std::string& name);

struct LabelledMesh {
  TriangleMesh mesh;                     // object frame, resting on z = 0, metres
  std::vector<std::uint8_t> grasp_face;  // per face: 1 in the grasp region
};

/// The class's mesh with its dimensions jittered by up to +-`jitter` (relative, from rng) and
/// its grasp region from the geometry: pencil - the middle third of its length; mug and cup -
/// the handle (faces outside the body's radius); martini glass - the stem; eraser - the middle
/// third of its two long sides; book (lying) - the middle half of each of its four sides (an edge
/// to pinch); cereal bowl - the outside of the rim band (the top fifth); stapler - the back half of
/// the top of its arm.
LabelledMesh grasp_class_mesh(GraspClass c, double jitter, Rng& rng);

/// Flat-shaded appearance of one rendering.
struct Appearance {
  Eigen::Vector3d object_rgb{180, 60, 40};  // base colour, 0..255
  Eigen::Vector3d stripe_rgb{200, 200, 200};
  double stripe_period_m = 0.02;  // texture: stripes along the object's z (0: none)
  double stripe_fraction = 0;     // of each period in stripe colour
  Eigen::Vector3d light_camera{-0.3, -0.5, -0.8};  // direction *towards* the light, camera frame
  double ambient = 0.35;
  Eigen::Vector3d background_top{90, 90, 100}, background_bottom{140, 130, 120};
  double pixel_noise = 0;  // Gaussian per channel (0..255 units)
};

struct Rendering {
  RgbImage image;
  Mask object;         // pixels showing the object
  Mask grasp;          // pixels showing the object's grasp region (a subset of object)
  Grid2<float> depth;  // along the optical axis [m]; +inf where no object
};

/// Renders `object` (object frame) placed by `table_from_object` for the camera: one sample per
/// pixel centre, nearest face wins (z-buffer), Lambert shading with the face normal facing the
/// camera. Throws std::invalid_argument for a mesh failing check_mesh, a grasp_face of another
/// size, or invalid intrinsics.
Rendering render_labelled(const LabelledMesh& object, const Eigen::Isometry3d& table_from_object,
                          const CameraPose& camera, const PinholeIntrinsics& intrinsics,
                          const Appearance& appearance, Rng& rng);

struct GraspImageParams {
  PinholeIntrinsics intrinsics;                           // 640 x 480
  double distance_min_m = 0.35, distance_max_m = 0.6;     // camera to object
  double elevation_min_deg = 20, elevation_max_deg = 70;  // camera above the table
  double tilt_max_deg = 15;  // random tilt of the object about a horizontal axis
  double size_jitter = 0.15;
  double pixel_noise = 4;
};

/// One random labelled image of the class: mesh jitter, yaw, tilt, camera distance and
/// elevation, light direction, colours, stripes and background from rng.
Rendering random_grasp_image(GraspClass c, const GraspImageParams& params, Rng& rng);

}  // namespace tabletop::synth
