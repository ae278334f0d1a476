#include "example/options.hpp"

#include "tabletop/core/table.hpp"

namespace tabletop::studies::example {
namespace {

using O = Options;

void declare(OptionSchema<O>& s) {
  s.add("scenes", {1, 100000}, "Number of random profiles.", &O::scenes);
  using P = ProfileOptions;
  s.add("profile.cells", {4, 100000}, "Cells along the 1 m profile.", &O::profile, &P::cells);
  s.add("profile.boxes", {0, 100}, "Boxes on the table per profile.", &O::profile, &P::boxes);
  s.add("profile.max_height_m", {0.01, 1.0}, "Tallest box [m].", &O::profile, &P::max_height_m);
  s.add("camera_heights_m", {0.01, 10.0},
        "Heights of the camera 0.5 m left of the profile [m]: each a setting of the trial grid.",
        &O::camera_heights_m);
  s.add("noise_m", {0.0, 1.0}, "Std of the Gaussian noise of each seen height [m].", &O::noise_m);
  s.add_choice("methods", method_names(), "Predictors to compare.", &O::methods);
}

}  // namespace

const OptionSchema<Options>& options() { return declared_once(&declare); }

void check(const Options& o, const Params& p) {
  for (double z : o.camera_heights_m)
    if (z <= o.profile.max_height_m)
      p.fail("camera_heights_m", number_label(z) + " is not above profile.max_height_m (" +
                                     number_label(o.profile.max_height_m) + ")");
}

}  // namespace tabletop::studies::example
