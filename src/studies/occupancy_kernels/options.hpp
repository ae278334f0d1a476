#pragma once
// The options of study 1 (occupancy-kernels): every configuration key is a field here, declared
// once in options.cpp with its doc and range; its default is the field's initial value.
#include <cstdint>
#include <string>
#include <vector>

#include "grid_scenes/grid_scenes.hpp"
#include "grid_scenes/recorded_grid.hpp"
#include "recorded/recorded_scenes.hpp"
#include "tabletop/core/options.hpp"
#include "tabletop/gp/classifier.hpp"
#include "tabletop/gp/kernels.hpp"
#include "tabletop/maps/cloud_grid.hpp"
#include "tabletop/maps/occupancy_grid.hpp"
#include "tabletop/synth/scene2d.hpp"

namespace tabletop::studies::occupancy_kernels {

enum class Source { kSynthetic, kRecorded };

struct GpOptions {
  std::vector<std::string> kernels = gp::kernel_names();
  std::string likelihood = "probit";  // probit | logistic
  std::vector<std::int64_t> free_samples{200, 400, 600, 800};
  int max_occupied_samples = 200;
  std::string sampling = "confidence";  // confidence (weights |p - 0.5|) | uniform
  gp::HyperFitOptions fit;              // optimise, max_iterations
  gp::KernelInit init;                  // initial hyperparameters [cells]
};

struct EvalOptions {
  int roc_points = 101;  // false-positive rates at which each ROC curve is sampled
  int example_scene = 0;
  std::string example_cloud;  // recorded: the map figure's cloud (file name; empty: the first)
  std::string example_kernel = "SEARD";
  std::int64_t example_free_samples = 400;
};

struct RecordedOptions {
  recorded::Folder folder;
  maps::CloudGridParams grid{.max_cells_per_side = 300};
  double plane_inlier_distance_m = 0.01;
  int folds = 5;
  maps::VirtualViews shadow;      // the occlusion-shaped hold-out's virtual cameras
  double p_point_occupied = 0.7;  // evidence of one object point for its cell
  double p_point_free = 0.4;      // evidence of one table point
};

struct Options {
  Source source = Source::kSynthetic;
  int scenes = 100;
  synth::Scene2DParams scene;
  grid_scenes::CameraOptions camera;
  GpOptions gp;
  EvalOptions eval;
  RecordedOptions recorded;
};

const OptionSchema<Options>& options();
/// Cross-key checks (Params::fail naming the key).
void check(const Options& o, const Params& p);

/// The (kernel, free samples) of the example figure: the configured ones when run, else the
/// first of each list.
std::string example_kernel(const Options& o);
std::int64_t example_free_samples(const Options& o);

}  // namespace tabletop::studies::occupancy_kernels
