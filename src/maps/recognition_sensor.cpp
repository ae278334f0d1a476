#include "tabletop/maps/recognition_sensor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Dense>

#include "tabletop/core/rng.hpp"

namespace tabletop::maps {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Halvings of a Gauss-Newton step tried before the refinement gives up on it.
constexpr int kMaxStepHalvings = 10;
// Levenberg damping of the normal equations, relative to their mean diagonal: enough to solve a
// rank-deficient system (few points outside a filled footprint) in its range, far too small to
// shorten a well-posed step.
constexpr double kRelativeDamping = 1e-9;
// k = ceil(f N) with this relative slack, so that 0.9 * 10 (9.000000000000002) counts as 9.
constexpr double kCountSlack = 1e-12;
// Cells farther than this many blur sigmas beyond the circumradius have p < Phi(-10) < 1e-23.
constexpr double kFootprintReachSigmas = 10.0;
// The refinement has converged once a step moves the shape by less than this fraction of
// distance_map_cell_m.
constexpr double kConvergedCellFraction = 0.01;
// inlier_distance_m in point noise sigmas (RansacParams::inlier_distance_m): the blur of a filled
// footprint's residual.
constexpr double kInlierNoiseSigmas = 2.5;
// A filled residual's -log Phi below this (a point over 7.6 sigmas inside) counts as zero.
constexpr double kNegligibleLogLikelihood = 1e-14;

template <typename T>
[[noreturn]] void bad(const char* fn, const std::string& field, const std::string& rule,
                      const T& value) {
  std::ostringstream s;
  s.precision(17);
  s << fn << ": " << field << " " << rule << ", got " << value;
  throw std::invalid_argument(s.str());
}

void require_positive_finite(const char* fn, const std::string& field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) bad(fn, field, "must be finite and > 0", value);
}

void require_finite(const char* fn, const std::string& field, double value) {
  if (!std::isfinite(value)) bad(fn, field, "must be finite", value);
}

std::string xy(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

void check_params(const char* fn, const RansacParams& p) {
  if (p.iterations < 1) bad(fn, "params.iterations", "must be >= 1", p.iterations);
  if (p.refine_iterations < 0) {
    bad(fn, "params.refine_iterations", "must be >= 0", p.refine_iterations);
  }
  if (!(p.box_enclose_fraction > 0.0 && p.box_enclose_fraction <= 1.0)) {
    bad(fn, "params.box_enclose_fraction", "must be in (0, 1]", p.box_enclose_fraction);
  }
  require_positive_finite(fn, "params.distance_map_cell_m", p.distance_map_cell_m);
  require_positive_finite(fn, "params.inlier_distance_m", p.inlier_distance_m);
  if (!(p.filled_interior_fraction >= 0.0 && p.filled_interior_fraction <= 1.0)) {
    bad(fn, "params.filled_interior_fraction", "must be in [0, 1]", p.filled_interior_fraction);
  }
}

void check_points(const char* fn, const std::vector<Eigen::Vector2d>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      bad(fn, "points[" + std::to_string(i) + "]", "must be finite", xy(points[i]));
    }
  }
}

void check_shape(const char* fn, const KnownShape& shape) {
  switch (shape.kind) {
    case KnownShape::Kind::kCylinder:
      require_positive_finite(fn, "shape.radius_m", shape.radius_m);
      return;
    case KnownShape::Kind::kBox:
      require_positive_finite(fn, "shape.side_x_m", shape.side_x_m);
      require_positive_finite(fn, "shape.side_y_m", shape.side_y_m);
      return;
  }
  bad(fn, "shape.kind", "must be kCylinder or kBox", static_cast<int>(shape.kind));
}

void check_footprint(const char* fn, const FootprintParams& f) {
  require_positive_finite(fn, "footprint.sigma_along_m", f.sigma_along_m);
  require_positive_finite(fn, "footprint.sigma_across_m", f.sigma_across_m);
}

/// Median of a non-empty vector (the mean of the two middle values for an even size); reorders.
double median(std::vector<double>& v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  const double upper = v[mid];
  if (v.size() % 2 == 1) return upper;
  return 0.5 * (*std::max_element(v.begin(), v.begin() + mid) + upper);
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

/// Two distinct indices in [0, n), n >= 2, uniform over ordered pairs.
std::pair<std::size_t, std::size_t> draw_pair(Rng& rng, std::size_t n) {
  const std::size_t i = rng.uniform_index(n);
  std::size_t j = rng.uniform_index(n - 1);
  if (j >= i) ++j;
  return {i, j};
}

struct Pose {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double yaw = 0.0;
};

/// Signed distance of a point to a footprint and its gradient with respect to (cx, cy, yaw).
struct Residual {
  double sdf = 0.0;
  Eigen::Vector3d grad = Eigen::Vector3d::Zero();
};

/// The footprint as the fit sees it: a circle of radius r, or a rectangle of half sides (hx, hy).
struct Footprint {
  bool is_box = false;
  double r = 0.0;
  double hx = 0.0;
  double hy = 0.0;

  static Footprint of(const KnownShape& shape) {
    if (shape.kind == KnownShape::Kind::kBox) {
      return {true, 0.0, 0.5 * shape.side_x_m, 0.5 * shape.side_y_m};
    }
    return {false, shape.radius_m, 0.0, 0.0};
  }

  /// Circumradius: how far a point of the outline moves per radian of yaw at most.
  double extent() const { return is_box ? std::hypot(hx, hy) : r; }

  double sdf(const Pose& pose, const Eigen::Vector2d& p) const {
    if (!is_box) return (p - pose.center).norm() - r;
    const double cs = std::cos(pose.yaw), sn = std::sin(pose.yaw);
    const Eigen::Vector2d w = p - pose.center;
    const double dx = std::abs(cs * w.x() + sn * w.y()) - hx;
    const double dy = std::abs(-sn * w.x() + cs * w.y()) - hy;
    if (dx > 0.0 || dy > 0.0) return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
    return std::max(dx, dy);
  }

  Residual residual(const Pose& pose, const Eigen::Vector2d& p) const {
    Residual out;
    const Eigen::Vector2d w = p - pose.center;
    if (!is_box) {
      const double rho = w.norm();
      out.sdf = rho - r;
      if (rho > 0.0) out.grad.head<2>() = -w / rho;
      return out;
    }
    // q: the point in the box frame, q = R(yaw)^T w; dq / dyaw = (q_y, -q_x).
    const double cs = std::cos(pose.yaw), sn = std::sin(pose.yaw);
    const Eigen::Vector2d q(cs * w.x() + sn * w.y(), -sn * w.x() + cs * w.y());
    const double sx = q.x() < 0.0 ? -1.0 : 1.0;
    const double sy = q.y() < 0.0 ? -1.0 : 1.0;
    const double dx = std::abs(q.x()) - hx;
    const double dy = std::abs(q.y()) - hy;
    Eigen::Vector2d g;  // d sdf / d q
    if (dx > 0.0 || dy > 0.0) {
      const double ox = std::max(dx, 0.0), oy = std::max(dy, 0.0);
      out.sdf = std::hypot(ox, oy);
      g = Eigen::Vector2d(ox * sx, oy * sy) / out.sdf;
    } else if (dx >= dy) {
      out.sdf = dx;
      g = Eigen::Vector2d(sx, 0.0);
    } else {
      out.sdf = dy;
      g = Eigen::Vector2d(0.0, sy);
    }
    // d sdf / d p = R g, and the centre moves the point the other way.
    const Eigen::Vector2d g_world(cs * g.x() - sn * g.y(), sn * g.x() + cs * g.y());
    out.grad = Eigen::Vector3d(-g_world.x(), -g_world.y(), g.x() * q.y() - g.y() * q.x());
    return out;
  }
};

/// The distance the refinement minimises: to the outline, or to the filled footprint.
double refine_distance(double sdf, bool filled) {
  return filled ? std::max(sdf, 0.0) : std::abs(sdf);
}

/// Residual of a point against a filled footprint blurred by the point noise sigma (see
/// fit_cylinder): e = sigma sqrt(2 L) with L = -log Phi(-sdf / sigma), the point's negative log
/// likelihood under that blur, so that e -> max(sdf, 0) far from the outline; and de / dsdf.
/// Unlike max(sdf, 0), it also uses the points just inside the outline, which halves the variance
/// of a filled fit's yaw.
std::pair<double, double> soft_filled(double sdf, double sigma) {
  const double z = sdf / sigma;
  const double tail = 0.5 * std::erfc(z / std::numbers::sqrt2);  // Phi(-z)
  double l = 0.0;
  double mills = 0.0;  // phi(z) / Phi(-z), the inverse Mills ratio
  if (tail > 1e-300) {
    l = -std::log(tail);
    mills = std::exp(-0.5 * z * z) / std::sqrt(2.0 * kPi) / tail;
  } else {
    l = 0.5 * z * z + std::log(z * std::sqrt(2.0 * kPi));
    mills = z;
  }
  if (l < kNegligibleLogLikelihood) return {0.0, 0.0};
  const double e = sigma * std::sqrt(2.0 * l);
  return {e, sigma * mills / e * sigma};
}

/// Trimmed rectangle of fit_box: in the frame rotated by yaw, [u_(m), u_(N-1-m)] x
/// [v_(m), v_(N-1-m)] with the largest m that leaves at least k points inside.
class TrimmedRectangle {
 public:
  explicit TrimmedRectangle(const std::vector<Eigen::Vector2d>& points)
      : points_(points),
        u_(points.size()),
        v_(points.size()),
        su_(points.size()),
        sv_(points.size()) {}

  struct Result {
    double area = kInf;
    Eigen::Vector2d center = Eigen::Vector2d::Zero();  // table frame
    double extent_u = 0.0;                             // along yaw
    double extent_v = 0.0;                             // along yaw + pi / 2
  };

  Result fit(double yaw, std::size_t k) {
    const std::size_t n = points_.size();
    const double cs = std::cos(yaw), sn = std::sin(yaw);
    for (std::size_t i = 0; i < n; ++i) {
      u_[i] = cs * points_[i].x() + sn * points_[i].y();
      v_[i] = -sn * points_[i].x() + cs * points_[i].y();
    }
    su_ = u_;
    sv_ = v_;
    std::sort(su_.begin(), su_.end());
    std::sort(sv_.begin(), sv_.end());
    // count(m) does not increase with m (the rectangles are nested) and count(0) = n >= k.
    std::size_t lo = 0, hi = (n - 1) / 2;
    while (lo < hi) {
      const std::size_t mid = (lo + hi + 1) / 2;
      if (count(mid) >= k) {
        lo = mid;
      } else {
        hi = mid - 1;
      }
    }
    const double u0 = su_[lo], u1 = su_[n - 1 - lo];
    const double v0 = sv_[lo], v1 = sv_[n - 1 - lo];
    Result out;
    out.extent_u = u1 - u0;
    out.extent_v = v1 - v0;
    out.area = out.extent_u * out.extent_v;
    const double uc = 0.5 * (u0 + u1), vc = 0.5 * (v0 + v1);
    out.center = Eigen::Vector2d(cs * uc - sn * vc, sn * uc + cs * vc);
    return out;
  }

 private:
  std::size_t count(std::size_t m) const {
    const std::size_t n = points_.size();
    const double u0 = su_[m], u1 = su_[n - 1 - m];
    const double v0 = sv_[m], v1 = sv_[n - 1 - m];
    std::size_t inside = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (u_[i] >= u0 && u_[i] <= u1 && v_[i] >= v0 && v_[i] <= v1) ++inside;
    }
    return inside;
  }

  const std::vector<Eigen::Vector2d>& points_;
  std::vector<double> u_, v_;    // rotated coordinates, in point order
  std::vector<double> su_, sv_;  // the same, sorted
};

/// Gauss-Newton alignment of the points with the footprint's distance (see fit_cylinder).
Pose refine(const std::vector<Eigen::Vector2d>& points, const Footprint& shape, Pose pose,
            bool filled, double gate_start_m, const RansacParams& params) {
  const double tau = params.inlier_distance_m;
  const double sigma = tau / kInlierNoiseSigmas;
  const double converged_m = kConvergedCellFraction * params.distance_map_cell_m;
  std::vector<std::size_t> active;
  active.reserve(points.size());
  double gate = std::max(tau, gate_start_m);
  for (int it = 0; it < params.refine_iterations; ++it, gate = std::max(tau, 0.5 * gate)) {
    const bool final_gate = gate <= tau;
    active.clear();
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    double cost = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Residual r = shape.residual(pose, points[i]);
      if (filled ? !(r.sdf <= gate) : !(std::abs(r.sdf) <= gate)) continue;
      active.push_back(i);
      double e = r.sdf;
      Eigen::Vector3d g = r.grad;
      if (filled) {
        const auto [se, sd] = soft_filled(r.sdf, sigma);
        e = se;
        g *= sd;
      }
      if (e == 0.0) continue;  // inside a filled footprint: no cost, no gradient
      a.noalias() += g * g.transpose();
      b += g * e;
      cost += e * e;
    }
    if (active.empty() || cost == 0.0) {
      if (final_gate) break;
      continue;
    }
    // Parameters no residual depends on (the yaw of a circle) stay put.
    for (int j = 0; j < 3; ++j) {
      if (a(j, j) <= 0.0) {
        a.row(j).setZero();
        a.col(j).setZero();
        a(j, j) = 1.0;
        b(j) = 0.0;
      }
    }
    a.diagonal().array() += kRelativeDamping * a.trace() / 3.0;
    Eigen::Vector3d step = -a.ldlt().solve(b);
    if (!step.allFinite()) break;
    bool accepted = false;
    for (int h = 0; h <= kMaxStepHalvings && !accepted; ++h, step *= 0.5) {
      const Pose trial{pose.center + step.head<2>(), pose.yaw + step(2)};
      double trial_cost = 0.0;
      for (const std::size_t i : active) {
        const double s = shape.sdf(trial, points[i]);
        const double e = filled ? soft_filled(s, sigma).first : s;
        trial_cost += e * e;
      }
      if (trial_cost < cost) {
        pose = trial;
        accepted = true;
        break;
      }
    }
    const double moved_m = step.head<2>().norm() + std::abs(step(2)) * shape.extent();
    if (final_gate && (!accepted || moved_m < converged_m)) break;
  }
  return pose;
}

/// Start of the refinement gate at `pose`: max(inlier_distance_m, 2 * median outline distance).
double gate_start(const std::vector<Eigen::Vector2d>& points, const Footprint& shape,
                  const Pose& pose, const RansacParams& params) {
  std::vector<double> distance(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    distance[i] = std::abs(shape.sdf(pose, points[i]));
  }
  return std::max(params.inlier_distance_m, 2.0 * median(distance));
}

/// Whether the points fill the footprint at `pose` (RansacParams::filled_interior_fraction): of
/// the points within inlier_distance_m of the outline or inside it, the share deeper inside.
bool fills(const std::vector<Eigen::Vector2d>& points, const Footprint& shape, const Pose& pose,
           const RansacParams& params) {
  const double tau = params.inlier_distance_m;
  std::size_t near = 0, deep = 0;
  for (const Eigen::Vector2d& p : points) {
    const double s = shape.sdf(pose, p);
    if (s > tau) continue;
    ++near;
    if (s < -tau) ++deep;
  }
  return near > 0 && static_cast<double>(deep) >= params.filled_interior_fraction * near;
}

/// Mean over all points of min(e, inlier_distance_m)^2, e the refinement residual.
double truncated_score(const std::vector<Eigen::Vector2d>& points, const Footprint& shape,
                       const Pose& pose, bool filled, const RansacParams& params) {
  double sum = 0.0;
  for (const Eigen::Vector2d& p : points) {
    const double s = shape.sdf(pose, p);
    const double e =
        filled ? soft_filled(s, params.inlier_distance_m / kInlierNoiseSigmas).first : std::abs(s);
    const double d = std::min(e, params.inlier_distance_m);
    sum += d * d;
  }
  return sum / static_cast<double>(points.size());
}

/// Refines every start (fit_box: both placements of the sides) in one mode and keeps the lowest
/// truncated score, the first on a tie.
Pose best_refined(const std::vector<Eigen::Vector2d>& points, const Footprint& shape,
                  const std::vector<Pose>& starts, bool filled, const RansacParams& params) {
  Pose best;
  double best_score = kInf;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const Pose refined = refine(points, shape, starts[i], filled,
                                gate_start(points, shape, starts[i], params), params);
    const double score = truncated_score(points, shape, refined, filled, params);
    if (i == 0 || score < best_score) {
      best = refined;
      best_score = score;
    }
  }
  return best;
}

/// Chooses the mode (see fit_cylinder) at the best outline refinement of the starts, refines the
/// starts again in the filled mode if it is chosen, and summarises the result.
PoseEstimate2D finish(const char* fn, const std::vector<Eigen::Vector2d>& points,
                      const Footprint& shape, const std::vector<Pose>& starts,
                      const RansacParams& params) {
  Pose pose = best_refined(points, shape, starts, false, params);
  const bool filled = fills(points, shape, pose, params);
  if (filled) pose = best_refined(points, shape, starts, true, params);
  if (shape.is_box) {
    pose.yaw = std::fmod(pose.yaw, kPi);
    if (pose.yaw < 0.0) pose.yaw += kPi;
    if (pose.yaw >= kPi) pose.yaw = 0.0;  // -tiny + pi rounds to pi
  } else {
    pose.yaw = 0.0;
  }

  PoseEstimate2D out;
  out.ok = true;
  out.center_xy = pose.center;
  out.yaw_rad = pose.yaw;
  out.filled_footprint = filled;
  std::vector<double> distance(points.size());
  int inliers = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    distance[i] = refine_distance(shape.sdf(pose, points[i]), filled);
    if (distance[i] <= params.inlier_distance_m) ++inliers;
  }
  out.inliers = inliers;
  out.median_residual_m = median(distance);
  out.message = std::string(fn) + ": refined on the distance to the " +
                (filled ? "filled footprint" : "outline");
  return out;
}

PoseEstimate2D failure(std::string message) {
  PoseEstimate2D out;
  out.ok = false;
  out.message = std::move(message);
  return out;
}

/// p(inside) of footprint_probability, arguments already checked.
double probability(const KnownShape& shape, const Eigen::Vector2d& center, double yaw,
                   const FootprintParams& f, const Eigen::Vector2d& point) {
  const Eigen::Vector2d w = point - center;
  if (shape.kind == KnownShape::Kind::kCylinder) {
    const double s =
        std::sqrt(0.5 * (f.sigma_along_m * f.sigma_along_m + f.sigma_across_m * f.sigma_across_m));
    return normal_cdf((shape.radius_m - w.norm()) / s);
  }
  const double cs = std::cos(yaw), sn = std::sin(yaw);
  const double qx = std::abs(cs * w.x() + sn * w.y());
  const double qy = std::abs(-sn * w.x() + cs * w.y());
  const double hx = 0.5 * shape.side_x_m, hy = 0.5 * shape.side_y_m;
  const double px =
      normal_cdf((hx - qx) / f.sigma_along_m) - normal_cdf((-hx - qx) / f.sigma_along_m);
  const double py =
      normal_cdf((hy - qy) / f.sigma_across_m) - normal_cdf((-hy - qy) / f.sigma_across_m);
  return px * py;
}

}  // namespace

KnownShape KnownShape::cylinder(double radius_m, double height_m) {
  KnownShape s;
  s.kind = Kind::kCylinder;
  s.radius_m = radius_m;
  s.height_m = height_m;
  return s;
}

KnownShape KnownShape::box(double side_x_m, double side_y_m, double height_m) {
  KnownShape s;
  s.kind = Kind::kBox;
  s.side_x_m = side_x_m;
  s.side_y_m = side_y_m;
  s.height_m = height_m;
  return s;
}

PoseEstimate2D fit_cylinder(const std::vector<Eigen::Vector2d>& points, double radius_m,
                            const RansacParams& params) {
  constexpr const char* kFn = "fit_cylinder";
  require_positive_finite(kFn, "radius_m", radius_m);
  check_params(kFn, params);
  check_points(kFn, points);
  const std::size_t n = points.size();
  if (n < 2) {
    return failure(std::string(kFn) + ": fewer than 2 points (got " + std::to_string(n) + ")");
  }
  Rng rng(params.seed);
  std::vector<double> residual(n);
  double best_score = kInf;
  Pose best;
  for (int it = 0; it < params.iterations; ++it) {
    const auto [i, j] = draw_pair(rng, n);
    const Eigen::Vector2d d = points[j] - points[i];
    const double l = d.norm();
    if (!(l > 0.0) || l > 2.0 * radius_m) continue;
    const Eigen::Vector2d mid = 0.5 * (points[i] + points[j]);
    const Eigen::Vector2d normal(-d.y() / l, d.x() / l);
    const double offset = std::sqrt(std::max(radius_m * radius_m - 0.25 * l * l, 0.0));
    for (const double side : {1.0, -1.0}) {
      const Eigen::Vector2d c = mid + side * offset * normal;
      for (std::size_t k = 0; k < n; ++k) residual[k] = std::abs((points[k] - c).norm() - radius_m);
      const double score = median(residual);
      if (score < best_score) {
        best_score = score;
        best.center = c;
      }
    }
  }
  if (!(best_score < kInf)) {
    return failure(std::string(kFn) +
                   ": no drawn pair of distinct points lies within 2 * radius_m of each other");
  }
  return finish(kFn, points, Footprint::of(KnownShape::cylinder(radius_m, 1.0)), {best}, params);
}

PoseEstimate2D fit_box(const std::vector<Eigen::Vector2d>& points, double side_x_m, double side_y_m,
                       const RansacParams& params) {
  constexpr const char* kFn = "fit_box";
  require_positive_finite(kFn, "side_x_m", side_x_m);
  require_positive_finite(kFn, "side_y_m", side_y_m);
  check_params(kFn, params);
  check_points(kFn, points);
  const std::size_t n = points.size();
  if (n < 2) {
    return failure(std::string(kFn) + ": fewer than 2 points (got " + std::to_string(n) + ")");
  }
  const double wanted = std::ceil(params.box_enclose_fraction * n * (1.0 - kCountSlack));
  const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(wanted), 1, n);
  Rng rng(params.seed);
  TrimmedRectangle rectangle(points);
  double best_area = kInf;
  double best_yaw = 0.0;
  for (int it = 0; it < params.iterations; ++it) {
    const auto [i, j] = draw_pair(rng, n);
    const Eigen::Vector2d d = points[j] - points[i];
    const double l = d.norm();
    if (!(l > 0.0)) continue;
    const double alpha = std::atan2(d.y(), d.x());
    // Hypotheses 1 and 2 (the pair on one side) share the orientation modulo pi / 2, hence the
    // score; 3-6 put the pair on two opposite sides.
    std::array<double, 5> yaws{};
    int count = 0;
    yaws[count++] = alpha;
    if (l >= side_y_m) {
      const double phi = std::asin(std::min(1.0, side_y_m / l));
      yaws[count++] = alpha - phi;
      yaws[count++] = alpha + phi;
    }
    if (l >= side_x_m) {
      const double psi = std::acos(std::min(1.0, side_x_m / l));
      yaws[count++] = alpha - psi;
      yaws[count++] = alpha + psi;
    }
    for (int c = 0; c < count; ++c) {
      const double area = rectangle.fit(yaws[c], k).area;
      if (area < best_area) {
        best_area = area;
        best_yaw = yaws[c];
      }
    }
  }
  if (!(best_area < kInf)) {
    return failure(std::string(kFn) + ": every drawn pair of points was coincident");
  }
  // Both placements of the known sides on the winning rectangle, the one whose extents match
  // them better first (it wins a tie); a square has one.
  const TrimmedRectangle::Result r = rectangle.fit(best_yaw, k);
  const double keep = std::abs(r.extent_u - side_x_m) + std::abs(r.extent_v - side_y_m);
  const double swap = std::abs(r.extent_u - side_y_m) + std::abs(r.extent_v - side_x_m);
  std::vector<Pose> starts{{r.center, best_yaw}};
  if (side_x_m != side_y_m) starts.push_back({r.center, best_yaw + 0.5 * kPi});
  if (swap < keep) std::swap(starts.front(), starts.back());
  return finish(kFn, points, Footprint::of(KnownShape::box(side_x_m, side_y_m, 1.0)), starts,
                params);
}

PoseEstimate2D fit_shape(const std::vector<Eigen::Vector2d>& points, const KnownShape& shape,
                         const RansacParams& params) {
  check_shape("fit_shape", shape);
  if (shape.kind == KnownShape::Kind::kCylinder) {
    return fit_cylinder(points, shape.radius_m, params);
  }
  return fit_box(points, shape.side_x_m, shape.side_y_m, params);
}

double signed_distance(const KnownShape& shape, const Eigen::Vector2d& center_xy, double yaw_rad,
                       const Eigen::Vector2d& point) {
  constexpr const char* kFn = "signed_distance";
  check_shape(kFn, shape);
  return Footprint::of(shape).sdf(Pose{center_xy, yaw_rad}, point);
}

double footprint_probability(const KnownShape& shape, const Eigen::Vector2d& center_xy,
                             double yaw_rad, const FootprintParams& params,
                             const Eigen::Vector2d& point) {
  constexpr const char* kFn = "footprint_probability";
  check_shape(kFn, shape);
  if (!center_xy.allFinite()) bad(kFn, "center_xy", "must be finite", xy(center_xy));
  require_finite(kFn, "yaw_rad", yaw_rad);
  if (!point.allFinite()) bad(kFn, "point", "must be finite", xy(point));
  check_footprint(kFn, params);
  return probability(shape, center_xy, yaw_rad, params, point);
}

double recognition_variance(double p, double sigma2_m, double min_variance_m2) {
  constexpr const char* kFn = "recognition_variance";
  if (!(p >= 0.0 && p <= 1.0)) bad(kFn, "p", "must be in [0, 1]", p);
  require_positive_finite(kFn, "sigma2_m", sigma2_m);
  require_positive_finite(kFn, "min_variance_m2", min_variance_m2);
  return std::max(std::sqrt(p * (1.0 - p)) * sigma2_m * sigma2_m, min_variance_m2);
}

RecognitionMeasurement recognition_heights(const PoseEstimate2D& pose, const KnownShape& shape,
                                           const HeightGridSpec& spec,
                                           const FootprintParams& footprint, double sigma2_m,
                                           double min_variance_m2) {
  constexpr const char* kFn = "recognition_heights";
  if (!pose.ok) {
    bad(kFn, "pose.ok",
        "must be true (a failed fit measures nothing; its message: " + pose.message + ")", "false");
  }
  if (!pose.center_xy.allFinite()) bad(kFn, "pose.center_xy", "must be finite", xy(pose.center_xy));
  require_finite(kFn, "pose.yaw_rad", pose.yaw_rad);
  check_shape(kFn, shape);
  require_positive_finite(kFn, "shape.height_m", shape.height_m);
  if (spec.cols < 1) bad(kFn, "spec.cols", "must be >= 1", spec.cols);
  if (spec.rows < 1) bad(kFn, "spec.rows", "must be >= 1", spec.rows);
  require_positive_finite(kFn, "spec.size_x_m", spec.size_x_m);
  require_positive_finite(kFn, "spec.size_y_m", spec.size_y_m);
  check_footprint(kFn, footprint);
  require_positive_finite(kFn, "sigma2_m", sigma2_m);
  require_positive_finite(kFn, "min_variance_m2", min_variance_m2);

  const double dx = spec.size_x_m / spec.cols;
  const double dy = spec.size_y_m / spec.rows;
  const double reach =
      Footprint::of(shape).extent() +
      kFootprintReachSigmas * std::max(footprint.sigma_along_m, footprint.sigma_across_m);
  // Cells whose centre (w + 0.5) dx lies within reach of the centre; clamped as doubles first so
  // that a far-away object cannot overflow the integer conversion.
  const auto range = [reach](double c, double cell, int cells) {
    const double lo = std::max(0.0, std::floor((c - reach) / cell - 0.5));
    const double hi = std::min(cells - 1.0, std::ceil((c + reach) / cell - 0.5));
    return std::pair<double, double>{lo, hi};
  };
  const auto [w_lo, w_hi] = range(pose.center_xy.x(), dx, spec.cols);
  const auto [v_lo, v_hi] = range(pose.center_xy.y(), dy, spec.rows);
  RecognitionMeasurement out;
  if (w_lo > w_hi || v_lo > v_hi) return out;
  for (int v = static_cast<int>(v_lo); v <= static_cast<int>(v_hi); ++v) {
    for (int w = static_cast<int>(w_lo); w <= static_cast<int>(w_hi); ++w) {
      const Eigen::Vector2d centre((w + 0.5) * dx, (v + 0.5) * dy);
      const double p = probability(shape, pose.center_xy, pose.yaw_rad, footprint, centre);
      if (!(p > 0.5)) continue;
      out.cells.push_back(static_cast<std::size_t>(v) * spec.cols + w);
      out.height_m.push_back(shape.height_m);
      out.variance_m2.push_back(recognition_variance(p, sigma2_m, min_variance_m2));
      out.probability.push_back(p);
    }
  }
  return out;
}

}  // namespace tabletop::maps
