// Benchmark of study 5 (shape completion): one view's completion - outlier removal, normals, the
// symmetry search over every hypothesis (9 orientations x 33 shifts), mirroring - then Poisson
// at depth 7 and the mesh deviation from 20000 samples of the truth, for two procedural objects
// as the study's default view sees them. Target: under 1 s per view on this machine.
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

#include "tabletop/core/rng.hpp"
#include "tabletop/shape/completion.hpp"
#include "tabletop/shape/mesh_deviation.hpp"
#include "tabletop/shape/surface.hpp"
#include "tabletop/synth/household_meshes.hpp"
#include "tabletop/synth/object_view.hpp"

#include "export_main.hpp"

namespace {

using namespace tabletop;

struct View {
  TriangleMesh truth;
  synth::ObjectView view;
  shape::ViewGeometry geometry;
};

View make_view(const TriangleMesh& object, double yaw, int stride) {
  View v;
  v.truth = transformed(object, synth::table_pose(object, yaw));
  Rng rng = Rng::derive(2011, "bench/shape", 0);
  synth::ObjectViewParams vp;
  vp.cloud_stride = stride;
  v.view = synth::render_object_view(v.truth, vp, rng);
  auto& g = v.geometry;
  g.width = v.view.intrinsics.width, g.height = v.view.intrinsics.height;
  g.fx = v.view.intrinsics.fx, g.fy = v.view.intrinsics.fy;
  g.cx = v.view.intrinsics.cx, g.cy = v.view.intrinsics.cy;
  g.camera_from_table = v.view.camera.table_from_camera.inverse();
  g.depth_m = v.view.image.depth_m;
  g.mask = v.view.mask;
  return v;
}

// The study's default view (0.8 m, 35 degrees) of a tea box or a mug turned by 45 degrees, with
// every pixel (stride 1, the study's default) or every second one in u and v (stride 2).
const View& view(int which, int stride) {
  static const View box1 = make_view(synth::box_mesh(0.13, 0.075, 0.07), 0.785, 1);
  static const View box2 = make_view(synth::box_mesh(0.13, 0.075, 0.07), 0.785, 2);
  static const TriangleMesh mug = synth::mug_mesh(0.04, 0.005, 0.008, 0.095, 0.03, 0.007);
  static const View mug1 = make_view(mug, 0.785, 1);
  static const View mug2 = make_view(mug, 0.785, 2);
  if (which == 0) return stride == 1 ? box1 : box2;
  return stride == 1 ? mug1 : mug2;
}

void BM_CompleteMeshAndScoreOneView(benchmark::State& state) {
  const View& v = view(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  shape::CompletionParams cp;
  cp.symmetry.shifts = 33;
  cp.symmetry.max_shift_m = 0.08;
  shape::PoissonParams pp;
  pp.depth = 7;
  const Eigen::Vector3d eye = v.view.camera.table_from_camera.translation();
  std::size_t faces = 0;
  double median = 0;
  for (auto _ : state) {
    const shape::Completion c = shape::complete_by_symmetry(v.view.cloud, v.geometry, eye, cp);
    const TriangleMesh mesh = shape::poisson_mesh(c.points, c.normals, {}, pp);
    Rng rng(1);
    const shape::MeshDeviation dev = shape::mesh_deviation(v.truth, mesh, 20000, rng);
    faces = mesh.faces.size();
    median = dev.stats.median;
    benchmark::DoNotOptimize(dev.stats);  // (on a local double, DoNotOptimize garbles it here)
  }
  state.counters["points"] = static_cast<double>(v.view.cloud.size());
  state.counters["faces"] = static_cast<double>(faces);
  state.counters["median_dev_mm"] = 1000 * median;
}
BENCHMARK(BM_CompleteMeshAndScoreOneView)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->ArgNames({"object(0=box,1=mug)", "cloud_stride"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);

// Poisson alone (depth 7) on a view's completed, oriented points: the part of the study a peer
// (Open3D's create_from_point_cloud_poisson, scripts/bench_open3d.py poisson) can run on the
// same input.
const shape::Completion& completed(int which) {
  static const auto make = [](int w) {
    const View& v = view(w, 1);
    shape::CompletionParams cp;
    cp.symmetry.shifts = 33;
    cp.symmetry.max_shift_m = 0.08;
    const Eigen::Vector3d eye = v.view.camera.table_from_camera.translation();
    shape::Completion c = shape::complete_by_symmetry(v.view.cloud, v.geometry, eye, cp);
    // Only the oriented points (a normal where the plane fit found a plane): both sides then
    // reconstruct from exactly the same input.
    std::vector<Eigen::Vector3d> points, normals;
    for (std::size_t i = 0; i < c.points.size(); ++i)
      if (c.normals[i].allFinite()) points.push_back(c.points[i]), normals.push_back(c.normals[i]);
    c.points = std::move(points), c.normals = std::move(normals);
    return c;
  };
  static const shape::Completion box = make(0), mug = make(1);
  return which == 0 ? box : mug;
}

void BM_PoissonDepth7(benchmark::State& state) {
  const shape::Completion& c = completed(static_cast<int>(state.range(0)));
  shape::PoissonParams pp;
  pp.depth = 7;
  std::size_t faces = 0;
  for (auto _ : state) {
    const TriangleMesh mesh = shape::poisson_mesh(c.points, c.normals, {}, pp);
    faces = mesh.faces.size();
    benchmark::DoNotOptimize(mesh.faces.data());
  }
  state.counters["points"] = static_cast<double>(c.points.size());
  state.counters["faces"] = static_cast<double>(faces);
}
BENCHMARK(BM_PoissonDepth7)
    ->Arg(0)
    ->Arg(1)
    ->ArgNames({"object(0=box,1=mug)"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

// The box's completed points and normals for a peer: "x y z nx ny nz" per line.
void export_data(const std::string& path) {
  const shape::Completion& c = completed(0);
  std::ofstream out = tabletop::bench::open_export(path, "shape_bench");
  for (std::size_t i = 0; i < c.points.size(); ++i)
    out << c.points[i].x() << " " << c.points[i].y() << " " << c.points[i].z() << " "
        << c.normals[i].x() << " " << c.normals[i].y() << " " << c.normals[i].z() << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  return tabletop::bench::main_with_export(argc, argv, &export_data);
}
