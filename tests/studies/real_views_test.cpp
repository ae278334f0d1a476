// The real views of studies 5 and 6 (studies/objects/real_views) on the YCB-Video frames: the
// table frame puts every object on the table at its annotated pose, and the symmetry search kept
// to the seen footprint completes the foam brick inside the brick, where the unrestricted search
// mirrors it out of YCB-Video's narrow image.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>

#include "../data_root.hpp"
#include "objects/object_views.hpp"
#include "objects/real_views.hpp"
#include "shape_completion/options.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/mesh.hpp"
#include "tabletop/core/options.hpp"
#include "tabletop/shape/completion.hpp"
#include "tabletop/shape/mesh_deviation.hpp"

namespace tabletop::studies::objects {
namespace {

namespace fs = std::filesystem;

struct Loaded {
  RealViews views;
  bool ok = false;
};

Loaded load_views() {
  Loaded l;
  const fs::path root = tabletop::testing::test_data_root();
  if (!fs::exists(root / "ycb_video/frames")) return l;
  harness::RunEnv env;
  env.data_root = root;
  const Params p;
  l.views = read_real_views(RealViewOptions{}, env, p);
  l.ok = true;
  return l;
}

// The share of points whose table projection lies within `tol` of a model point's projection:
// inside the object's true footprint (the model points cover its top, sides and bottom).
double share_in_footprint(const std::vector<Eigen::Vector3d>& pts,
                          const std::vector<Eigen::Vector3d>& model, double tol) {
  std::size_t in = 0;
  for (const auto& q : pts) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& m : model) best = std::min(best, (q - m).head<2>().squaredNorm());
    in += best <= tol * tol;
  }
  return pts.empty() ? 0.0 : static_cast<double>(in) / static_cast<double>(pts.size());
}

std::size_t view_of(const RealViews& v, const std::string& model) {
  for (std::size_t i = 0; i < v.views.size(); ++i)
    if (v.frames[v.views[i].first].objects[v.views[i].second].model == model) return i;
  ADD_FAILURE() << "no view of " << model;
  return 0;
}

TEST(RealViews, EveryObjectStandsOnItsTablePlaneAtItsPose) {
  const Loaded l = load_views();
  if (!l.ok) GTEST_SKIP() << "recorded data absent; set TABLETOP_DATA";
  ASSERT_EQ(l.views.views.size(), 7u);  // 3 + 4 labelled objects
  EXPECT_EQ(real_view_grid(l.views).size(), 7u);
  for (std::size_t i = 0; i < l.views.views.size(); ++i) {
    const RealView rv = prepare_real_view(l.views, i, 0.01, 1);
    ASSERT_EQ(rv.status, "ok") << rv.error;
    // Nearly every seen point is above the table and near the annotated model.
    std::vector<Eigen::Vector3d> model;
    for (const auto& q : l.views.model_points[rv.model]) model.push_back(rv.truth * q);
    std::size_t below = 0;
    for (const auto& q : rv.cloud) below += q.z() < -0.005;
    EXPECT_LT(below, rv.cloud.size() / 50) << l.views.model_names[rv.model];
    EXPECT_GT(share_in_footprint(rv.cloud, model, 0.01), 0.95) << l.views.model_names[rv.model];
    // The eye is the camera centre: the depth of the cloud's points is positive in its frame.
    const Eigen::Vector3d in_camera = rv.geom.camera_from_table * rv.cloud.front();
    EXPECT_GT(in_camera.z(), 0.2);
  }
}

TEST(RealViews, TheFootprintSearchKeepsTheFoamBrickInsideItsFootprint) {
  const Loaded l = load_views();
  if (!l.ok) GTEST_SKIP() << "recorded data absent; set TABLETOP_DATA";
  const std::size_t i = view_of(l.views, "061_foam_brick");
  const RealView rv = prepare_real_view(l.views, i, 0.01, 1);
  ASSERT_EQ(rv.status, "ok") << rv.error;
  std::vector<Eigen::Vector3d> model;
  for (const auto& q : l.views.model_points[rv.model]) model.push_back(rv.truth * q);
  shape::CompletionParams cp = default_completion();
  cp.symmetry.shift_only = true;
  auto mirrored_share = [&](bool within) {
    cp.symmetry.within_footprint = within;
    const shape::Completion c =
        shape::complete_by_symmetry(rv.cloud, rv.geom, rv.table_from_camera.translation(), cp);
    EXPECT_EQ(c.status, "ok");
    const std::vector<Eigen::Vector3d> mirrored(c.points.begin() + c.original.size(),
                                                c.points.end());
    EXPECT_GT(mirrored.size(), 1000u);
    return share_in_footprint(mirrored, model, 0.01);
  };
  // Kept to the footprint, the mirrored half lands on the brick (its unseen back) ...
  EXPECT_GT(mirrored_share(true), 0.9);
  // ... while the unrestricted search's best plane (8 cm off, at the edge of the range) mirrors
  // it beside the brick, out of the image: the failure the restriction removes.
  EXPECT_LT(mirrored_share(false), 0.2);
}

}  // namespace
}  // namespace tabletop::studies::objects

namespace tabletop::studies::objects {
namespace {

// YCB-Video's models are point samples: the catalogue meshes them by Poisson with outward
// normals. For convex ones (cans, boxes, a bottle) the mesh passes through the samples, does not
// bulge past them, and encloses the volume of the shape they outline.
TEST(YcbVideoObjects, TheModelSamplesAreMeshedThroughThemselves) {
  const fs::path root = tabletop::testing::test_data_root();
  if (!fs::exists(root / "ycb_video/models"))
    GTEST_SKIP() << "recorded data absent; set TABLETOP_DATA";
  harness::RunEnv env;
  env.data_root = root;
  const Params p;
  const std::map<std::string, double> hull_cm3{{"002_master_chef_can", 1126.5},
                                               {"003_cracker_box", 2291.8},
                                               {"005_tomato_soup_can", 352.3},
                                               {"006_mustard_bottle", 692.6}};
  for (const auto& [name, unused] : hull_cm3) {
    const auto objs = load({"ycb_video/" + name}, env, p);
    ASSERT_EQ(objs.front().name, name);
    EXPECT_EQ(objs.front().source, "ycb_video");
    const TriangleMesh& m = objs.front().mesh;
    const auto pts = io::read_xyz_points(root / "ycb_video/models" / name / "points.xyz");
    const shape::DeviationStats d = shape::summarize_distances(shape::distances_to_mesh(pts, m));
    EXPECT_LT(d.median, 0.0005) << name;
    EXPECT_LT(d.max, 0.006) << name;
    Eigen::AlignedBox3d box;
    for (const auto& q : pts) box.extend(q);
    const Eigen::AlignedBox3d mb = bounding_box(m);
    EXPECT_LT((box.min() - mb.min()).maxCoeff(), 0.01) << name;
    EXPECT_LT((mb.max() - box.max()).maxCoeff(), 0.01) << name;
    // Inside the samples' convex hull (volumes by SciPy's ConvexHull: 1126.5, 2291.8, 352.3
    // and 692.6 cm^3), and for the convex can and box within 15% of it (recessed lids, rounded
    // edges); the bottle's shoulders and cap are concave.
    const double hull = hull_cm3.at(name) * 1e-6, v = signed_volume(m);
    EXPECT_LE(v, 1.01 * hull) << name;
    EXPECT_GE(v, (name == "006_mustard_bottle" ? 0.7 : 0.85) * hull) << name;
  }
  try {
    const Params bad = resolve_params_text(shape_completion::options().params(),
                                           "objects: [ycb_video/999_nothing]\n", "t.yaml", {});
    load({"ycb_video/999_nothing"}, env, bad);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("objects: 'ycb_video/999_nothing': no YCB-Video model"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace tabletop::studies::objects
