// Benchmark: one GP classification fit (hyperparameters learned) and prediction of a 70 x 70
// grid from 1000 training cells (200 occupied, 800 free), the thesis's largest setting.
// `--blas-threads=N` lets that one fit use N cores (trials of a study run one BLAS thread each).
// `--export-data=FILE` also writes the data set for scripts/bench_sklearn_gpc.py, so that
// scripts/bench times scikit-learn on exactly the same cells, kernel and start, and
// `--predictions-out=FILE` the test cells' probabilities it compares with scikit-learn's.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#include "tabletop/core/rng.hpp"
#include "tabletop/core/stats.hpp"
#include "tabletop/gp/classifier.hpp"
#include "tabletop/gp/linalg.hpp"
#include "tabletop/gp/profile.hpp"
#include "tabletop/maps/occupancy_grid.hpp"
#include "tabletop/maps/training_samples.hpp"
#include "tabletop/synth/scene2d.hpp"

#include "export_main.hpp"

namespace {

using namespace tabletop;

constexpr int kGrid = 70;
constexpr std::size_t kOccupied = 200, kFree = 800;

struct Data {
  Eigen::MatrixXd x, grid;
  Eigen::VectorXd y;
  std::vector<int> truth;
  std::uint64_t scene_seed = 0;
};

// The first seeded scene whose camera grid offers 200 occupied and 800 free observed cells.
Data make_data() {
  for (std::uint64_t seed = 1;; ++seed) {
    Rng rng = Rng::derive(2011, "bench/gpc", seed);
    synth::Scene2DParams sp;
    const synth::Scene2D scene = synth::generate_scene2d(sp, rng);
    maps::BeamSensorParams b;
    maps::OccupancyGrid grid(kGrid, kGrid);
    maps::CameraPose2D pose;
    pose.position = Eigen::Vector2d(-10.0, 0.5 * (kGrid - 1));
    for (int o = 0; o < 3; ++o) {
      pose.heading_rad = rng.uniform(-M_PI / 6, M_PI / 6);
      maps::integrate_scan(grid, synth::simulate_scan(scene, pose, b, rng), b);
    }
    std::vector<double> prob;
    std::vector<std::size_t> cells;
    for (std::size_t c = 0; c < grid.size(); ++c)
      if (grid.observed(c)) prob.push_back(grid.probability(c)), cells.push_back(c);
    const auto sel = maps::select_training_cells(prob, kOccupied, kFree, rng);
    if (sel.occupied.size() < kOccupied || sel.free.size() < kFree) continue;
    Data d;
    d.scene_seed = seed;
    std::vector<std::size_t> chosen = sel.occupied;
    chosen.insert(chosen.end(), sel.free.begin(), sel.free.end());
    d.x.resize(static_cast<Eigen::Index>(chosen.size()), 2);
    d.y.resize(static_cast<Eigen::Index>(chosen.size()));
    for (std::size_t k = 0; k < chosen.size(); ++k) {
      const std::size_t c = cells[chosen[k]];
      d.x.row(k) << static_cast<double>(c % kGrid), static_cast<double>(c / kGrid);
      d.y(k) = prob[chosen[k]] > 0.5 ? 1.0 : -1.0;
    }
    d.grid.resize(kGrid * kGrid, 2);
    for (int c = 0; c < kGrid * kGrid; ++c) d.grid.row(c) << c % kGrid, c / kGrid;
    d.truth.assign(scene.occupied.begin(), scene.occupied.end());
    return d;
  }
}

const Data& data() {
  static const Data d = make_data();
  return d;
}

constexpr double kInitEll = 3.0, kInitSf = 1.0;

// --predictions-out=FILE: the test cells' probabilities of the last repetition, one per line.
std::string& predictions_path() {
  static std::string path;
  return path;
}

// The breakdown of the last repetition (thread CPU seconds per part) and the rate of the dense
// algebra in it: n^3/3 flops per factorisation, 2n^3/3 per inverse, and the prediction's own count
// (n^2 per solved column, or the grid way's products).
void report_profile(benchmark::State& state, const gp::LaplaceProfile& p, double n) {
  const double gflop = 1e-9;
  auto rate = [&](double flops, double s) { return s > 0 ? flops * gflop / s : 0.0; };
  state.counters["cpu_kernel_s"] = p.kernel_s;
  state.counters["cpu_factor_s"] = p.factor_s;
  state.counters["cpu_mode_other_s"] = p.mode_other_s;
  state.counters["cpu_gradient_s"] = p.gradient_s;
  state.counters["cpu_predict_kernel_s"] = p.predict_kernel_s;
  state.counters["cpu_predict_solve_s"] = p.predict_solve_s;
  state.counters["cpu_predict_other_s"] = p.predict_other_s;
  state.counters["factorizations"] = static_cast<double>(p.factorizations);
  state.counters["inverses"] = static_cast<double>(p.inverses);
  state.counters["gflops_factor"] = rate(p.factorizations * n * n * n / 3.0, p.factor_s);
  state.counters["gflops_gradient"] = rate(p.inverses * 2.0 * n * n * n / 3.0, p.gradient_s);
  state.counters["gflops_predict_solve"] = rate(p.predict_flops, p.predict_solve_s);
  state.counters["mentries_per_s_kernel"] =
      rate(static_cast<double>(p.kernel_entries) * 1e3,
           p.kernel_s + p.predict_kernel_s);  // 1e-9 * 1e3: millions of entries per second
}

void fit_predict(benchmark::State& state, gp::Likelihood lik, bool learn) {
  const Data& d = data();
  double auc_value = 0, ell = 0, sf = 0, lml = 0, fit_s = 0, predict_s = 0;
  int evaluations = 0, newton = 0;
  gp::LaplaceProfile profile;
  std::vector<double> p;  // the last repetition's probabilities
  for (auto _ : state) {
    profile = {};
    gp::set_laplace_profile(&profile);
    gp::KernelInit init;
    init.length_scale = kInitEll;
    init.signal_std = kInitSf;
    gp::GpClassifier gpc(gp::make_kernel("SE", 2, init), lik);
    const auto t0 = std::chrono::steady_clock::now();
    gp::HyperFitOptions options;
    options.optimise = learn;
    const auto report = gpc.fit(d.x, d.y, options);
    const auto t1 = std::chrono::steady_clock::now();
    const auto pred = gpc.predict(d.grid);
    predict_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    fit_s = std::chrono::duration<double>(t1 - t0).count();
    evaluations = report.evaluations;
    newton = report.newton_iterations;
    benchmark::DoNotOptimize(pred.probability.data());
    p.assign(pred.probability.data(), pred.probability.data() + pred.probability.size());
    ell = std::exp(gpc.kernel().params()(0));
    sf = std::exp(gpc.kernel().params()(1));
    lml = report.final_lml;
    gp::set_laplace_profile(nullptr);
  }
  // Scoring and writing the probabilities are not part of the timed work.
  auc_value = auc(p, d.truth);
  if (!predictions_path().empty()) {
    std::ofstream out = tabletop::bench::open_export(predictions_path(), "gpc_bench");
    for (double v : p) out << v << "\n";
  }
  report_profile(state, profile, static_cast<double>(d.x.rows()));
  state.counters["auc"] = auc_value;
  state.counters["ell"] = ell;
  state.counters["sf"] = sf;
  state.counters["lml"] = lml;
  state.counters["fit_s"] = fit_s;
  state.counters["predict_s"] = predict_s;
  state.counters["evaluations"] = evaluations;
  state.counters["newton"] = newton;
  state.counters["n_train"] = static_cast<double>(d.x.rows());
}

void BM_GpcFitPredictLogistic(benchmark::State& s) {
  fit_predict(s, gp::Likelihood::kLogistic, true);
}
void BM_GpcFitPredictProbit(benchmark::State& s) { fit_predict(s, gp::Likelihood::kProbit, true); }
// At the start's hyperparameters (ell = 3, sf = 1), no search: one mode and one prediction.
void BM_GpcFitPredictLogisticFixed(benchmark::State& s) {
  fit_predict(s, gp::Likelihood::kLogistic, false);
}
BENCHMARK(BM_GpcFitPredictLogistic)->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK(BM_GpcFitPredictProbit)->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK(BM_GpcFitPredictLogisticFixed)->Unit(benchmark::kSecond)->Iterations(5);

void export_data(const std::string& path) {
  const Data& d = data();
  std::ofstream out = tabletop::bench::open_export(path, "gpc_bench");
  out << "# kernel=SE sf=" << kInitSf << " ell=" << kInitEll << " likelihood=logistic\n";
  out << "set,w,v,label\n";
  for (Eigen::Index i = 0; i < d.x.rows(); ++i)
    out << "train," << d.x(i, 0) << "," << d.x(i, 1) << "," << d.y(i) << "\n";
  for (Eigen::Index i = 0; i < d.grid.rows(); ++i)
    out << "test," << d.grid(i, 0) << "," << d.grid(i, 1) << "," << (d.truth[i] ? 1 : -1) << "\n";
}

}  // namespace

extern "C" void openblas_set_num_threads(int);

int main(int argc, char** argv) {
  gp::use_single_threaded_blas();
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--blas-threads=", 15) == 0)
      openblas_set_num_threads(std::atoi(argv[i] + 15));  // one fit on several cores
    else if (std::strncmp(argv[i], "--predictions-out=", 18) == 0)
      predictions_path() = argv[i] + 18;
    else
      rest.push_back(argv[i]);
  }
  return tabletop::bench::main_with_export(static_cast<int>(rest.size()), rest.data(),
                                           &export_data);
}
