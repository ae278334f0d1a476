#include "tabletop/segment/entropy_features.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "tabletop/core/error.hpp"

namespace tabletop::segment {
namespace {

// A box side shorter than this is degenerate: its points all go to the middle bin.
constexpr double kDegenerateSideM = 1e-9;

[[noreturn]] void fail_with(const std::string& what) {
  throw DataError("entropy features: " + what);
}

// Bin of coordinate t in [-side/2, side/2] split into n bins; out-of-range values are clamped.
int bin_of(double t, double side, int n) {
  if (side < kDegenerateSideM) return n / 2;
  const int b = static_cast<int>(std::floor((t / side + 0.5) * n));
  return std::clamp(b, 0, n - 1);
}

int grid_cells(const EntropyParams& p) {
  return static_cast<int>(std::lround(p.grid_size_m / p.grid_cell_m));
}

}  // namespace

double hue_degrees(const Rgb& c) {
  const double r = c.r, g = c.g, b = c.b;
  const double mx = std::max({r, g, b});
  const double mn = std::min({r, g, b});
  const double d = mx - mn;
  if (d <= 0) return 0.0;
  double h = 0;
  if (mx == r) {
    h = 60.0 * (g - b) / d;
  } else if (mx == g) {
    h = 120.0 + 60.0 * (b - r) / d;
  } else {
    h = 240.0 + 60.0 * (r - g) / d;
  }
  if (h < 0) h += 360.0;
  return h >= 360.0 ? h - 360.0 : h;
}

double normalized_entropy(const std::vector<double>& counts) {
  if (!(counts.size() >= 2))
    fail_with("a histogram needs at least 2 bins, got " + std::to_string(counts.size()));
  double total = 0;
  for (double c : counts) {
    if (!(std::isfinite(c) && c >= 0))
      fail_with("histogram count " + std::to_string(c) + " is invalid");
    total += c;
  }
  if (!(total > 0)) fail_with("the histogram is empty");
  double h = 0;
  for (double c : counts) {
    if (c > 0) {
      const double p = c / total;
      h -= p * std::log(p);
    }
  }
  return h / std::log(static_cast<double>(counts.size()));
}

OrientedBox table_aligned_box(const std::vector<Eigen::Vector3f>& points) {
  if (!(!points.empty())) fail_with("a segment needs at least one point");
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3f& p : points) {
    if (!(p.allFinite())) fail_with("a segment point is not finite");
    mean += p.head<2>().cast<double>();
  }
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector3f& p : points) {
    const Eigen::Vector2d d = p.head<2>().cast<double>() - mean;
    cov.noalias() += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(cov);
  Eigen::Vector2d major = solver.eigenvectors().col(1);  // eigenvalues ascending
  if (major.x() < 0 || (major.x() == 0 && major.y() < 0)) major = -major;
  OrientedBox box;
  box.axes.col(0) = Eigen::Vector3d(major.x(), major.y(), 0);
  box.axes.col(2) = Eigen::Vector3d::UnitZ();
  box.axes.col(1) = box.axes.col(2).cross(box.axes.col(0));
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const Eigen::Vector3f& p : points) {
    const Eigen::Vector3d q = box.axes.transpose() * p.cast<double>();
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  box.extent_m = hi - lo;
  box.center = box.axes * (0.5 * (lo + hi));
  return box;
}

void validate(const EntropyParams& p) {
  auto fail = [](const std::string& field, double value, const std::string& rule) {
    std::ostringstream os;
    os << "entropy params: " << field << " = " << value << " " << rule;
    throw DataError(os.str());
  };
  if (p.hue_bins < 2) fail("hue_bins", p.hue_bins, "must be at least 2");
  if (p.bb_bins < 2) fail("bb_bins", p.bb_bins, "must be at least 2");
  if (!(std::isfinite(p.grid_cell_m) && p.grid_cell_m > 0)) {
    fail("grid_cell_m", p.grid_cell_m, "must be finite and > 0");
  }
  if (!(std::isfinite(p.grid_size_m) && p.grid_size_m > 0)) {
    fail("grid_size_m", p.grid_size_m, "must be finite and > 0");
  }
  const double ratio = p.grid_size_m / p.grid_cell_m;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * std::max(1.0, ratio) || std::round(ratio) < 2 ||
      std::round(ratio) > 400) {
    fail("grid_size_m", p.grid_size_m,
         "must be a whole number (2 to 400) of grid_cell_m = " + std::to_string(p.grid_cell_m));
  }
}

const char* feature_name(Feature f) {
  switch (f) {
    case Feature::kHue:
      return "hue";
    case Feature::kBbVoxels:
      return "bb_voxels";
    case Feature::kGridVoxels:
      return "grid_voxels";
    case Feature::kBbX:
      return "bb_x";
    case Feature::kBbY:
      return "bb_y";
    case Feature::kBbZ:
      return "bb_z";
    case Feature::kGridX:
      return "grid_x";
    case Feature::kGridY:
      return "grid_y";
    case Feature::kGridZ:
      return "grid_z";
  }
  return "?";
}

std::array<Feature, kFeatureCount> all_features() {
  return {Feature::kHue, Feature::kBbVoxels, Feature::kGridVoxels, Feature::kBbX,  Feature::kBbY,
          Feature::kBbZ, Feature::kGridX,    Feature::kGridY,      Feature::kGridZ};
}

std::vector<Feature> combined_features() {
  return {Feature::kHue,   Feature::kGridVoxels, Feature::kBbVoxels, Feature::kGridX,
          Feature::kGridY, Feature::kGridZ,      Feature::kBbY};
}

EntropyFeatures entropy_features(const std::vector<Eigen::Vector3f>& points,
                                 const std::vector<Rgb>& colours, const EntropyParams& params) {
  validate(params);
  if (!(points.size() == colours.size()))
    fail_with(std::to_string(points.size()) + " points but " + std::to_string(colours.size()) +
              " colours");
  EntropyFeatures out;
  out.box = table_aligned_box(points);
  const int nb = params.bb_bins;
  const int ng = grid_cells(params);
  const double gs = params.grid_size_m;
  std::vector<double> hue(params.hue_bins, 0.0);
  std::vector<double> bb_vox(static_cast<std::size_t>(nb) * nb * nb, 0.0);
  std::vector<double> grid_vox(static_cast<std::size_t>(ng) * ng * ng, 0.0);
  std::array<std::vector<double>, 3> bb_slice, grid_slice;
  for (int a = 0; a < 3; ++a) {
    bb_slice[a].assign(nb, 0.0);
    grid_slice[a].assign(ng, 0.0);
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int hb = std::min(params.hue_bins - 1,
                            static_cast<int>(hue_degrees(colours[i]) / 360.0 * params.hue_bins));
    hue[hb] += 1;
    const Eigen::Vector3d q = out.box.to_box(points[i].cast<double>());
    std::array<int, 3> b{}, g{};
    for (int a = 0; a < 3; ++a) {
      b[a] = bin_of(q[a], out.box.extent_m[a], nb);
      g[a] = bin_of(q[a], gs, ng);
      bb_slice[a][b[a]] += 1;
      grid_slice[a][g[a]] += 1;
    }
    bb_vox[(static_cast<std::size_t>(b[2]) * nb + b[1]) * nb + b[0]] += 1;
    grid_vox[(static_cast<std::size_t>(g[2]) * ng + g[1]) * ng + g[0]] += 1;
  }
  auto set = [&out](Feature f, const std::vector<double>& h) {
    out.value[static_cast<int>(f)] = normalized_entropy(h);
  };
  set(Feature::kHue, hue);
  set(Feature::kBbVoxels, bb_vox);
  set(Feature::kGridVoxels, grid_vox);
  set(Feature::kBbX, bb_slice[0]);
  set(Feature::kBbY, bb_slice[1]);
  set(Feature::kBbZ, bb_slice[2]);
  set(Feature::kGridX, grid_slice[0]);
  set(Feature::kGridY, grid_slice[1]);
  set(Feature::kGridZ, grid_slice[2]);
  return out;
}

}  // namespace tabletop::segment
