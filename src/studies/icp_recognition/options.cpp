#include "icp_recognition/options.hpp"

namespace tabletop::studies::icp_recognition {
namespace {

using O = Options;

void declare(OptionSchema<O>& s) {
  s.add_enum("source", {{"synthetic", Source::kSynthetic}, {"recorded", Source::kRecorded}},
             "Views: study 5's synthetic views of `objects`, or the recorded YCB-Video frames "
             "(real RGB-D views with ground-truth poses; every labelled object is a view).",
             &O::source);
  s.when("source", "synthetic", [&] {
    objects::add_objects_key(s, &O::objects);
    s.add("orientations_deg", {-360, 360},
          "Turns of each object about the vertical (study 5's views); 0 puts its longest "
          "footprint axis parallel to the image plane.",
          &O::orientations_deg);
    objects::add_view_keys(s, &O::view);
    s.add("model.points", {10, 1000000},
          "Points sampled uniformly (by area) on each model's mesh: the model database.",
          &O::model_points);
  });
  s.when("source", "recorded", [&] { objects::add_real_view_keys(s, &O::recorded); });
  s.add_choice("symmetry.search", {"shift", "shift_orientation"},
               "The symmetry search that completes the cloud: shift only, or shift and "
               "orientation.",
               &O::search);
  objects::add_completion_keys(s, "completion.", &O::completion);
  s.add_choice("targets", target_names(),
               "Registration targets: the original cloud (after outlier removal), the "
               "completed cloud, and the completed cloud weighted by plausibility "
               "(weighted ICP).",
               &O::targets);
  s.add("icp.data_points", {0, 10000000},
        "Target points used per registration: a seeded uniform subset, the same for the "
        "completed and weighted targets (0: all).",
        &O::data_points);
  using I = registration::IcpParams;
  s.add("icp.max_iterations", {1, 100000}, "ICP iterations at most.", &O::icp, &I::max_iterations);
  s.add("icp.relative_tolerance", {0.0, 1.0},
        "ICP stops when an iteration lowers the (weighted) mean squared error by less than this "
        "fraction.",
        &O::icp, &I::relative_tolerance);
  s.add("init.yaw_deg", {-360, 360},
        "Initial-pose conditions: the true pose turned by these angles about the vertical "
        "through the object (0: the true pose; the thesis: 0, +45, -45).",
        &O::init_yaw_deg);
  s.add("recognition",
        "Register every model of the database from each condition and recognise by the lowest "
        "error (eq. 7.6); false: the true model only.",
        &O::recognition);
  using W = SweepOptions;
  s.add("sweep.run",
        "Also register the true model from a sweep of initial poses (the convergence basin).",
        &O::sweep, &W::run);
  s.when("sweep.run", "true", [&] {
    s.add("sweep.yaw_deg", {-360, 360},
          "Convergence basin: initial yaw offsets of the true model [deg].", &O::sweep,
          &W::yaw_deg);
    s.add("sweep.shift_m", {0.0, 1.0},
          "Convergence basin: initial horizontal shifts [m], in a seeded random direction per "
          "trial and sweep pose.",
          &O::sweep, &W::shift_m);
  });
  s.add("output.write_clouds",
        "Write each view's completed cloud as clouds/<object>_<view>.csv (table frame, metres: "
        "x, y, z, kind = original or mirrored, plausibility) and its true pose as "
        "clouds/<object>_<view>_truth.txt (4 x 4, model to table).",
        &O::write_clouds);
  s.add("eval.success_adds", {0.0, 10.0},
        "A pose is correct when its ADD-S (ADD for the ADD criterion) is below this fraction of "
        "the model's bounding-box diagonal: Hinterstoisser et al.'s criterion with the box's "
        "diagonal for the object's diameter (the same for a box, larger for a cylinder: "
        "sqrt(h^2 + 8 r^2) against sqrt(h^2 + 4 r^2)).",
        &O::success_adds);
}

}  // namespace

const OptionSchema<Options>& options() { return declared_once(&declare); }

void check(const Options& o, const Params& p) { objects::check_completion_keys(o.completion, p); }

}  // namespace tabletop::studies::icp_recognition
