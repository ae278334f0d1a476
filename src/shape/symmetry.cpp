#include "tabletop/shape/symmetry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace tabletop::shape {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFar = 1e30;  // "no site" in the squared-distance transform
// A float depth is within 2^-24 of the double it stores; 1e-6 leaves room for the projection.
constexpr double kDepthStorageRelTolerance = 1e-6;

[[noreturn]] void bad(const std::string& field, const std::string& rule, double value) {
  throw std::invalid_argument("search_symmetry: " + field + " " + rule + ", got " +
                              std::to_string(value));
}

void check_view(const ViewGeometry& view) {
  const std::size_t pixels = static_cast<std::size_t>(std::max(view.width, 0)) *
                             static_cast<std::size_t>(std::max(view.height, 0));
  if (view.width < 1) bad("view.width", "must be >= 1", view.width);
  if (view.height < 1) bad("view.height", "must be >= 1", view.height);
  if (view.depth_m.size() != pixels)
    bad("view.depth_m.size()", "must be width x height", static_cast<double>(view.depth_m.size()));
  if (view.mask.size() != pixels)
    bad("view.mask.size()", "must be width x height", static_cast<double>(view.mask.size()));
  if (!(view.fx > 0) || !(view.fy > 0))
    bad("view.fx, fy", "must be > 0", std::min(view.fx, view.fy));
}

void check_params(const SymmetryParams& p) {
  if (p.orientations < 1) bad("params.orientations", "must be >= 1", p.orientations);
  if (p.shifts < 1) bad("params.shifts", "must be >= 1", p.shifts);
  if (!(p.max_orientation_deg >= 0))
    bad("params.max_orientation_deg", "must be >= 0", p.max_orientation_deg);
  if (!(p.max_shift_m >= 0)) bad("params.max_shift_m", "must be >= 0", p.max_shift_m);
  if (!(p.plaus_max > 0.5 && p.plaus_max <= 1.0))
    bad("params.plaus_max", "must be in (0.5, 1]", p.plaus_max);
  if (!(p.delta_max_m > 0)) bad("params.delta_max_m", "must be > 0", p.delta_max_m);
}

// Felzenszwalb & Huttenlocher's 1D squared-distance transform with the argmin: d[p] = min_q
// (p - q)^2 + f[q] and at[p] the minimising q (-1 when every f is kFar).
void transform_1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& at) {
  const int n = static_cast<int>(f.size());
  std::vector<int> v(static_cast<std::size_t>(n));
  std::vector<double> z(static_cast<std::size_t>(n) + 1);
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[static_cast<std::size_t>(q)] >= kFar) continue;
    while (k >= 0) {
      const int r = v[static_cast<std::size_t>(k)];
      const double s = ((f[static_cast<std::size_t>(q)] + double(q) * q) -
                        (f[static_cast<std::size_t>(r)] + double(r) * r)) /
                       (2.0 * (q - r));
      if (s <= z[static_cast<std::size_t>(k)]) {
        --k;
      } else {
        break;
      }
    }
    ++k;
    v[static_cast<std::size_t>(k)] = q;
    z[static_cast<std::size_t>(k)] =
        k == 0
            ? -std::numeric_limits<double>::infinity()
            : ((f[static_cast<std::size_t>(q)] + double(q) * q) -
               (f[static_cast<std::size_t>(v[static_cast<std::size_t>(k) - 1])] +
                double(v[static_cast<std::size_t>(k) - 1]) * v[static_cast<std::size_t>(k) - 1])) /
                  (2.0 * (q - v[static_cast<std::size_t>(k) - 1]));
    z[static_cast<std::size_t>(k) + 1] = std::numeric_limits<double>::infinity();
  }
  d.assign(static_cast<std::size_t>(n), kFar);
  at.assign(static_cast<std::size_t>(n), -1);
  if (k < 0) return;
  int j = 0;
  for (int p = 0; p < n; ++p) {
    while (z[static_cast<std::size_t>(j) + 1] < p) ++j;
    const int q = v[static_cast<std::size_t>(j)];
    d[static_cast<std::size_t>(p)] = double(p - q) * (p - q) + f[static_cast<std::size_t>(q)];
    at[static_cast<std::size_t>(p)] = q;
  }
}

double clamp01(double x) { return std::min(std::max(x, 0.0), 1.0); }

}  // namespace

const char* to_string(Visibility v) {
  switch (v) {
    case Visibility::kOccluded:
      return "occluded";
    case Visibility::kOnSurface:
      return "on_surface";
    case Visibility::kInFrontOfSurface:
      return "in_front_of_surface";
    case Visibility::kOutsideMask:
      return "outside_mask";
    case Visibility::kOutsideImage:
      return "outside_image";
  }
  return "?";
}

Eigen::Vector3d mirror(const Eigen::Vector3d& q, const SymmetryPlane& plane) {
  const double s = (q.head<2>() - plane.point).dot(plane.normal);
  Eigen::Vector3d out = q;
  out.head<2>() -= 2.0 * s * plane.normal;
  return out;
}

std::vector<int> nearest_mask_pixel(const ViewGeometry& view) {
  check_view(view);
  const int w = view.width, h = view.height;
  const auto site = [&](int u, int v) {
    const std::size_t i = static_cast<std::size_t>(v) * w + u;
    return view.mask[i] && std::isfinite(view.depth_m[i]);
  };
  // Columns first: nearest site row for every (u, v) within column u.
  std::vector<double> col_d(static_cast<std::size_t>(w) * h);
  std::vector<int> col_at(static_cast<std::size_t>(w) * h);
  std::vector<double> f, d;
  std::vector<int> at;
  for (int u = 0; u < w; ++u) {
    f.assign(static_cast<std::size_t>(h), kFar);
    for (int v = 0; v < h; ++v)
      if (site(u, v)) f[static_cast<std::size_t>(v)] = 0.0;
    transform_1d(f, d, at);
    for (int v = 0; v < h; ++v) {
      col_d[static_cast<std::size_t>(v) * w + u] = d[static_cast<std::size_t>(v)];
      col_at[static_cast<std::size_t>(v) * w + u] = at[static_cast<std::size_t>(v)];
    }
  }
  // Then rows over the column distances.
  std::vector<int> out(static_cast<std::size_t>(w) * h, -1);
  for (int v = 0; v < h; ++v) {
    f.assign(col_d.begin() + static_cast<std::ptrdiff_t>(v) * w,
             col_d.begin() + static_cast<std::ptrdiff_t>(v + 1) * w);
    transform_1d(f, d, at);
    for (int u = 0; u < w; ++u) {
      const int uu = at[static_cast<std::size_t>(u)];
      if (uu < 0) continue;
      const int vv = col_at[static_cast<std::size_t>(v) * w + uu];
      out[static_cast<std::size_t>(v) * w + u] = vv * w + uu;
    }
  }
  return out;
}

Plausibility point_plausibility(const Eigen::Vector3d& q, const ViewGeometry& view,
                                const std::vector<int>& nearest, const SymmetryParams& params) {
  Plausibility out;
  const Eigen::Vector3d c = view.camera_from_table * q;
  const double floor_value = 0.5;
  out.value = floor_value;
  if (!(c.z() > 0)) return out;
  const double u = view.fx * c.x() / c.z() + view.cx, v = view.fy * c.y() / c.z() + view.cy;
  const long iu = std::lround(u), iv = std::lround(v);
  if (iu < 0 || iv < 0 || iu >= view.width || iv >= view.height) return out;
  const std::size_t i = static_cast<std::size_t>(iv) * view.width + static_cast<std::size_t>(iu);
  const int p = nearest[i];
  if (p < 0) return out;
  const double zp = view.depth_m[static_cast<std::size_t>(p)];
  out.delta_m = std::abs(c.z() - zp);
  const double ramp = clamp01(out.delta_m / params.delta_max_m);
  const bool in_mask = view.mask[i] != 0;
  // Depths are stored as float: within its rounding a point is on the observed surface.
  const double on_surface = kDepthStorageRelTolerance * zp;
  if (in_mask && c.z() >= zp - on_surface) {
    out.visibility = out.delta_m <= on_surface ? Visibility::kOnSurface : Visibility::kOccluded;
    out.value = params.plaus_max - (params.plaus_max - 0.5) * ramp;  // eq. 6.3
  } else {
    out.visibility = in_mask ? Visibility::kInFrontOfSurface : Visibility::kOutsideMask;
    out.value = params.plaus_max * (1.0 - ramp);  // eq. 6.4
  }
  return out;
}

SymmetryResult search_symmetry(const std::vector<Eigen::Vector3d>& cloud, const ViewGeometry& view,
                               const SymmetryParams& params) {
  check_view(view);
  check_params(params);
  SymmetryResult out;
  if (cloud.size() < 3) {
    out.status = "too_few_points";
    return out;
  }
  const std::vector<int> nearest = nearest_mask_pixel(view);
  if (std::all_of(nearest.begin(), nearest.end(), [](int p) { return p < 0; })) {
    out.status = "no_mask";
    return out;
  }
  // Footprint: centroid and principal axes (eq. 6.1).
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : cloud) c += p.head<2>();
  c /= static_cast<double>(cloud.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : cloud) cov += (p.head<2>() - c) * (p.head<2>() - c).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  out.centroid = c;
  out.minor = eig.eigenvectors().col(0);
  out.major = eig.eigenvectors().col(1);
  // Inverse viewing direction on the table (eq. 6.2): from c towards the camera centre.
  const Eigen::Vector3d eye = view.camera_from_table.inverse().translation();
  Eigen::Vector2d vdir = eye.head<2>() - c;
  const bool overhead = vdir.norm() < 1e-9;
  if (!overhead) vdir.normalize();
  // The plane contains the eigenvector most perpendicular to v; its normal is the other one.
  const bool major_in_plane =
      overhead || std::abs(out.major.dot(vdir)) <= std::abs(out.minor.dot(vdir));
  Eigen::Vector2d n0 = major_in_plane ? out.minor : out.major;
  if (!overhead && n0.dot(vdir) > 0) n0 = -n0;  // positive shifts move away from the camera
  out.first.point = c;
  out.first.normal = n0;

  std::vector<double> alphas, shifts;
  const int na = params.shift_only ? 1 : params.orientations;
  for (int i = 0; i < na; ++i)
    alphas.push_back(
        na == 1 ? 0.0 : (-1.0 + 2.0 * i / (na - 1)) * params.max_orientation_deg * kPi / 180);
  for (int j = 0; j < params.shifts; ++j)
    shifts.push_back(
        params.shifts == 1 ? 0.0 : (-1.0 + 2.0 * j / (params.shifts - 1)) * params.max_shift_m);
  double best_score = -std::numeric_limits<double>::infinity();
  for (const double a : alphas) {
    const Eigen::Vector2d n = Eigen::Rotation2Dd(a) * n0;
    double lo = 0, hi = 0;  // the footprint's extent along n from the centroid
    for (const auto& p : cloud) {
      const double t = (p.head<2>() - c).dot(n);
      lo = std::min(lo, t), hi = std::max(hi, t);
    }
    for (const double d : shifts) {
      Hypothesis h;
      h.plane = {c + d * n, n, a, d};
      h.outside_footprint = params.within_footprint && (d < lo || d > hi);
      double sum_in = 0, sum_out = 0;
      for (const auto& p : cloud) {
        const Plausibility pl = point_plausibility(mirror(p, h.plane), view, nearest, params);
        const bool inside = pl.visibility == Visibility::kOccluded ||
                            pl.visibility == Visibility::kOnSurface ||
                            pl.visibility == Visibility::kInFrontOfSurface;
        (inside ? sum_in : sum_out) += pl.value;
        ++(inside ? h.inside : h.outside);
      }
      h.mean_inside = h.inside ? sum_in / static_cast<double>(h.inside) : params.plaus_max;
      h.mean_outside = h.outside ? sum_out / static_cast<double>(h.outside) : params.plaus_max;
      h.score = h.mean_inside + h.mean_outside;  // eq. 6.5, as read here
      if (!h.outside_footprint && h.score > best_score) {
        best_score = h.score;
        out.best = out.hypotheses.size();
      }
      out.hypotheses.push_back(h);
    }
  }
  const SymmetryPlane& plane = out.hypotheses[out.best].plane;
  for (const auto& p : cloud) {
    out.mirrored.push_back(mirror(p, plane));
    out.plausibility.push_back(
        point_plausibility(out.mirrored.back(), view, nearest, params).value);
  }
  return out;
}

}  // namespace tabletop::shape
