#pragma once
// The template study's options: every configuration key is a field here, declared once in
// options.cpp with its doc and range; its default is the field's initial value. Trial code
// reads these fields, never parameter strings.
#include <string>
#include <vector>

#include "tabletop/core/options.hpp"

namespace tabletop::studies::example {

/// The names of the method table (methods.cpp), in its order: the default of `methods`.
const std::vector<std::string>& method_names();

struct ProfileOptions {
  int cells = 100;  // along the 1 m line
  int boxes = 3;    // per scene
  double max_height_m = 0.2;
};

struct Options {
  int scenes = 20;
  ProfileOptions profile;
  std::vector<double> camera_heights_m{0.3, 0.6};  // a factor of the trial grid
  double noise_m = 0.005;                          // std of the height measurements
  std::vector<std::string> methods = method_names();
};

const OptionSchema<Options>& options();
/// Cross-key checks, reported through Params::fail naming the key.
void check(const Options& o, const Params& p);

}  // namespace tabletop::studies::example
