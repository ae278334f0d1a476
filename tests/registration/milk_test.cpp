// ICP on a real Kinect scene: PCL's milk carton was cut out of the scene it is registered to, so
// its true pose there is the identity (../shared/data/pcl/).
#include <gtest/gtest.h>

#include <cmath>

#include "../data_root.hpp"
#include "tabletop/io/pcd.hpp"
#include "tabletop/registration/icp.hpp"

namespace tabletop::registration {
namespace {

namespace fs = std::filesystem;

std::vector<Eigen::Vector3d> finite(const io::PointCloud& c) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : c.points)
    if (p.allFinite()) out.push_back(p.cast<double>());
  return out;
}

TEST(IcpMilkScene, RecoversTheIdentityFromPerturbedStarts) {
  const fs::path dir = tabletop::testing::test_data_root() / "pcl";
  if (!fs::exists(dir / "milk.pcd"))
    GTEST_SKIP() << "recorded data absent (" << dir << "); set TABLETOP_DATA";
  const auto model = finite(io::read_pcd(dir / "milk.pcd"));
  const auto scene = finite(io::read_pcd(dir / "milk_cartoon_all_small_clorox.pcd"));
  ASSERT_GT(model.size(), 1000u);
  // The target: the scene's points within 5 mm of the carton at its true pose (the carton as a
  // perfect segmentation would give it: a real, partial, noisy Kinect view). Plain ICP pairs every
  // target point with a model point, so clutter in the target (the table under the carton) would
  // pull the pose; that is the completion study's concern, not this smoke test's.
  const ModelIndex index(model);
  Eigen::AlignedBox3d box;
  for (const auto& p : model) box.extend(p);
  std::vector<Eigen::Vector3d> target;
  for (const auto& p : scene)
    if (index.nearest(p).second < 0.005 * 0.005) target.push_back(p);
  ASSERT_GT(target.size(), model.size() / 2);
  const Eigen::Vector3d centre = box.center();
  for (const double deg : {-10.0, 10.0}) {
    // Turned about the carton's vertical (the camera's y axis, roughly) and shifted by 1 cm.
    Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
    start.linear() = Eigen::AngleAxisd(deg * 3.14159265358979 / 180, Eigen::Vector3d::UnitY())
                         .toRotationMatrix();
    start.translation() = centre - start.linear() * centre + Eigen::Vector3d(0.01, 0, 0);
    const IcpResult r = icp(index, target, {}, start, {.max_iterations = 200});
    const PoseError e = pose_error(index, r.pose, Eigen::Isometry3d::Identity());
    EXPECT_LT(e.rotation_rad * 180 / 3.14159265358979, 0.5) << deg;
    EXPECT_LT(e.translation_m, 0.002) << deg;
    EXPECT_LT(e.adds_m, 0.001) << deg;
  }
}

}  // namespace
}  // namespace tabletop::registration
