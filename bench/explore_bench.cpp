// Benchmark of one exploration step of study 2 on a 70 x 70 map whose GP map holds 1,000 data
// points (SE kernel, fixed hyperparameters, one core): adding the new cell to the GP map
// incrementally (the Gram matrix extended by one row, the Laplace mode warm-started) against
// the same update from scratch (the whole Gram matrix and the mode from f = 0); the latent
// predictive variance at 100 roadmap nodes; planning the roadmap with U3; one whole PRM-U3 step
// (update, variance at the nodes, plan); and the whole-map prediction with variance that scores
// the map. Targets: a step under 50 ms, the whole map under 150 ms.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "tabletop/core/rng.hpp"
#include "tabletop/explore/incremental_gpc.hpp"
#include "tabletop/explore/roadmap.hpp"
#include "tabletop/gp/linalg.hpp"

namespace {

using namespace tabletop;

constexpr int kGrid = 70;
constexpr int kPoints = 1000;
constexpr int kNodes = 100;

// Labels of a table top with three round objects.
double label(int w, int v) {
  auto in = [&](double cw, double cv, double r) {
    return (w - cw) * (w - cw) + (v - cv) * (v - cv) < r * r;
  };
  return in(20, 20, 8) || in(45, 50, 10) || in(55, 15, 6) ? 1.0 : -1.0;
}

struct Setup {
  Eigen::MatrixXd x, all;
  Eigen::VectorXd y;
  std::unique_ptr<gp::Kernel> kernel;
};

Setup make_setup() {
  Setup s;
  Rng rng(2011);
  s.x.resize(kPoints, 2);
  s.y.resize(kPoints);
  for (int k = 0; k < kPoints; ++k) {
    const int w = static_cast<int>(rng.uniform_index(kGrid));
    const int v = static_cast<int>(rng.uniform_index(kGrid));
    s.x.row(k) << w, v;
    s.y(k) = label(w, v);
  }
  s.all.resize(kGrid * kGrid, 2);
  for (int c = 0; c < kGrid * kGrid; ++c) s.all.row(c) << c % kGrid, c / kGrid;
  gp::KernelInit init;
  init.length_scale = 4.0;
  init.signal_std = 2.0;
  s.kernel = gp::make_kernel("SE", 2, init);
  return s;
}

const Setup& setup() {
  static const Setup s = make_setup();
  return s;
}

// A GP map holding the 1,000 points.
explore::IncrementalGpc full_map() {
  explore::IncrementalGpc g(setup().kernel->clone(), gp::Likelihood::kProbit);
  g.add(setup().x, setup().y, false);
  return g;
}

Eigen::MatrixXd one_cell(int w, int v) {
  Eigen::MatrixXd c(1, 2);
  c << w, v;
  return c;
}

// The k-th benchmark cell (spread over the map) and the data with it appended.
struct WithCell {
  int w = 0, v = 0;
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
};
WithCell with_cell(int k) {
  WithCell c;
  c.w = 5 + k % 60;
  c.v = 5 + (k * 7) % 60;
  c.x.resize(kPoints + 1, 2);
  c.x << setup().x, one_cell(c.w, c.v);
  c.y.resize(kPoints + 1);
  c.y << setup().y, label(c.w, c.v);
  return c;
}

void BM_UpdateIncremental(benchmark::State& state) {
  gp::use_single_threaded_blas();
  const explore::IncrementalGpc base = full_map();
  int k = 0;
  for (auto _ : state) {
    state.PauseTiming();
    explore::IncrementalGpc g = base;  // the map before the step
    const int w = 5 + k % 60, v = 5 + (k * 7) % 60;
    ++k;
    state.ResumeTiming();
    const explore::GpUpdate u = g.add(one_cell(w, v), Eigen::VectorXd::Constant(1, label(w, v)));
    state.counters["newton"] = u.newton_iterations;
  }
}
BENCHMARK(BM_UpdateIncremental)->Unit(benchmark::kMillisecond);

void BM_UpdateFromScratch(benchmark::State& state) {
  gp::use_single_threaded_blas();
  int k = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const WithCell c = with_cell(k++);
    state.ResumeTiming();
    explore::IncrementalGpc g(setup().kernel->clone(), gp::Likelihood::kProbit);
    const explore::GpUpdate u = g.add(c.x, c.y, /*warm=*/false);
    state.counters["newton"] = u.newton_iterations;
  }
}
BENCHMARK(BM_UpdateFromScratch)->Unit(benchmark::kMillisecond);

Eigen::MatrixXd nodes() {
  Rng rng(7);
  Eigen::MatrixXd n(kNodes, 2);
  for (int k = 0; k < kNodes; ++k)
    n.row(k) << static_cast<double>(rng.uniform_index(kGrid)),
        static_cast<double>(rng.uniform_index(kGrid));
  return n;
}

void BM_VarianceAtNodes(benchmark::State& state) {
  gp::use_single_threaded_blas();
  const explore::IncrementalGpc g = full_map();
  const Eigen::MatrixXd n = nodes();
  for (auto _ : state) benchmark::DoNotOptimize(g.predict(n).variance);
}
BENCHMARK(BM_VarianceAtNodes)->Unit(benchmark::kMillisecond);

explore::CoverageGrid open_grid() {
  explore::CoverageGrid g;
  g.cols = g.rows = kGrid;
  g.traversable.assign(kGrid * kGrid, 1);
  g.unknown.assign(kGrid * kGrid, 1);
  for (int c = 0; c < kGrid * kGrid; ++c)
    g.traversable[static_cast<std::size_t>(c)] = label(c % kGrid, c / kGrid) < 0;
  return g;
}

void BM_PlanRoadmapU3(benchmark::State& state) {
  const explore::CoverageGrid g = open_grid();
  const std::vector<double> variance(kGrid * kGrid, 0.2);
  explore::RoadmapParams p;
  p.samples = kNodes;
  Rng rng(1);
  for (auto _ : state)
    benchmark::DoNotOptimize(explore::plan_roadmap(g, variance, 35 * kGrid, p, rng));
}
BENCHMARK(BM_PlanRoadmapU3)->Unit(benchmark::kMillisecond);

// One PRM-U3 step: the new cell into the map (incrementally, or the map refitted from scratch
// on all its points), the variance at the roadmap's nodes, the plan.
void step_prm_u3(benchmark::State& state, bool incremental) {
  gp::use_single_threaded_blas();
  const explore::IncrementalGpc base = full_map();
  const explore::CoverageGrid g = open_grid();
  const Eigen::MatrixXd n = nodes();
  explore::RoadmapParams p;
  p.samples = kNodes;
  Rng rng(1);
  int k = 0;
  for (auto _ : state) {
    state.PauseTiming();
    explore::IncrementalGpc map = base;
    const WithCell c = with_cell(k++);
    state.ResumeTiming();
    if (incremental) {
      map.add(one_cell(c.w, c.v), Eigen::VectorXd::Constant(1, label(c.w, c.v)));
    } else {
      map = explore::IncrementalGpc(setup().kernel->clone(), gp::Likelihood::kProbit);
      map.add(c.x, c.y, /*warm=*/false);
    }
    const Eigen::VectorXd var = map.predict(n).variance;
    std::vector<double> field(kGrid * kGrid, 0.0);
    for (int j = 0; j < kNodes; ++j)
      field[static_cast<std::size_t>(n(j, 1) * kGrid + n(j, 0))] = var(j);
    benchmark::DoNotOptimize(explore::plan_roadmap(g, field, 35 * kGrid, p, rng));
  }
}
void BM_StepPrmU3(benchmark::State& state) { step_prm_u3(state, true); }
BENCHMARK(BM_StepPrmU3)->Unit(benchmark::kMillisecond);
void BM_StepPrmU3FromScratch(benchmark::State& state) { step_prm_u3(state, false); }
BENCHMARK(BM_StepPrmU3FromScratch)->Unit(benchmark::kMillisecond);

void BM_PredictWholeMap(benchmark::State& state) {
  gp::use_single_threaded_blas();
  const explore::IncrementalGpc g = full_map();
  for (auto _ : state) benchmark::DoNotOptimize(g.predict(setup().all).probability);
}
BENCHMARK(BM_PredictWholeMap)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
