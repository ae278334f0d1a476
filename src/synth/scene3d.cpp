#include "tabletop/synth/scene3d.hpp"

#include "argument_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tabletop::synth {
namespace {

using detail::fail;
using detail::to_text;

void require_positive(const char* function, const char* field, double value) {
  if (!(value > 0) || !std::isfinite(value))
    fail(function, field, to_text(value), "must be finite and > 0");
}

void require_range(const char* function, const char* min_field, double min_value,
                   const char* max_field, double max_value) {
  require_positive(function, min_field, min_value);
  if (!(max_value >= min_value) || !std::isfinite(max_value))
    fail(function, max_field, to_text(max_value),
         std::string("must be finite and >= ") + min_field + " = " + to_text(min_value));
}

// A surface the ray enters: its distance along the unit direction and outward normal.
struct Entry {
  double t = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

// Slab method in the box frame: origin at the footprint centre on the table, axes rotated by the
// yaw, so the box is the axis-aligned [-sx/2, sx/2] x [-sy/2, sy/2] x [0, sz].
bool enter_box(const Box3D& box, const Eigen::Vector3d& o, const Eigen::Vector3d& d, Entry* entry) {
  const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
  const double rx = o.x() - box.center_xy.x(), ry = o.y() - box.center_xy.y();
  const Eigen::Vector3d lo(c * rx + s * ry, -s * rx + c * ry, o.z());
  const Eigen::Vector3d ld(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());
  const Eigen::Vector3d lower(-0.5 * box.size_m.x(), -0.5 * box.size_m.y(), 0.0);
  const Eigen::Vector3d upper(0.5 * box.size_m.x(), 0.5 * box.size_m.y(), box.size_m.z());
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  int near_axis = -1;
  for (int i = 0; i < 3; ++i) {
    if (ld[i] == 0.0) {  // parallel to this slab: inside it for every t, or never
      if (lo[i] < lower[i] || lo[i] > upper[i]) return false;
      continue;
    }
    double t1 = (lower[i] - lo[i]) / ld[i], t2 = (upper[i] - lo[i]) / ld[i];
    if (t1 > t2) std::swap(t1, t2);
    if (t1 > t_near) {
      t_near = t1;
      near_axis = i;
    }
    t_far = std::min(t_far, t2);
  }
  // t_near < 0: the box is behind the origin, or the origin is inside it (no entry).
  if (near_axis < 0 || t_near > t_far || t_near < 0) return false;
  Eigen::Vector3d local_normal = Eigen::Vector3d::Zero();
  local_normal[near_axis] = ld[near_axis] > 0 ? -1.0 : 1.0;
  entry->t = t_near;
  entry->normal = Eigen::Vector3d(c * local_normal.x() - s * local_normal.y(),
                                  s * local_normal.x() + c * local_normal.y(), local_normal.z());
  return true;
}

// Finite upright cylinder: the side |p_xy - c|^2 = r^2 for 0 <= z <= h, the top cap z = h and the
// bottom cap z = 0 (entered only from below the table).
bool enter_cylinder(const Cylinder3D& cyl, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                    Entry* entry) {
  const double ox = o.x() - cyl.center_xy.x(), oy = o.y() - cyl.center_xy.y();
  const double r2 = cyl.radius_m * cyl.radius_m;
  bool found = false;
  auto consider = [&](double t, const Eigen::Vector3d& normal) {
    if (t < 0 || (found && !(t < entry->t))) return;
    entry->t = t;
    entry->normal = normal;
    found = true;
  };
  // Side: a t^2 + 2 b t + c = 0; the smaller root is where the ray enters the infinite cylinder
  // (negative when the origin is inside it). Roots computed without cancellation.
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 0) {
    const double b = ox * d.x() + oy * d.y();
    const double c = ox * ox + oy * oy - r2;
    const double disc = b * b - a * c;
    if (disc >= 0) {
      const double q = -(b + std::copysign(std::sqrt(disc), b));
      const double t_enter = q == 0.0 ? 0.0 : std::min(q / a, c / q);
      const double z = o.z() + t_enter * d.z();
      if (z >= 0 && z <= cyl.height_m) {
        const Eigen::Vector3d radial(ox + t_enter * d.x(), oy + t_enter * d.y(), 0.0);
        consider(t_enter, radial.norm() > 0 ? Eigen::Vector3d(radial.normalized())
                                            : Eigen::Vector3d::Zero());
      }
    }
  }
  auto within_disk = [&](double t) {
    const double px = ox + t * d.x(), py = oy + t * d.y();
    return px * px + py * py <= r2;
  };
  if (d.z() < 0 && o.z() > cyl.height_m) {
    const double t = (cyl.height_m - o.z()) / d.z();
    if (within_disk(t)) consider(t, Eigen::Vector3d::UnitZ());
  }
  if (d.z() > 0 && o.z() < 0) {
    const double t = -o.z() / d.z();
    if (within_disk(t)) consider(t, -Eigen::Vector3d::UnitZ());
  }
  return found;
}

}  // namespace

Object3D Object3D::make_box(const Box3D& box, int id) {
  Object3D o;
  o.kind = Kind::kBox;
  o.box = box;
  o.id = id;
  return o;
}

Object3D Object3D::make_cylinder(const Cylinder3D& cylinder, int id) {
  Object3D o;
  o.kind = Kind::kCylinder;
  o.cylinder = cylinder;
  o.id = id;
  return o;
}

double Object3D::top_height_m() const {
  return base_m + (kind == Kind::kBox ? box.size_m.z() : cylinder.height_m);
}

bool Object3D::covers(double x, double y) const {
  if (kind == Kind::kCylinder) {
    const double dx = x - cylinder.center_xy.x(), dy = y - cylinder.center_xy.y();
    return dx * dx + dy * dy <= cylinder.radius_m * cylinder.radius_m;
  }
  const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
  const double dx = x - box.center_xy.x(), dy = y - box.center_xy.y();
  const double u = c * dx + s * dy, v = -s * dx + c * dy;
  return std::fabs(u) <= 0.5 * box.size_m.x() && std::fabs(v) <= 0.5 * box.size_m.y();
}

double Scene3D::height_at(double x, double y) const {
  double height = 0.0;
  for (const auto& object : objects)
    if (object.covers(x, y)) height = std::max(height, object.top_height_m());
  return height;
}

void validate_scene3d_params(const Scene3DParams& p) {
  constexpr const char* kFn = "generate_scene3d";
  require_positive(kFn, "Scene3DParams.table_size_x_m", p.table_size_x_m);
  require_positive(kFn, "Scene3DParams.table_size_y_m", p.table_size_y_m);
  if (p.objects < 0) fail(kFn, "Scene3DParams.objects", std::to_string(p.objects), "must be >= 0");
  if (!(p.p_cylinder >= 0 && p.p_cylinder <= 1))
    fail(kFn, "Scene3DParams.p_cylinder", to_text(p.p_cylinder), "must be in [0, 1]");
  require_range(kFn, "Scene3DParams.min_height_m", p.min_height_m, "Scene3DParams.max_height_m",
                p.max_height_m);
  require_range(kFn, "Scene3DParams.min_radius_m", p.min_radius_m, "Scene3DParams.max_radius_m",
                p.max_radius_m);
  require_range(kFn, "Scene3DParams.min_side_m", p.min_side_m, "Scene3DParams.max_side_m",
                p.max_side_m);
  if (!(p.max_aspect >= 1) || !std::isfinite(p.max_aspect))
    fail(kFn, "Scene3DParams.max_aspect", to_text(p.max_aspect), "must be finite and >= 1");
  if (!(p.margin_m >= 0) || !std::isfinite(p.margin_m))
    fail(kFn, "Scene3DParams.margin_m", to_text(p.margin_m), "must be finite and >= 0");
  // The largest footprint that can be drawn must fit inside the margin on both axes: a cylinder
  // needs 2 (margin + r_max); a square box of side s_max at 45 degrees needs 2 margin + sqrt(2)
  // s_max.
  if (p.objects > 0) {
    double needed_m = 0.0;
    if (p.p_cylinder > 0) needed_m = std::max(needed_m, 2 * (p.margin_m + p.max_radius_m));
    if (p.p_cylinder < 1)
      needed_m = std::max(needed_m, 2 * p.margin_m + std::numbers::sqrt2 * p.max_side_m);
    const std::string constraint =
        "too small for the largest object within margin_m: needs >= " + to_text(needed_m);
    if (p.table_size_x_m < needed_m)
      fail(kFn, "Scene3DParams.table_size_x_m", to_text(p.table_size_x_m), constraint);
    if (p.table_size_y_m < needed_m)
      fail(kFn, "Scene3DParams.table_size_y_m", to_text(p.table_size_y_m), constraint);
  }
}

Object3D draw_object3d(const Scene3DParams& p, int id, Rng& rng) {
  const bool cylinder = rng.uniform() < p.p_cylinder;
  const double height_m = rng.uniform(p.min_height_m, p.max_height_m);
  if (cylinder) {
    Cylinder3D c;
    c.radius_m = rng.uniform(p.min_radius_m, p.max_radius_m);
    c.height_m = height_m;
    return Object3D::make_cylinder(c, id);
  }
  Box3D b;
  const double long_side_m = rng.uniform(p.min_side_m, p.max_side_m);
  const double aspect = rng.uniform(1.0, std::min(p.max_aspect, long_side_m / p.min_side_m));
  // The max only guards the rounding of long / (long / min_side).
  const double short_side_m = std::max(p.min_side_m, long_side_m / aspect);
  b.size_m = Eigen::Vector3d(long_side_m, short_side_m, height_m);
  b.yaw_rad = rng.uniform(0.0, std::numbers::pi);
  return Object3D::make_box(b, id);
}

Eigen::Vector2d Object3D::half_extents_xy() const {
  if (kind == Kind::kCylinder) return Eigen::Vector2d::Constant(cylinder.radius_m);
  const double c = std::fabs(std::cos(box.yaw_rad)), s = std::fabs(std::sin(box.yaw_rad));
  return {0.5 * (c * box.size_m.x() + s * box.size_m.y()),
          0.5 * (s * box.size_m.x() + c * box.size_m.y())};
}

Eigen::Vector2d Object3D::center_xy() const {
  return kind == Kind::kBox ? box.center_xy : cylinder.center_xy;
}

void Object3D::set_center_xy(const Eigen::Vector2d& c) {
  if (kind == Kind::kBox)
    box.center_xy = c;
  else
    cylinder.center_xy = c;
}

Scene3D generate_scene3d(const Scene3DParams& p, Rng& rng) {
  validate_scene3d_params(p);
  Scene3D scene;
  scene.table_size_x_m = p.table_size_x_m;
  scene.table_size_y_m = p.table_size_y_m;
  for (int k = 0; k < p.objects; ++k) {
    Object3D object = draw_object3d(p, k, rng);
    const Eigen::Vector2d half = object.half_extents_xy();
    // y before x: the order in which the first implementation's compiler (GCC) evaluated the
    // two draws as constructor arguments; kept so that every scene stays what it was.
    const double y = rng.uniform(p.margin_m + half.y(), p.table_size_y_m - p.margin_m - half.y());
    const double x = rng.uniform(p.margin_m + half.x(), p.table_size_x_m - p.margin_m - half.x());
    object.set_center_xy({x, y});
    scene.objects.push_back(object);
  }
  return scene;
}

std::vector<double> height_map(const Scene3D& scene, int cols, int rows) {
  if (cols <= 0) fail("height_map", "cols", std::to_string(cols), "must be > 0");
  if (rows <= 0) fail("height_map", "rows", std::to_string(rows), "must be > 0");
  std::vector<double> heights(static_cast<std::size_t>(cols) * rows);
  for (int v = 0; v < rows; ++v) {
    const double y = (v + 0.5) * scene.table_size_y_m / rows;
    for (int w = 0; w < cols; ++w) {
      const double x = (w + 0.5) * scene.table_size_x_m / cols;
      heights[static_cast<std::size_t>(v) * cols + w] = scene.height_at(x, y);
    }
  }
  return heights;
}

RayHit cast_ray(const Scene3D& scene, const Ray& ray, double max_range_m) {
  constexpr const char* kFn = "cast_ray";
  if (!(max_range_m > 0)) fail(kFn, "max_range_m", to_text(max_range_m), "must be > 0");
  if (!ray.origin.allFinite()) fail(kFn, "Ray.origin", to_text(ray.origin), "must be finite");
  const double length = ray.direction.norm();
  if (!(length > 0) || !std::isfinite(length))
    fail(kFn, "Ray.direction", to_text(ray.direction), "must be finite and non-zero");
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d d = ray.direction / length;

  RayHit best;
  auto consider = [&](const Entry& entry, int id, bool wins_ties) {
    if (entry.t < 0 || entry.t > max_range_m) return;
    if (best.hit && !(entry.t < best.t || (wins_ties && entry.t == best.t))) return;
    best.hit = true;
    best.t = entry.t;
    best.normal = entry.normal;
    best.object_id = id;
  };
  for (const auto& object : scene.objects) {
    Entry entry;
    // In the object's own frame its bottom face is at z = 0: lift the ray by the object's base.
    const Eigen::Vector3d ob(o.x(), o.y(), o.z() - object.base_m);
    const bool entered = object.kind == Object3D::Kind::kBox
                             ? enter_box(object.box, ob, d, &entry)
                             : enter_cylinder(object.cylinder, ob, d, &entry);
    if (entered) consider(entry, object.id, false);
  }
  // The table plate z = 0 within its rectangle, entered from above or below.
  if ((o.z() > 0 && d.z() < 0) || (o.z() < 0 && d.z() > 0)) {
    Entry entry;
    entry.t = -o.z() / d.z();
    const double x = o.x() + entry.t * d.x(), y = o.y() + entry.t * d.y();
    if (x >= 0 && x <= scene.table_size_x_m && y >= 0 && y <= scene.table_size_y_m) {
      entry.normal =
          o.z() > 0 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());
      consider(entry, kTableId, o.z() < 0);
    }
  }
  if (best.hit) {
    best.point = o + best.t * d;
    if (best.object_id == kTableId) best.point.z() = 0.0;  // exactly on the plate
  }
  return best;
}

}  // namespace tabletop::synth
