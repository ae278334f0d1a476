// Study 5's code without the CLI: options, the meshing method table, the trial grid, and the
// aggregation on a hand-made trial table.
#include <gtest/gtest.h>

#include "shape_completion/aggregate.hpp"
#include "shape_completion/methods.hpp"
#include "shape_completion/options.hpp"
#include "shape_completion/plan.hpp"
#include "tabletop/core/error.hpp"

namespace tabletop::studies::shape_completion {
namespace {

Params resolve(const std::string& yaml) {
  return resolve_params_text(options().params(), yaml, "test.yaml", {});
}

TEST(ShapeCompletionOptions, ParseIntoTheTypedStruct) {
  const Options d = options().parse(resolve("orientations_deg: [0]\n"));
  EXPECT_EQ(d.objects, objects::catalogue());   // every catalogued object by default
  EXPECT_EQ(d.completion.symmetry.shifts, 33);  // the studies' default, not the module's 21
  EXPECT_EQ(d.completion.symmetry.max_shift_m, 0.08);
  const Options o = options().parse(
      resolve("objects: [can, mug]\ndelaunay:\n  back: table\nmesh:\n  outlier_k: 8\n"
              "view:\n  disparity_noise_px: 0.5\n"));
  EXPECT_EQ(o.objects, (std::vector<std::string>{"can", "mug"}));
  EXPECT_EQ(o.delaunay.back, shape::DelaunayBack::kTable);
  EXPECT_EQ(o.completion.outlier_k, 8);
  EXPECT_EQ(o.view.stereo.disparity_noise_px, 0.5);
  // The example view is named; a name that is not listed fails when the plan is made.
  const Params bad = resolve("objects: [can]\neval:\n  example_object: mug\n");
  try {
    make_plan(options().parse(bad), bad, {});
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "test.yaml:3: eval.example_object: 'mug' is not in objects (can)");
  }
  const Params angle =
      resolve("objects: [can]\norientations_deg: [0, 90]\neval:\n  example_orientation_deg: 45\n");
  try {
    make_plan(options().parse(angle), angle, {});
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "test.yaml:4: eval.example_orientation_deg: '45' is not in orientations_deg (0, 90)");
  }
}

TEST(ShapeCompletionMethods, DelaunayThenPoissonByDepthAndPlausibility) {
  Options o;
  o.mesh.poisson_depths = {5, 7};
  std::vector<std::string> names;
  for (const auto& m : meshers(o)) names.push_back(m.name + (m.completed ? "*" : ""));
  EXPECT_EQ(names, (std::vector<std::string>{"delaunay", "poisson5*", "poisson5_plaus*",
                                             "poisson7*", "poisson7_plaus*"}));
}

TEST(ShapeCompletionPlan, TheGridIsObjectsByOrientations) {
  const Params p = resolve("objects: [box_tea, can]\norientations_deg: [0, 90, 180]\n");
  const auto plan = make_plan(options().parse(p), p, {});
  ASSERT_EQ(plan->num_trials(), 6u);
  EXPECT_EQ(plan->key_columns(), (std::vector<std::string>{"object", "orientation_deg"}));
  EXPECT_EQ(plan->trial_key(4), (std::vector<Cell>{std::string("can"), 90.0}));
  EXPECT_EQ(plan->inner_key_columns(), (std::vector<std::string>{"search", "method"}));
  EXPECT_FALSE(plan->thread_safe());  // PCL's Poisson: worker processes
}

TEST(ShapeCompletionAggregate, HandMadeTrialsGiveHandComputedTables) {
  harness::TrialTables tt;
  tt.trials = Table(std::vector<std::string>{
      "trial", "object", "orientation_deg", "search", "method", "status", "error", "mesh_status",
      "faces", "dev_median_m", "dev_mean_m", "dev_q3_m", "dev_max_m", "dev_median_norm",
      "plausibility", "centroid_error_pct", "bbox_diagonal_m"});
  auto add = [&](std::int64_t trial, const char* search, const char* method, const char* mesh,
                 Cell faces, Cell dev, Cell cen) {
    tt.trials.add({{"trial", trial},
                   {"object", std::string("can")},
                   {"orientation_deg", 90 * trial},
                   {"search", std::string(search)},
                   {"method", std::string(method)},
                   {"status", std::string("ok")},
                   {"mesh_status", std::string(mesh)},
                   {"faces", faces},
                   {"dev_median_m", dev},
                   {"centroid_error_pct", cen},
                   {"bbox_diagonal_m", 0.2}});
  };
  for (std::int64_t v : {0, 1}) {
    add(v, "none", "cloud", "ok", Cell{}, Cell{}, 10.0);
    add(v, "none", "delaunay", "ok", std::int64_t{100}, 0.010 + 0.002 * v, 5.0);
    add(v, "shift", "poisson5", v ? "empty_reconstruction" : "ok", std::int64_t{300},
        v ? Cell{} : Cell{0.003}, v ? Cell{} : Cell{2.0});
  }
  Options o;
  o.mesh.poisson_depths = {5};
  const harness::Aggregation agg = aggregate(o, tt);
  const Table& summary = agg.tables[0].table;
  ASSERT_EQ(summary.size(), 3u);  // none/cloud, none/delaunay, shift/poisson5
  EXPECT_EQ(summary.text(1, "method"), "delaunay");
  EXPECT_NEAR(*summary.number(1, "median_dev_mm_mean"), 11.0, 1e-12);
  EXPECT_EQ(*summary.number(2, "meshes"), 2);
  EXPECT_EQ(*summary.number(2, "empty"), 1);  // the empty reconstruction
  EXPECT_NEAR(*summary.number(2, "median_dev_mm_mean"), 3.0, 1e-12);
  const Table& panels = agg.tables[1].table;
  EXPECT_EQ(panels.size(), 6u);  // every row, in the shift panel
  const Table& faces = agg.tables[3].table;
  ASSERT_EQ(faces.size(), 2u);  // delaunay and poisson5; the cloud has no faces
  EXPECT_EQ(*faces.number(0, "mean"), 100.0);
  EXPECT_EQ(*faces.number(1, "n"), 1);
  const Table& fit = agg.tables[4].table;
  ASSERT_EQ(fit.size(), 1u);
  EXPECT_EQ(fit.text(0, "status"), "too_few_points");  // no plausibility column values
}

}  // namespace
}  // namespace tabletop::studies::shape_completion
