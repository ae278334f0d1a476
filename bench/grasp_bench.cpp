// Benchmarks of study 7's descriptors on one 640 x 480 image: the shape-context patch descriptor
// (contour extraction, 300 log-polar histograms, patch sums at three window sizes) and the
// filter-bank descriptor (17 filters, absolute and squared energies at three window sizes).
// Target: under 50 ms per image for either.
#include <benchmark/benchmark.h>

#include <cmath>

#include "tabletop/core/rng.hpp"
#include "tabletop/grasp/filter_bank.hpp"
#include "tabletop/grasp/shape_context.hpp"

namespace {

using namespace tabletop;

// A textured mug-like silhouette (an ellipse with a ring handle) on a noisy background.
struct Scene {
  RgbImage image;
  Mask mask;
};

const Scene& scene() {
  static const Scene s = [] {
    Scene out;
    out.image = {640, 480, std::vector<std::uint8_t>(640 * 480 * 3)};
    out.mask = Mask(640, 480, 0);
    Rng rng(7);
    for (int y = 0; y < 480; ++y)
      for (int x = 0; x < 640; ++x) {
        const double ex = (x - 300.0) / 90, ey = (y - 250.0) / 120;
        const double hr = std::hypot(x - 400.0, y - 250.0);
        const bool body = ex * ex + ey * ey <= 1, handle = hr >= 35 && hr <= 55 && x > 380;
        const bool on = body || handle;
        out.mask.at(x, y) = on;
        for (int k = 0; k < 3; ++k)
          out.image.rgb[out.image.index(x, y) + k] = static_cast<std::uint8_t>(std::clamp(
              (on ? 180.0 + 30 * std::sin(0.2 * x + k) : 60.0) + rng.normal(0, 8), 0.0, 255.0));
      }
    return out;
  }();
  return s;
}

void BM_ShapeContextDescriptor(benchmark::State& state) {
  const Scene& s = scene();
  const grasp::ShapeContextParams p;
  int dim = 0;
  for (auto _ : state) {
    Rng rng(1);
    const auto pts = grasp::object_contour(s.image, s.mask, p, rng);
    const auto h = grasp::shape_context_histograms(pts, p);
    const auto f = grasp::shape_context_patches(pts, h, s.image.width, s.image.height, p);
    dim = f.dim;
    benchmark::DoNotOptimize(f.data.data());
  }
  state.counters["dim"] = dim;
}
BENCHMARK(BM_ShapeContextDescriptor)->Unit(benchmark::kMillisecond);

void BM_FilterBankDescriptor(benchmark::State& state) {
  const Scene& s = scene();
  int dim = 0;
  for (auto _ : state) {
    const auto f = grasp::filter_bank_patches(s.image, {});
    dim = f.dim;
    benchmark::DoNotOptimize(f.data.data());
  }
  state.counters["dim"] = dim;
}
BENCHMARK(BM_FilterBankDescriptor)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
