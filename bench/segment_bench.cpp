// Benchmarks of study 4 (one core): the entropy features and the classifier's probability of one
// hypothesis (a 3,000-point segment: two touching boxes of different colours), target under
// 20 ms; and one re-segmentation (GrabCut on points, two labels from the box halves) of a
// recorded mOSD scene's largest cluster at the full 640 x 480, target under 1 s. The mOSD cloud
// is read from $TABLETOP_DATA or the default data root; without it that benchmark is skipped.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "tabletop/core/rng.hpp"
#include "tabletop/io/pcd.hpp"
#include "tabletop/learn/svm.hpp"
#include "tabletop/segment/dialog.hpp"
#include "tabletop/segment/entropy_features.hpp"
#include "tabletop/segment/hypotheses.hpp"
#include "tabletop/segment/resegment.hpp"
#include "tabletop/segment/support_plane.hpp"

namespace {

using namespace tabletop;
namespace fs = std::filesystem;

struct Segment {
  std::vector<Eigen::Vector3f> points;
  std::vector<Rgb> colours;
};

// Two touching boxes (8 x 6 x 12 cm), red and blue with noise: a merged hypothesis.
const Segment& merged_segment() {
  static const Segment s = [] {
    Segment out;
    Rng rng(5);
    for (int k = 0; k < 3000; ++k) {
      const int box = k % 2;
      const double x = rng.uniform(0, 0.08) + 0.08 * box;
      const double y = rng.uniform(0, 0.06);
      const double z = rng.uniform(0, 0.12);
      out.points.push_back(Eigen::Vector3d(x, y, z).cast<float>());
      const auto n = static_cast<std::uint8_t>(rng.uniform_index(20));
      out.colours.push_back(box ? Rgb{30, 40, static_cast<std::uint8_t>(200 + n)}
                                : Rgb{static_cast<std::uint8_t>(200 + n), 30, 30});
    }
    return out;
  }();
  return s;
}

// An SVM on the 7 combined features of 100 random segments (what the study's is trained on).
const learn::SvmModel& classifier() {
  static const learn::SvmModel m = [] {
    Rng rng(3);
    Eigen::MatrixXd x(100, 7);
    std::vector<int> y;
    for (int i = 0; i < 100; ++i) {
      y.push_back(i % 2);
      for (int j = 0; j < 7; ++j) x(i, j) = 0.4 + 0.2 * (i % 2) + 0.1 * rng.normal();
    }
    return learn::train_svm(x, y, {.c = 8, .gamma = 0.5, .seed = 1});
  }();
  return m;
}

void BM_FeaturesAndClassifyOneHypothesis(benchmark::State& state) {
  const Segment& s = merged_segment();
  const learn::SvmModel& svm = classifier();
  const std::vector<segment::Feature> combined = segment::combined_features();
  for (auto _ : state) {
    const segment::EntropyFeatures f =
        segment::entropy_features(s.points, s.colours, segment::EntropyParams{});
    Eigen::VectorXd v(7);
    for (int k = 0; k < 7; ++k) v(k) = f[combined[static_cast<std::size_t>(k)]];
    benchmark::DoNotOptimize(svm.probability(v));
  }
}
BENCHMARK(BM_FeaturesAndClassifyOneHypothesis)->Unit(benchmark::kMillisecond);

fs::path data_root() {
  if (const char* env = std::getenv("TABLETOP_DATA")) return env;
  return TABLETOP_DEFAULT_DATA_ROOT;
}

void BM_ResegmentMosdScene(benchmark::State& state) {
  const fs::path file = data_root() / "mosd/learn/learn20.pcd";
  if (!fs::exists(file)) {
    state.SkipWithError(("recorded data absent: " + file.string()).c_str());
    return;
  }
  const io::PointCloud cloud = io::read_pcd(file);
  const segment::PlaneFit plane =
      segment::fit_support_plane(cloud.points, cloud.sensor_origin, {.inlier_distance_m = 0.01});
  const std::vector<int> above =
      segment::points_above_plane(cloud.points, plane.normal, plane.offset, 0.01, 0.6);
  const auto clusters = segment::euclidean_clusters(cloud.points, above, {.tolerance_m = 0.01});
  const auto largest =
      std::max_element(clusters.begin(), clusters.end(),
                       [](const auto& a, const auto& b) { return a.size() < b.size(); });
  const std::vector<Eigen::Vector3f> pts = segment::gather(cloud.points, *largest);
  const std::vector<Rgb> cols = segment::gather(cloud.colours, *largest);
  // The split of figure 5.2 across the box's major axis, in the camera frame (z is depth).
  const std::vector<int> init =
      segment::split_halves(pts, Placement::kNextTo, Eigen::Vector3d::Zero());
  state.counters["points"] = static_cast<double>(pts.size());
  for (auto _ : state) {
    benchmark::DoNotOptimize(segment::resegment(pts, cols, init, 2, segment::ResegmentParams{}));
  }
}
BENCHMARK(BM_ResegmentMosdScene)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
