#include "tabletop/registration/icp.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>

namespace tabletop::registration {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Eigen::Vector3d> random_points(std::size_t n, std::mt19937& gen, double scale = 0.1) {
  std::uniform_real_distribution<double> u(-scale, scale);
  std::vector<Eigen::Vector3d> p(n);
  for (auto& q : p) q = {u(gen), u(gen), u(gen)};
  return p;
}

Eigen::Isometry3d pose(double angle_rad, const Eigen::Vector3d& axis, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
  T.translation() = t;
  return T;
}

// n points uniformly on the surface of an axis-aligned box of half sizes (a, b, c) (a != b != c:
// no symmetry but the box's own). Random, not a lattice: a lattice would give ICP exact local
// minima at whole-spacing slides along the faces.
std::vector<Eigen::Vector3d> box_surface(double a, double b, double c, std::size_t n,
                                         unsigned seed) {
  std::mt19937 gen(seed);
  const Eigen::Vector3d half(a, b, c);
  const double areas[3] = {b * c, c * a, a * b};  // faces normal to x, y, z (per side)
  std::discrete_distribution<int> face(
      {areas[0], areas[0], areas[1], areas[1], areas[2], areas[2]});
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Vector3d> p;
  for (std::size_t i = 0; i < n; ++i) {
    const int f = face(gen), axis = f / 2;
    Eigen::Vector3d q(u(gen) * a, u(gen) * b, u(gen) * c);
    q[axis] = (f % 2 ? 1 : -1) * half[axis];
    p.push_back(q);
  }
  return p;
}

std::vector<Eigen::Vector3d> moved(const Eigen::Isometry3d& T,
                                   const std::vector<Eigen::Vector3d>& p) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& q : p) out.push_back(T * q);
  return out;
}

TEST(WeightedRigidFit, MatchesEigenUmeyamaUnweighted) {
  std::mt19937 gen(1);
  const auto src = random_points(200, gen);
  const Eigen::Isometry3d T = pose(0.7, {1, 2, -0.5}, {0.1, -0.2, 0.05});
  std::normal_distribution<double> noise(0, 0.01);
  std::vector<Eigen::Vector3d> dst;
  for (const auto& q : src)
    dst.push_back(T * q + Eigen::Vector3d(noise(gen), noise(gen), noise(gen)));
  Eigen::Matrix3Xd s(3, src.size()), d(3, src.size());
  for (std::size_t i = 0; i < src.size(); ++i) s.col(i) = src[i], d.col(i) = dst[i];
  const Eigen::Matrix4d reference = Eigen::umeyama(s, d, /*with_scaling=*/false);
  const Eigen::Isometry3d fit = weighted_rigid_fit(src, dst, {});
  EXPECT_LT((fit.matrix() - reference).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(WeightedRigidFit, RecoversExactTransformWithAnyPositiveWeights) {
  std::mt19937 gen(2);
  const auto src = random_points(50, gen);
  const Eigen::Isometry3d T = pose(2.5, {0.3, -1, 0.2}, {1, 2, 3});
  std::uniform_real_distribution<double> w(0.1, 2.0);
  std::vector<double> weights(src.size());
  for (auto& x : weights) x = w(gen);
  const Eigen::Isometry3d fit = weighted_rigid_fit(src, moved(T, src), weights);
  EXPECT_LT((fit.matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(WeightedRigidFit, IntegerWeightsEqualDuplicatedPoints) {
  std::mt19937 gen(3);
  const auto src = random_points(30, gen);
  const auto dst = random_points(30, gen);  // no exact transform: the weights matter
  std::vector<double> weights;
  std::vector<Eigen::Vector3d> s2, d2;
  for (std::size_t i = 0; i < src.size(); ++i) {
    const int k = 1 + static_cast<int>(i % 3);
    weights.push_back(k);
    for (int j = 0; j < k; ++j) s2.push_back(src[i]), d2.push_back(dst[i]);
  }
  const Eigen::Isometry3d a = weighted_rigid_fit(src, dst, weights);
  const Eigen::Isometry3d b = weighted_rigid_fit(s2, d2, {});
  EXPECT_LT((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(WeightedRigidFit, ZeroWeightsIgnorePoints) {
  std::mt19937 gen(4);
  auto src = random_points(40, gen);
  const Eigen::Isometry3d T = pose(0.4, {0, 0, 1}, {0.05, 0, 0});
  auto dst = moved(T, src);
  std::vector<double> weights(src.size(), 1.0);
  for (std::size_t i = 0; i < 10; ++i) dst[i] += Eigen::Vector3d(1, -2, 3), weights[i] = 0;
  const Eigen::Isometry3d fit = weighted_rigid_fit(src, dst, weights);
  EXPECT_LT((fit.matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(WeightedRigidFit, ReflectionFixGivesTheBestRotation) {
  // The target is the source mirrored in a plane: the best orthogonal map is that reflection;
  // the fix must return a proper rotation no worse than any nearby rotation.
  std::mt19937 gen(5);
  const auto src = random_points(60, gen);
  std::vector<Eigen::Vector3d> dst;
  for (const auto& q : src) dst.emplace_back(-q.x(), q.y(), q.z());
  const Eigen::Isometry3d fit = weighted_rigid_fit(src, dst, {});
  EXPECT_NEAR(fit.linear().determinant(), 1.0, 1e-12);
  auto cost = [&](const Eigen::Isometry3d& T) {
    double c = 0;
    for (std::size_t i = 0; i < src.size(); ++i) c += (dst[i] - T * src[i]).squaredNorm();
    return c;
  };
  const double best = cost(fit);
  std::normal_distribution<double> n(0, 1);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Isometry3d perturbed =
        pose(0.05, {n(gen), n(gen), n(gen)}, 0.005 * Eigen::Vector3d(n(gen), n(gen), n(gen))) * fit;
    EXPECT_GE(cost(perturbed), best - 1e-12);
  }
}

TEST(ModelIndex, NearestMatchesBruteForce) {
  std::mt19937 gen(6);
  const auto model = random_points(500, gen);
  const ModelIndex index(model);
  for (const auto& q : random_points(200, gen, 0.15)) {
    double best = INFINITY;
    for (const auto& m : model) best = std::min(best, (m - q).squaredNorm());
    const auto [i, d2] = index.nearest(q);
    // The tree searches in float: the neighbour it finds is the nearest to float precision.
    EXPECT_NEAR(d2, best, 1e-7);
    EXPECT_DOUBLE_EQ(d2, (model[i] - q).squaredNorm());
  }
}

TEST(Icp, RecoversAKnownPoseOfAPartialNoiseFreeView) {
  const auto model = box_surface(0.06, 0.035, 0.02, 3000, 11);
  const ModelIndex index(model);
  // The data: the model's points with x > -0.02 (a partial view), moved by the true pose.
  const Eigen::Isometry3d truth = pose(0.3, {0.2, 0.1, 1}, {0.3, -0.1, 0.05});
  std::vector<Eigen::Vector3d> data;
  for (const auto& m : model)
    if (m.x() > -0.02) data.push_back(truth * m);
  const Eigen::Isometry3d initial =
      truth * pose(0.15, {1, -1, 2}, {0.01, 0.01, -0.005});  // off in the model frame
  const IcpResult r = icp(index, data, {}, initial, {});
  EXPECT_TRUE(r.converged) << r.iterations;
  EXPECT_LT(r.mse, 1e-14);
  const PoseError e = pose_error(index, r.pose, truth);
  EXPECT_LT(e.rotation_rad, 1e-6);
  EXPECT_LT(e.translation_m, 1e-6);
  EXPECT_EQ(r.queries, data.size() * (static_cast<std::size_t>(r.iterations) + 1));
  EXPECT_LE(r.mse, registration_mse(index, data, {}, initial));
}

TEST(Icp, ZeroWeightedOutliersGiveThePoseOfTheInliersAlone) {
  const auto model = box_surface(0.05, 0.03, 0.025, 1500, 12);
  const ModelIndex index(model);
  const Eigen::Isometry3d truth = pose(0.2, {0, 0, 1}, {0.1, 0.2, 0});
  std::vector<Eigen::Vector3d> inliers = moved(truth, model), data = inliers;
  std::vector<double> weights(data.size(), 0.9);
  std::mt19937 gen(7);
  for (const auto& q : random_points(100, gen, 0.2)) data.push_back(q), weights.push_back(0.0);
  const Eigen::Isometry3d initial =
      truth * pose(0.1, {0, 1, 1}, {0.01, 0, 0});  // off in the model frame
  const IcpResult a = icp(index, data, weights, initial, {});
  const IcpResult b = icp(index, inliers, {}, initial, {});
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_LT((a.pose.matrix() - b.pose.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(a.mse, b.mse, 1e-15);
  // Unweighted, the same outliers pull the pose away.
  const IcpResult c = icp(index, data, {}, initial, {});
  EXPECT_GT(pose_error(index, c.pose, truth).translation_m, 1e-4);
}

TEST(Icp, ErrorNeverExceedsTheInitialOne) {
  const auto model = box_surface(0.07, 0.04, 0.03, 1500, 13);
  const ModelIndex index(model);
  std::mt19937 gen(8);
  std::normal_distribution<double> n(0, 0.002);
  std::vector<Eigen::Vector3d> data;
  for (const auto& m : model)
    if (m.y() > 0) data.push_back(m + Eigen::Vector3d(n(gen), n(gen), n(gen)));
  for (double angle : {0.3, 0.8, 1.5, 3.0}) {
    const Eigen::Isometry3d init = pose(angle, {0, 0, 1}, {0.02, -0.01, 0});
    const IcpResult r = icp(index, data, {}, init, {.max_iterations = 200});
    EXPECT_LE(r.mse, registration_mse(index, data, {}, init)) << angle;
    EXPECT_NEAR(r.mse, registration_mse(index, data, {}, r.pose), 1e-15) << angle;
    EXPECT_NEAR(r.pose.linear().determinant(), 1.0, 1e-12);
  }
}

TEST(PoseError, AddSIgnoresASymmetryThatAddCounts) {
  // A ring of points about z: turning it about z changes ADD, not ADD-S.
  std::vector<Eigen::Vector3d> ring;
  for (int k = 0; k < 360; ++k)
    ring.emplace_back(0.05 * std::cos(k * kPi / 180), 0.05 * std::sin(k * kPi / 180), 0.0);
  const ModelIndex index(ring);
  const Eigen::Isometry3d truth = pose(0.0, {0, 0, 1}, {0.2, 0, 0});
  const Eigen::Isometry3d turned = pose(kPi / 2, {0, 0, 1}, {0.2, 0, 0});
  const PoseError e = pose_error(index, turned, truth);
  EXPECT_NEAR(e.rotation_rad, kPi / 2, 1e-12);
  EXPECT_NEAR(e.translation_m, 0.0, 1e-15);
  EXPECT_NEAR(e.add_m, 0.05 * std::sqrt(2.0), 1e-12);  // chord of a quarter turn
  EXPECT_LT(e.adds_m, 1e-12);
}

TEST(IcpBadInput, ClearErrors) {
  std::mt19937 gen(9);
  const auto model = random_points(20, gen);
  const ModelIndex index(model);
  const auto data = random_points(10, gen);
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  EXPECT_THROW(ModelIndex(std::vector<Eigen::Vector3d>{}), std::invalid_argument);
  EXPECT_THROW(ModelIndex(std::vector<Eigen::Vector3d>{Eigen::Vector3d(NAN, 0, 0)}),
               std::invalid_argument);
  EXPECT_THROW(icp(index, {}, {}, I, {}), std::invalid_argument);
  auto bad = data;
  bad[3].y() = INFINITY;
  EXPECT_THROW(icp(index, bad, {}, I, {}), std::invalid_argument);
  EXPECT_THROW(icp(index, data, std::vector<double>(9, 1.0), I, {}), std::invalid_argument);
  std::vector<double> w(10, 1.0);
  w[2] = -1;
  EXPECT_THROW(icp(index, data, w, I, {}), std::invalid_argument);
  EXPECT_THROW(icp(index, data, std::vector<double>(10, 0.0), I, {}), std::invalid_argument);
  EXPECT_THROW(icp(index, data, {}, I, {.max_iterations = 0}), std::invalid_argument);
  EXPECT_THROW(weighted_rigid_fit(data, model, {}), std::invalid_argument);
  try {
    icp(index, data, std::vector<double>(10, 0.0), I, {});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sum to 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tabletop::registration
