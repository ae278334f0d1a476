// Benchmarks of study 3 (height maps): the fused height map from three 640 x 480 stereo clouds,
// and the prediction of the whole map (mean and variance) from all observed cells by the
// scalable methods (SR and FITC with 1000 inducing cells, the compact-support GP on CHOLMOD).
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <string>

#include "tabletop/core/rng.hpp"
#include "tabletop/gp/compact_kernel.hpp"
#include "tabletop/gp/grid_regression.hpp"
#include "tabletop/gp/kernels.hpp"
#include "tabletop/gp/linalg.hpp"
#include "tabletop/gp/sparse_regression.hpp"
#include "tabletop/maps/height_map.hpp"
#include "tabletop/maps/interpolation.hpp"
#include "tabletop/maps/kalman_height.hpp"
#include "tabletop/synth/scene3d.hpp"
#include "tabletop/synth/stereo_camera.hpp"

#include "export_main.hpp"

namespace {

using namespace tabletop;

struct Views {
  synth::Scene3D scene;
  std::vector<maps::Cloud> clouds;  // full resolution: every pixel
};

const Views& views() {
  static const Views v = [] {
    Views out;
    Rng rng = Rng::derive(2011, "bench/height", 0);
    synth::Scene3DParams sp;
    out.scene = synth::generate_scene3d(sp, rng);
    synth::StereoParams stereo;
    const Eigen::Vector3d head = synth::default_head_position(sp);
    for (int o = 0; o < 3; ++o) {
      const auto& obj = out.scene.objects[o % out.scene.objects.size()];
      const Eigen::Vector2d c =
          obj.kind == synth::Object3D::Kind::kBox ? obj.box.center_xy : obj.cylinder.center_xy;
      const auto pose = synth::head_pose_fixating(head, Eigen::Vector3d(c.x(), c.y(), 0.05));
      const auto depth = synth::render_depth(out.scene, pose, stereo, &rng);
      const auto cloud = synth::to_table_cloud(depth, pose, stereo.intrinsics, 1);
      out.clouds.push_back({cloud.points, cloud.sensor_origin});
    }
    return out;
  }();
  return v;
}

// backend: 0 dense on 2 threads, 1 OctoMap's octree.
maps::HeightMeasurement fuse(int cells, int backend = 0) {
  maps::HeightGridSpec spec;
  spec.cols = spec.rows = cells;
  maps::VoxelVoteParams vp;
  vp.resolution_m = 1.0 / cells;
  vp.backend = backend == 0 ? maps::VoxelBackend::kDense : maps::VoxelBackend::kOctoMap;
  vp.threads = 2;
  return maps::heights_from_clouds(views().clouds, spec, vp);
}

void BM_FusedHeightMapFromThreeClouds(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0));
  const int backend = static_cast<int>(state.range(1));
  std::size_t points = 0;
  for (const auto& c : views().clouds) points += c.points.size();
  for (auto _ : state) {
    const maps::HeightMeasurement hm = fuse(cells, backend);
    maps::HeightFusion fusion(cells, cells);
    for (std::size_t c = 0; c < hm.measured.size(); ++c)
      if (hm.measured[c]) fusion.update(c, hm.height_m[c], maps::stereo_variance(hm.cost[c], 0.01));
    benchmark::DoNotOptimize(fusion.size());
  }
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(BM_FusedHeightMapFromThreeClouds)
    ->ArgNames({"cells", "octomap"})
    ->Args({250, 0})
    ->Args({500, 0})
    ->Args({250, 1})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

// Observed cells of the 500 x 500 map and every cell as queries.
struct MapData {
  Eigen::MatrixXd x_obs, x_all, u;
  Eigen::VectorXd y_obs;
  std::vector<std::size_t> cells_obs;
};

const MapData& map_data() {
  static const MapData d = [] {
    const int cells = 500;
    const maps::HeightMeasurement hm = fuse(cells);
    MapData out;
    std::vector<std::size_t> obs;
    for (std::size_t c = 0; c < hm.measured.size(); ++c)
      if (hm.measured[c]) obs.push_back(c);
    out.x_obs.resize(static_cast<Eigen::Index>(obs.size()), 2);
    out.y_obs.resize(static_cast<Eigen::Index>(obs.size()));
    out.cells_obs = obs;
    for (std::size_t k = 0; k < obs.size(); ++k) {
      out.x_obs.row(static_cast<Eigen::Index>(k)) << (obs[k] % cells + 0.5) / cells,
          (obs[k] / cells + 0.5) / cells;
      out.y_obs(static_cast<Eigen::Index>(k)) = hm.height_m[obs[k]];
    }
    out.x_all.resize(cells * cells, 2);
    for (int c = 0; c < cells * cells; ++c)
      out.x_all.row(c) << (c % cells + 0.5) / cells, (c / cells + 0.5) / cells;
    Rng rng(5);
    out.u.resize(1000, 2);
    for (int k = 0; k < 1000; ++k)
      out.u.row(k) = out.x_obs.row(static_cast<Eigen::Index>(rng.uniform_index(obs.size())));
    return out;
  }();
  return d;
}

gp::KernelInit se_init() {
  gp::KernelInit init;
  init.length_scale = 0.03;  // [m], the order the fits learn on these scenes
  init.signal_std = 0.08;
  return init;
}

void BM_PredictWholeMap500(benchmark::State& state) {
  const MapData& d = map_data();
  const int method = static_cast<int>(state.range(0));  // 0 SR, 1 FITC, 2 compact
  auto se = gp::make_kernel("SE", 2, se_init());
  gp::KernelInit ci = se_init();
  ci.length_scale = 3 * se_init().length_scale;
  const auto compact = gp::make_compact_kernel(2, 2, ci);
  for (auto _ : state) {
    if (method == 0) {
      const auto post = gp::sr_posterior(*se, 0.005, d.u, d.x_obs, d.y_obs);
      benchmark::DoNotOptimize(gp::sr_predict(*se, d.u, post, d.x_all).variance.data());
    } else if (method == 1) {
      const auto post = gp::fitc_posterior(*se, 0.005, d.u, d.x_obs, d.y_obs);
      benchmark::DoNotOptimize(gp::fitc_predict(*se, d.u, post, d.x_all).variance.data());
    } else {
      const auto r = gp::compact_gp_regression(*compact, 0.005, d.x_obs, d.y_obs, d.x_all);
      benchmark::DoNotOptimize(r.variance.data());
    }
  }
  state.counters["observed_cells"] = static_cast<double>(d.x_obs.rows());
}
BENCHMARK(BM_PredictWholeMap500)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1);

// FITC with inducing inputs on a g x g grid (Kronecker structure), mean and variance of every
// cell; g = 34 is one inducing input per learned length scale (0.03 m) over the 1 m table.
void BM_PredictWholeMap500GridFitc(benchmark::State& state) {
  const MapData& d = map_data();
  const int g = static_cast<int>(state.range(0));
  const Eigen::VectorXd lattice = gp::inducing_axis(0.0, 1.0, 500);
  const Eigen::VectorXd u = gp::inducing_axis(0.0, 1.0, g);
  const gp::GridSeParams params{.length_scale_x = se_init().length_scale,
                                .length_scale_y = se_init().length_scale,
                                .signal_std = se_init().signal_std,
                                .noise_std = 0.005};
  for (auto _ : state) {
    const auto r = gp::grid_gp_regression(params, gp::GridApproximation::kFitc, lattice, lattice,
                                          d.cells_obs, d.y_obs, u, u);
    benchmark::DoNotOptimize(r.variance.data());
  }
  state.counters["observed_cells"] = static_cast<double>(d.cells_obs.size());
  state.counters["inducing"] = static_cast<double>(g * g);
}
BENCHMARK(BM_PredictWholeMap500GridFitc)
    ->Arg(34)
    ->Arg(50)
    ->Arg(64)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

// The baseline interpolators on the same map: every cell from the observed ones (the peer
// comparison of scripts/bench, against scipy's griddata).
void BM_InterpolateWholeMap500(benchmark::State& state) {
  const MapData& d = map_data();
  const bool natural = state.range(0) != 0;
  maps::Interpolated r;
  for (auto _ : state) {
    r = natural ? maps::interpolate_natural_neighbor(d.x_obs, d.y_obs, d.x_all)
                : maps::interpolate_nearest(d.x_obs, d.y_obs, d.x_all);
    benchmark::DoNotOptimize(r.value.data());
  }
  double sum = 0;
  for (double v : r.value)
    if (std::isfinite(v)) sum += v;
  state.counters["observed_cells"] = static_cast<double>(d.x_obs.rows());
  state.counters["coverage"] = r.coverage;
  state.counters["value_sum"] = sum;  // a checksum against the peer's
}
BENCHMARK(BM_InterpolateWholeMap500)
    ->ArgNames({"natural"})
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

// The map's observed cells and their heights, then the query cells, for a peer
// (scripts/bench_scipy_griddata.py): "site x y z" and "query x y" lines.
void export_data(const std::string& path) {
  const MapData& d = map_data();
  std::ofstream out = tabletop::bench::open_export(path, "height_bench");
  for (Eigen::Index i = 0; i < d.x_obs.rows(); ++i)
    out << "site " << d.x_obs(i, 0) << " " << d.x_obs(i, 1) << " " << d.y_obs(i) << "\n";
  for (Eigen::Index i = 0; i < d.x_all.rows(); ++i)
    out << "query " << d.x_all(i, 0) << " " << d.x_all(i, 1) << "\n";
}

}  // namespace

// BLAS runs on the two cores here (the study's trials are single-threaded, in parallel).
// `--export-data=FILE` writes the interpolation benchmark's input for scripts/bench.
int main(int argc, char** argv) {
  return tabletop::bench::main_with_export(argc, argv, &export_data);
}
