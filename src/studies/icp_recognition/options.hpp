#pragma once
// The options of study 6 (icp-recognition): every configuration key is a field here, declared
// once in options.cpp with its doc and range; its default is the field's initial value.
#include <string>
#include <vector>

#include "objects/object_views.hpp"
#include "objects/real_views.hpp"
#include "tabletop/core/options.hpp"
#include "tabletop/registration/icp.hpp"
#include "tabletop/shape/completion.hpp"
#include "tabletop/synth/object_view.hpp"

namespace tabletop::studies::icp_recognition {

enum class Source { kSynthetic, kRecorded };

/// The names of the registration targets of the method table (methods.cpp), in its order.
const std::vector<std::string>& target_names();

struct SweepOptions {
  bool run = false;  // the convergence basin of the true model
  std::vector<double> yaw_deg{-180, -150, -120, -90, -60, -30, 30, 60, 90, 120, 150, 180};
  std::vector<double> shift_m{0.0, 0.02, 0.05};
};

struct Options {
  Source source = Source::kSynthetic;
  std::vector<std::string> objects = objects::catalogue();  // names or mesh paths
  std::vector<double> orientations_deg{0, 45, 90, 135, 180, 225, 270, 315};
  synth::ObjectViewParams view;
  int model_points = 2000;  // uniform samples of each model's mesh
  objects::RealViewOptions recorded;
  std::string search = "shift_orientation";
  shape::CompletionParams completion = objects::default_completion();
  std::vector<std::string> targets = target_names();
  int data_points = 1000;  // target points per registration (0: all)
  registration::IcpParams icp;
  std::vector<double> init_yaw_deg{0, 45, -45};
  bool recognition = true;
  SweepOptions sweep;
  bool write_clouds = false;
  double success_adds = 0.1;  // a pose is correct with ADD-S below this fraction of the diagonal
};

const OptionSchema<Options>& options();
/// Cross-key checks beyond each key's range (symmetry.plaus_max above 0.5).
void check(const Options& o, const Params& p);

}  // namespace tabletop::studies::icp_recognition
