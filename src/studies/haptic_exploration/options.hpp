#pragma once
// The options of study 2 (haptic-exploration): every configuration key is a field here,
// declared once in options.cpp with its doc and range; its default is the field's initial
// value.
#include <cstdint>
#include <string>
#include <vector>

#include "grid_scenes/grid_scenes.hpp"
#include "grid_scenes/recorded_grid.hpp"
#include "tabletop/core/options.hpp"
#include "tabletop/explore/haptic_sensor.hpp"
#include "tabletop/explore/roadmap.hpp"
#include "tabletop/gp/classifier.hpp"
#include "tabletop/gp/kernels.hpp"
#include "tabletop/synth/scene2d.hpp"

namespace tabletop::studies::haptic_exploration {

/// The names of the strategy table (methods.cpp), in its order.
const std::vector<std::string>& strategy_names();

struct GpOptions {
  std::vector<std::string> kernels{"SE", "SEARD"};
  std::string likelihood = "probit";
  int free_samples = 400;  // camera training cells, as study 1
  int max_occupied_samples = 200;
  std::string sampling = "confidence";
  gp::HyperFitOptions fit;  // the one-off fit on the camera data
  gp::KernelInit init;
};

struct EvalOptions {
  int every = 10;  // steps between map scores
  std::vector<std::int64_t> report_steps{50, 100, 200, 300};
  int example_scene = 0;
  int frames = 10;  // map snapshots of the example scene (0: none)
};

enum class Source { kSynthetic, kRecorded };

/// The recorded table tops (mOSD clouds with object labels) and their grids. The cell is the
/// finger's width: the distal matrix is 6 taxels of 3.4 mm across, about 2 cm.
struct RecordedOptions {
  recorded::Folder folder;
  maps::CloudGridParams grid{.cell_size_m = 0.02, .max_cells_per_side = 300};
  double plane_inlier_distance_m = 0.01;
  double p_point_occupied = 0.7;  // study 1's evidence of one object point ...
  double p_point_free = 0.4;      // ... and of one table point
};

struct Options {
  Source source = Source::kSynthetic;
  int scenes = 100;
  synth::Scene2DParams scene;
  grid_scenes::CameraOptions camera;
  std::vector<std::string> strategies = strategy_names();
  std::vector<std::string> models{"og", "gp"};
  int budget = 300;  // measurement steps per trial
  explore::RoadmapParams roadmap;
  explore::HapticParams haptic;
  GpOptions gp;
  EvalOptions eval;
  RecordedOptions recorded;
};

const OptionSchema<Options>& options();
/// Cross-key checks (Params::fail naming the key).
void check(const Options& o, const Params& p);

}  // namespace tabletop::studies::haptic_exploration
