#include "tabletop/synth/coloured_scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tabletop::synth {
namespace {

constexpr int kCylinderSides = 64;
constexpr int kBisectionSteps = 60;
constexpr double kStackShiftM = 0.01;       // a stacked object's centre within this of the anchor's
constexpr double kMinStackedHalfM = 0.015;  // a stacked object keeps a footprint of 3 cm at least

[[noreturn]] void fail(const std::string& field, double value, const std::string& rule) {
  std::ostringstream os;
  os << "generate_coloured_scene: ColouredSceneParams." << field << " = " << value << " " << rule;
  throw std::invalid_argument(os.str());
}

using Polygon = std::vector<Eigen::Vector2d>;

Polygon footprint(const Object3D& o) {
  Polygon poly;
  if (o.kind == Object3D::Kind::kCylinder) {
    for (int k = 0; k < kCylinderSides; ++k) {
      const double a = 2 * std::numbers::pi * k / kCylinderSides;
      poly.push_back(o.cylinder.center_xy +
                     o.cylinder.radius_m * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    return poly;
  }
  const double c = std::cos(o.box.yaw_rad), s = std::sin(o.box.yaw_rad);
  const Eigen::Vector2d ax(c, s), ay(-s, c);
  const double hx = 0.5 * o.box.size_m.x(), hy = 0.5 * o.box.size_m.y();
  for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    poly.push_back(o.box.center_xy + sx * hx * ax + sy * hy * ay);
  }
  return poly;
}

// Separating axis test for convex polygons: no axis separates them (touching counts as
// overlapping).
bool overlap(const Polygon& a, const Polygon& b) {
  for (const Polygon* p : {&a, &b}) {
    for (std::size_t i = 0; i < p->size(); ++i) {
      const Eigen::Vector2d e = (*p)[(i + 1) % p->size()] - (*p)[i];
      const Eigen::Vector2d n(-e.y(), e.x());
      double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
      for (const Eigen::Vector2d& v : a) {
        amin = std::min(amin, n.dot(v));
        amax = std::max(amax, n.dot(v));
      }
      for (const Eigen::Vector2d& v : b) {
        bmin = std::min(bmin, n.dot(v));
        bmax = std::max(bmax, n.dot(v));
      }
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

double point_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

double polygon_distance(const Polygon& a, const Polygon& b) {
  if (overlap(a, b)) return 0.0;
  double d = INFINITY;
  for (const auto& [p, q] : {std::pair{&a, &b}, {&b, &a}}) {
    for (const Eigen::Vector2d& v : *p) {
      for (std::size_t i = 0; i < q->size(); ++i) {
        d = std::min(d, point_segment(v, (*q)[i], (*q)[(i + 1) % q->size()]));
      }
    }
  }
  return d;
}

bool inside_table(const Polygon& poly, const Scene3DParams& p) {
  for (const Eigen::Vector2d& v : poly) {
    if (v.x() < p.margin_m || v.x() > p.table_size_x_m - p.margin_m || v.y() < p.margin_m ||
        v.y() > p.table_size_y_m - p.margin_m) {
      return false;
    }
  }
  return true;
}

// Whether every vertex of `inner` lies in the convex `outer` (counter-clockwise).
bool contained(const Polygon& inner, const Polygon& outer) {
  for (const Eigen::Vector2d& v : inner) {
    for (std::size_t i = 0; i < outer.size(); ++i) {
      const Eigen::Vector2d e = outer[(i + 1) % outer.size()] - outer[i];
      const Eigen::Vector2d w = v - outer[i];
      if (e.x() * w.y() - e.y() * w.x() < 0) return false;
    }
  }
  return true;
}

ObjectColour draw_colour(const ColouredSceneParams& p, double first_hue, bool first, Rng& rng) {
  ObjectColour c;
  c.hue_deg = (p.similar_colours && !first)
                  ? first_hue + rng.uniform(-p.similar_hue_deg, p.similar_hue_deg)
                  : rng.uniform(0.0, 360.0);
  c.hue_deg = std::fmod(c.hue_deg + 360.0, 360.0);
  c.saturation = rng.uniform(p.min_saturation, p.max_saturation);
  c.value = rng.uniform(p.min_value, p.max_value);
  c.texture_deg = p.texture_deg;
  c.texture_period_m = p.texture_period_m;
  Eigen::Vector3d d;
  for (int a = 0; a < 3; ++a) d[a] = rng.normal();  // one draw after another, x first
  c.texture_direction = d.norm() > 0 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::UnitX();
  return c;
}

// Tries to place `object` against `anchor`; true when it fits.
bool place(Object3D& object, const Object3D& anchor, Placement placement, double gap_m,
           const std::vector<Object3D>& others, bool anchor_free_top, const ColouredSceneParams& p,
           Rng& rng) {
  const Polygon anchor_poly = footprint(anchor);
  if (placement == Placement::kOnTopOf) {
    if (!anchor_free_top) return false;
    object.base_m = anchor.top_height_m();
    const double shift_x = rng.uniform(-kStackShiftM, kStackShiftM);
    const double shift_y = rng.uniform(-kStackShiftM, kStackShiftM);
    const Eigen::Vector2d shift(shift_x, shift_y);
    object.set_center_xy(anchor.center_xy() + shift);
    // What stands on a top is smaller than it: the drawn footprint shrunk (by bisection on a
    // common scale) until it fits on the anchor, the height cut to the stack's limit.
    const double room_m = p.max_stack_height_m - object.base_m;
    double& height =
        object.kind == Object3D::Kind::kBox ? object.box.size_m.z() : object.cylinder.height_m;
    height = std::min(height, room_m);
    if (height < p.shapes.min_height_m) return false;
    const Object3D drawn = object;
    auto scaled = [&](double f) {
      Object3D o = drawn;
      if (o.kind == Object3D::Kind::kBox) {
        o.box.size_m.x() *= f;
        o.box.size_m.y() *= f;
      } else {
        o.cylinder.radius_m *= f;
      }
      return o;
    };
    if (!contained(footprint(drawn), anchor_poly)) {
      double lo = 0, hi = 1;
      for (int k = 0; k < kBisectionSteps; ++k) {
        const double mid = 0.5 * (lo + hi);
        (contained(footprint(scaled(mid)), anchor_poly) ? lo : hi) = mid;
      }
      object = scaled(lo);
    }
    return object.half_extents_xy().minCoeff() >= kMinStackedHalfM;
  }
  object.base_m = 0;
  Eigen::Vector2d dir =
      placement == Placement::kInFrontOf ? Eigen::Vector2d(-1, 0) : Eigen::Vector2d(0, 1);
  if (placement == Placement::kNextTo && rng.uniform() < 0.5) dir = -dir;
  const Eigen::Vector2d across(-dir.y(), dir.x());
  const double smaller =
      std::min(anchor.half_extents_xy().minCoeff(), object.half_extents_xy().minCoeff());
  const Eigen::Vector2d base = anchor.center_xy() + rng.uniform(-0.5, 0.5) * smaller * across;
  double lo = 0,
         hi = anchor.half_extents_xy().norm() + object.half_extents_xy().norm() + gap_m + 0.01;
  for (int k = 0; k < kBisectionSteps; ++k) {
    const double mid = 0.5 * (lo + hi);
    object.set_center_xy(base + mid * dir);
    (polygon_distance(anchor_poly, footprint(object)) <= gap_m ? lo : hi) = mid;
  }
  object.set_center_xy(base + hi * dir);
  const Polygon poly = footprint(object);
  if (!inside_table(poly, p.shapes)) return false;
  for (const Object3D& o : others) {
    if (o.id != anchor.id && o.base_m == 0 && overlap(footprint(o), poly)) return false;
  }
  return true;
}

}  // namespace

void validate(const ColouredSceneParams& p) {
  validate_scene3d_params(p.shapes);
  if (p.min_objects < 1) fail("min_objects", p.min_objects, "must be >= 1");
  if (p.max_objects < p.min_objects) fail("max_objects", p.max_objects, "must be >= min_objects");
  if (p.placements.empty()) fail("placements", 0, "must name at least one placement");
  if (!(p.max_gap_m >= 0 && std::isfinite(p.max_gap_m)))
    fail("max_gap_m", p.max_gap_m, "must be >= 0");
  if (!(p.max_stack_height_m > 0)) fail("max_stack_height_m", p.max_stack_height_m, "must be > 0");
  if (!(p.similar_hue_deg >= 0 && p.similar_hue_deg <= 180))
    fail("similar_hue_deg", p.similar_hue_deg, "must be in [0, 180]");
  if (!(p.min_saturation >= 0 && p.min_saturation <= p.max_saturation && p.max_saturation <= 1))
    fail("min_saturation", p.min_saturation, "must satisfy 0 <= min <= max_saturation <= 1");
  if (!(p.min_value >= 0 && p.min_value <= p.max_value && p.max_value <= 1))
    fail("min_value", p.min_value, "must satisfy 0 <= min <= max_value <= 1");
  if (!(p.texture_deg >= 0 && std::isfinite(p.texture_deg)))
    fail("texture_deg", p.texture_deg, "must be >= 0");
  if (!(p.texture_period_m > 0 && std::isfinite(p.texture_period_m)))
    fail("texture_period_m", p.texture_period_m, "must be > 0");
  if (!(p.hue_noise_deg >= 0 && std::isfinite(p.hue_noise_deg)))
    fail("hue_noise_deg", p.hue_noise_deg, "must be >= 0");
  if (!(p.value_noise >= 0 && std::isfinite(p.value_noise)))
    fail("value_noise", p.value_noise, "must be >= 0");
  if (p.attempts < 1) fail("attempts", p.attempts, "must be >= 1");
}

ColouredScene generate_coloured_scene(const ColouredSceneParams& p, Rng& rng) {
  validate(p);
  ColouredScene out;
  out.table = p.table;
  out.scene.table_size_x_m = p.shapes.table_size_x_m;
  out.scene.table_size_y_m = p.shapes.table_size_y_m;
  out.requested_objects =
      p.min_objects + static_cast<int>(rng.uniform_index(p.max_objects - p.min_objects + 1));
  std::vector<bool> top_free;
  for (int k = 0; k < out.requested_objects; ++k) {
    const int id = static_cast<int>(out.scene.objects.size());
    bool placed = false;
    for (int attempt = 0; attempt < p.attempts && !placed; ++attempt) {
      Object3D object = draw_object3d(p.shapes, id, rng);
      if (id == 0) {
        const double sx = p.shapes.table_size_x_m, sy = p.shapes.table_size_y_m;
        object.set_center_xy({rng.uniform(0.4 * sx, 0.6 * sx), rng.uniform(0.4 * sy, 0.6 * sy)});
        placed = inside_table(footprint(object), p.shapes);
        if (placed) out.scene.objects.push_back(object);
        continue;
      }
      const int a = static_cast<int>(rng.uniform_index(out.scene.objects.size()));
      const Placement how = p.placements[rng.uniform_index(p.placements.size())];
      const double gap = how == Placement::kOnTopOf ? 0.0 : rng.uniform(0.0, p.max_gap_m);
      const Object3D& anchor = out.scene.objects[a];
      // Stand only next to objects on the table, and stack only on a free top.
      if (how != Placement::kOnTopOf && anchor.base_m != 0) continue;
      if (place(object, anchor, how, gap, out.scene.objects, top_free[a], p, rng)) {
        placed = true;
        if (how == Placement::kOnTopOf) top_free[a] = false;
        out.scene.objects.push_back(object);
        out.relations.push_back({a, id, how, gap});
      }
    }
    if (!placed) break;
    top_free.push_back(true);
    const double first_hue = out.colours.empty() ? 0.0 : out.colours[0].hue_deg;
    out.colours.push_back(draw_colour(p, first_hue, out.colours.empty(), rng));
  }
  return out;
}

ColouredScene single_object_scene(const ColouredScene& source, int object, double yaw_rad) {
  if (object < 0 || object >= static_cast<int>(source.scene.objects.size())) {
    throw std::invalid_argument("single_object_scene: object " + std::to_string(object) +
                                " is not in the scene");
  }
  ColouredScene out;
  out.table = source.table;
  out.scene.table_size_x_m = source.scene.table_size_x_m;
  out.scene.table_size_y_m = source.scene.table_size_y_m;
  Object3D o = source.scene.objects[object];
  o.id = 0;
  o.base_m = 0;
  o.set_center_xy({0.5 * out.scene.table_size_x_m, 0.5 * out.scene.table_size_y_m});
  ObjectColour c = source.colours[object];
  if (o.kind == Object3D::Kind::kBox) {
    o.box.yaw_rad += yaw_rad;
  } else {
    const double cy = std::cos(yaw_rad), sy = std::sin(yaw_rad);
    const Eigen::Vector3d d = c.texture_direction;
    c.texture_direction = Eigen::Vector3d(cy * d.x() - sy * d.y(), sy * d.x() + cy * d.y(), d.z());
  }
  out.scene.objects.push_back(o);
  out.colours.push_back(c);
  out.requested_objects = 1;
  return out;
}

Rgb hsv_to_rgb(double hue_deg, double saturation, double value) {
  const double h = std::fmod(std::fmod(hue_deg, 360.0) + 360.0, 360.0) / 60.0;
  const double s = std::clamp(saturation, 0.0, 1.0), v = std::clamp(value, 0.0, 1.0);
  const double c = v * s;
  const double x = c * (1 - std::fabs(std::fmod(h, 2.0) - 1));
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h) % 6) {
    case 0:
      r = c, g = x;
      break;
    case 1:
      r = x, g = c;
      break;
    case 2:
      g = c, b = x;
      break;
    case 3:
      g = x, b = c;
      break;
    case 4:
      r = x, b = c;
      break;
    default:
      r = c, b = x;
      break;
  }
  const double m = v - c;
  auto byte = [](double t) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(t, 0.0, 1.0) * 255));
  };
  return {byte(r + m), byte(g + m), byte(b + m)};
}

double footprint_distance(const Object3D& a, const Object3D& b) {
  return polygon_distance(footprint(a), footprint(b));
}

std::vector<Rgb> point_colours(const ColouredScene& scene, const ColouredSceneParams& params,
                               const std::vector<Eigen::Vector3f>& points,
                               const std::vector<int>& object_id, Rng& rng) {
  if (points.size() != object_id.size()) {
    throw std::invalid_argument("point_colours: " + std::to_string(points.size()) + " points but " +
                                std::to_string(object_id.size()) + " ids");
  }
  std::vector<Rgb> out;
  out.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int id = object_id[i];
    const bool on_object = id >= 0 && id < static_cast<int>(scene.scene.objects.size());
    const ObjectColour& c = on_object ? scene.colours[id] : scene.table;
    double texture = 0;
    if (on_object && c.texture_deg > 0) {
      const Object3D& o = scene.scene.objects[id];
      const Eigen::Vector2d centre = o.center_xy();
      Eigen::Vector3d local(points[i].x() - centre.x(), points[i].y() - centre.y(),
                            points[i].z() - o.base_m);
      if (o.kind == Object3D::Kind::kBox) {
        const double cy = std::cos(o.box.yaw_rad), sy = std::sin(o.box.yaw_rad);
        local = Eigen::Vector3d(cy * local.x() + sy * local.y(), -sy * local.x() + cy * local.y(),
                                local.z());
      }
      texture = c.texture_deg * std::sin(2 * std::numbers::pi * c.texture_direction.dot(local) /
                                         c.texture_period_m);
    }
    const double hue = c.hue_deg + texture + params.hue_noise_deg * rng.normal();
    const double value = c.value + params.value_noise * rng.normal();
    out.push_back(hsv_to_rgb(hue, c.saturation, value));
  }
  return out;
}

}  // namespace tabletop::synth
