// Benchmarks of study 6's registration: one ICP of 1000 target points (a partial, noisy view of
// a mug's surface samples) to a 2000-point model from a pose 10 degrees and 1 cm off, plain and
// weighted, and a batch of 1000 closest-point queries. The study's paper config makes about
// 280 registrations per view.
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <string>

#include "tabletop/core/rng.hpp"
#include "tabletop/registration/icp.hpp"
#include "tabletop/shape/mesh_deviation.hpp"
#include "tabletop/synth/household_meshes.hpp"

#include "export_main.hpp"

namespace {

using namespace tabletop;

struct Data {
  std::vector<Eigen::Vector3d> model, target;
  std::vector<double> weights;
  Eigen::Isometry3d initial = Eigen::Isometry3d::Identity();
};

const Data& data() {
  static const Data d = [] {
    Data out;
    const TriangleMesh mug = synth::mug_mesh(0.04, 0.005, 0.008, 0.095, 0.03, 0.007);
    Rng rng(3);
    out.model = shape::sample_surface(mug, 2000, rng);
    // The seen side (x < 0), 1000 points with 2 mm noise; half of them weighted 0.5.
    for (const auto& p : shape::sample_surface(mug, 4000, rng)) {
      if (p.x() > 0 || out.target.size() == 1000) continue;
      out.target.push_back(p + 0.002 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()));
      out.weights.push_back(out.target.size() % 2 ? 0.9 : 0.5);
    }
    out.initial.linear() =
        Eigen::AngleAxisd(10 * 3.14159265358979 / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    out.initial.translation() = Eigen::Vector3d(0.01, 0, 0);
    return out;
  }();
  return d;
}

void BM_Icp(benchmark::State& state) {
  const Data& d = data();
  const registration::ModelIndex index(d.model);
  const bool weighted = state.range(0) != 0;
  std::size_t queries = 0;
  registration::IcpResult last;
  for (auto _ : state) {
    last = registration::icp(index, d.target, weighted ? d.weights : std::vector<double>{},
                             d.initial, {});
    queries += last.queries;
    benchmark::DoNotOptimize(last.mse);
  }
  state.counters["target_points"] = static_cast<double>(d.target.size());
  state.counters["iterations"] = last.iterations;
  state.counters["rmse_mm"] = 1000 * std::sqrt(last.mse);
  state.counters["queries_per_registration"] =
      static_cast<double>(queries) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Icp)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Plain ICP with the model's k-d tree built in the timed region, as Open3D's registration_icp
// builds its own on every call (the peer comparison of scripts/bench).
void BM_IcpIncludingIndex(benchmark::State& state) {
  const Data& d = data();
  registration::IcpResult last;
  for (auto _ : state) {
    const registration::ModelIndex index(d.model);
    last = registration::icp(index, d.target, {}, d.initial, {});
    benchmark::DoNotOptimize(last.mse);
  }
  state.counters["iterations"] = last.iterations;
  state.counters["rmse_mm"] = 1000 * std::sqrt(last.mse);
  const Eigen::Matrix4d m = last.pose.matrix();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      state.counters["pose" + std::to_string(r) + std::to_string(c)] = m(r, c);
}
BENCHMARK(BM_IcpIncludingIndex)->Unit(benchmark::kMillisecond);

void BM_ClosestPoints1000(benchmark::State& state) {
  const Data& d = data();
  const registration::ModelIndex index(d.model);
  std::vector<std::size_t> idx;
  std::vector<double> d2;
  for (auto _ : state) {
    index.nearest(d.target, &idx, &d2);
    benchmark::DoNotOptimize(d2.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(d.target.size()));
}
BENCHMARK(BM_ClosestPoints1000)->Unit(benchmark::kMicrosecond);

// The plain ICP's inputs for a peer (scripts/bench_open3d.py icp): "model x y z" and
// "target x y z" lines, then "initial" and the 4 x 4 model -> data pose, row by row.
void export_data(const std::string& path) {
  const Data& d = data();
  std::ofstream out = tabletop::bench::open_export(path, "registration_bench");
  for (const auto& p : d.model) out << "model " << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const auto& p : d.target) out << "target " << p.x() << " " << p.y() << " " << p.z() << "\n";
  out << "initial";
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out << " " << d.initial.matrix()(r, c);
  out << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  return tabletop::bench::main_with_export(argc, argv, &export_data);
}
