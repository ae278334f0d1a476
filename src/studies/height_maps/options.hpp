#pragma once
// The options of study 3 (height-maps): every configuration key is a field here, declared once
// in options.cpp with its doc and range; its default is the field's initial value.
#include <cstdint>
#include <string>
#include <vector>

#include "recorded/recorded_scenes.hpp"
#include "tabletop/core/options.hpp"
#include "tabletop/explore/roadmap.hpp"
#include "tabletop/maps/height_map.hpp"
#include "tabletop/synth/stereo_camera.hpp"

namespace tabletop::studies::height_maps {

enum class Source { kSynthetic, kRecorded };
/// prediction: every method predicts the camera's map once (the prediction study);
/// exploration: the map is explored by haptic height measurements chosen by the roadmap planner
/// with U3, and every method re-predicts every `exploration.every` measurements.
enum class Mode { kPrediction, kExploration };

/// The names of the predictors of the method table (methods.cpp), in its order.
const std::vector<std::string>& method_names();

struct SceneOptions {
  double table_size_m = 1.0;  // side of the square table [m]
  int objects = 10;           // boxes and cylinders, overlaps allowed
  double p_cylinder = 0.5;
};

struct CameraOptions {
  int observations = 3;  // each fixating a random object
  synth::StereoParams stereo;
  int cloud_stride = 1;  // every k-th pixel in both directions (1: the protocol's dense stereo)
};

struct FusionOptions {
  double sigma1_m = 0.01;  // stereo height std at cost 1
  std::vector<std::string> recognition{"without", "with"};
  double sigma2_m = 0.01;            // recognition height std scale
  double footprint_sigma_m = 0.005;  // std of the recognition footprint's blur
  double occupied_height_m = 0.01;   // a fused height above this counts as occupied (sampling)
};

struct GpOptions {
  std::vector<std::string> methods = method_names();
  int free_samples = 600;
  int occupied_samples = 400;
  double init_length_scale_m = 0.05;
  double init_signal_std_m = 0.1;
  double init_noise_std_m = 0.01;
  int max_iterations = 50;
  double compact_support_factor = 3.0;  // in learned SE length scales
  double grid_spacing = 1.0;            // fitc_grid: inducing spacing in learned length scales
  int grid_max_per_axis = 50;
  bool compact_variance = true;
};

struct RecordedOptions {
  recorded::Folder folder;  // recorded.max_scenes 0 (all), as in every study
  double cell_size_m = 0.005;
  int folds = 5;
  maps::VirtualViews shadow;  // the occlusion-shaped hold-out's virtual cameras
  double plane_inlier_distance_m = 0.01;
};

/// Height maps over exploration time (study 2's planner on study 3's maps).
struct ExplorationOptions {
  int budget = 300;                // haptic height measurements per trial
  int every = 50;                  // re-predict every this many measurements
  double haptic_std_m = 0.002;     // R3 = haptic_std_m^2: the arm's kinematics, about 2 mm
  explore::RoadmapParams roadmap;  // U3 (the utility is not a choice here)
};

struct Options {
  Source source = Source::kSynthetic;
  Mode mode = Mode::kPrediction;
  int scenes = 50;
  SceneOptions scene;
  std::vector<std::int64_t> resolutions{250, 500};
  CameraOptions camera;
  maps::VoxelVoteParams votes{.max_height_m = 0.4};
  FusionOptions fusion;
  GpOptions gp;
  int example_scene = 0;
  RecordedOptions recorded;
  ExplorationOptions exploration;
};

const OptionSchema<Options>& options();
/// Cross-key checks (Params::fail naming the key).
void check(const Options& o, const Params& p);

}  // namespace tabletop::studies::height_maps
