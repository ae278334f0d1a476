#include "tabletop/synth/household_meshes.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace tabletop::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void bad(const char* fn, const char* field, const std::string& rule, double value) {
  std::ostringstream s;
  s.precision(17);
  s << fn << ": " << field << " " << rule << ", got " << value;
  throw std::invalid_argument(s.str());
}

void positive(const char* fn, const char* field, double v) {
  if (!(std::isfinite(v) && v > 0)) bad(fn, field, "must be finite and > 0", v);
}

void segments_ok(const char* fn, int segments) {
  if (segments < 3) bad(fn, "segments", "must be >= 3", segments);
}

}  // namespace

TriangleMesh box_mesh(double size_x_m, double size_y_m, double size_z_m) {
  positive("box_mesh", "size_x_m", size_x_m);
  positive("box_mesh", "size_y_m", size_y_m);
  positive("box_mesh", "size_z_m", size_z_m);
  TriangleMesh m;
  const double x = 0.5 * size_x_m, y = 0.5 * size_y_m, z = size_z_m;
  for (int k = 0; k < 8; ++k)
    m.vertices.emplace_back(k & 1 ? x : -x, k & 2 ? y : -y, k & 4 ? z : 0.0);
  // Each face's corners counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.faces.emplace_back(q[0], q[1], q[2]);
    m.faces.emplace_back(q[0], q[2], q[3]);
  }
  return m;
}

TriangleMesh revolved_mesh(const std::vector<Eigen::Vector2d>& profile, int segments) {
  constexpr const char* kFn = "revolved_mesh";
  segments_ok(kFn, segments);
  if (profile.size() < 3) bad(kFn, "profile size", "must be >= 3", profile.size());
  for (std::size_t k = 0; k < profile.size(); ++k) {
    if (!profile[k].allFinite()) bad(kFn, "profile point", "must be finite", k);
    const bool end = k == 0 || k + 1 == profile.size();
    if (end && profile[k].x() != 0.0) bad(kFn, "profile end radius", "must be 0", profile[k].x());
    if (!end && !(profile[k].x() > 0.0))
      bad(kFn, "profile inner radius", "must be > 0", profile[k].x());
  }
  TriangleMesh m;
  // Vertex index of profile point k at sector j (the axis points have one vertex each).
  std::vector<int> first(profile.size());
  for (std::size_t k = 0; k < profile.size(); ++k) {
    first[k] = static_cast<int>(m.vertices.size());
    const double r = profile[k].x(), z = profile[k].y();
    if (r == 0.0) {
      m.vertices.emplace_back(0.0, 0.0, z);
      continue;
    }
    for (int j = 0; j < segments; ++j) {
      const double a = 2 * kPi * j / segments;
      m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
  }
  const auto at = [&](std::size_t k, int j) {
    return profile[k].x() == 0.0 ? first[k] : first[k] + j % segments;
  };
  // Solid on the profile's left: triangles (a, b, c) and (a, c, d) of the quad a = (k, j),
  // b = (k, j + 1), c = (k + 1, j + 1), d = (k + 1, j) face outward.
  for (std::size_t k = 0; k + 1 < profile.size(); ++k)
    for (int j = 0; j < segments; ++j) {
      const int a = at(k, j), b = at(k, j + 1), c = at(k + 1, j + 1), d = at(k + 1, j);
      if (a != b) m.faces.emplace_back(a, b, c);
      if (c != d) m.faces.emplace_back(a, c, d);
    }
  return m;
}

TriangleMesh cylinder_mesh(double radius_m, double height_m, int segments) {
  positive("cylinder_mesh", "radius_m", radius_m);
  positive("cylinder_mesh", "height_m", height_m);
  return revolved_mesh({{0, 0}, {radius_m, 0}, {radius_m, height_m}, {0, height_m}}, segments);
}

TriangleMesh bottle_mesh(double body_radius_m, double neck_radius_m, double body_height_m,
                         double shoulder_height_m, double height_m, int segments) {
  constexpr const char* kFn = "bottle_mesh";
  positive(kFn, "body_radius_m", body_radius_m);
  positive(kFn, "neck_radius_m", neck_radius_m);
  positive(kFn, "body_height_m", body_height_m);
  positive(kFn, "shoulder_height_m", shoulder_height_m);
  if (!(neck_radius_m < body_radius_m))
    bad(kFn, "neck_radius_m", "must be < body_radius_m", neck_radius_m);
  if (!(body_height_m + shoulder_height_m < height_m))
    bad(kFn, "height_m", "must exceed body_height_m + shoulder_height_m", height_m);
  return revolved_mesh({{0, 0},
                        {body_radius_m, 0},
                        {body_radius_m, body_height_m},
                        {neck_radius_m, body_height_m + shoulder_height_m},
                        {neck_radius_m, height_m},
                        {0, height_m}},
                       segments);
}

TriangleMesh cup_mesh(double outer_radius_m, double wall_m, double bottom_m, double height_m,
                      int segments) {
  constexpr const char* kFn = "cup_mesh";
  positive(kFn, "outer_radius_m", outer_radius_m);
  positive(kFn, "wall_m", wall_m);
  positive(kFn, "bottom_m", bottom_m);
  positive(kFn, "height_m", height_m);
  if (!(wall_m < outer_radius_m)) bad(kFn, "wall_m", "must be < outer_radius_m", wall_m);
  if (!(bottom_m < height_m)) bad(kFn, "bottom_m", "must be < height_m", bottom_m);
  const double inner = outer_radius_m - wall_m;
  return revolved_mesh({{0, 0},
                        {outer_radius_m, 0},
                        {outer_radius_m, height_m},
                        {inner, height_m},
                        {inner, bottom_m},
                        {0, bottom_m}},
                       segments);
}

TriangleMesh mug_mesh(double outer_radius_m, double wall_m, double bottom_m, double height_m,
                      double handle_radius_m, double handle_tube_m, int segments) {
  constexpr const char* kFn = "mug_mesh";
  TriangleMesh cup = cup_mesh(outer_radius_m, wall_m, bottom_m, height_m, segments);
  positive(kFn, "handle_radius_m", handle_radius_m);
  positive(kFn, "handle_tube_m", handle_tube_m);
  if (!(handle_tube_m < 0.5 * wall_m + handle_radius_m))
    bad(kFn, "handle_tube_m", "must be < wall_m / 2 + handle_radius_m", handle_tube_m);
  if (!(handle_radius_m + handle_tube_m < 0.5 * height_m))
    bad(kFn, "handle_radius_m + handle_tube_m", "must be < height_m / 2",
        handle_radius_m + handle_tube_m);
  // Centre line: c(t) = o + R (sin t, 0, cos t), t in [0, pi], in the x-z plane; the tube's
  // circle at t spans the centre line's normal plane.
  const Eigen::Vector3d o(outer_radius_m - 0.5 * wall_m, 0.0, 0.5 * height_m);
  const int rings = segments / 2 + 1, around = std::max(8, segments / 4);
  TriangleMesh h;
  for (int i = 0; i < rings; ++i) {
    const double t = kPi * i / (rings - 1);
    const Eigen::Vector3d radial(std::sin(t), 0.0, std::cos(t));
    const Eigen::Vector3d centre = o + handle_radius_m * radial;
    for (int j = 0; j < around; ++j) {
      const double a = 2 * kPi * j / around;
      h.vertices.push_back(
          centre + handle_tube_m * (std::cos(a) * radial + std::sin(a) * Eigen::Vector3d::UnitY()));
    }
  }
  // With radial r = (sin t, 0, cos t) and tangent u = (cos t, 0, -sin t), u x (d/da of the ring)
  // is the outward normal cos(a) r + sin(a) y, so (a, c, b) and (a, d, c) face outward.
  for (int i = 0; i + 1 < rings; ++i)
    for (int j = 0; j < around; ++j) {
      const int a = i * around + j, b = i * around + (j + 1) % around;
      const int c = (i + 1) * around + (j + 1) % around, d = (i + 1) * around + j;
      h.faces.emplace_back(a, c, b);
      h.faces.emplace_back(a, d, c);
    }
  // End caps (fans about each end's centre), facing away from the tube.
  for (const int i : {0, rings - 1}) {
    const double t = kPi * i / (rings - 1);
    const int centre = static_cast<int>(h.vertices.size());
    h.vertices.push_back(o + handle_radius_m * Eigen::Vector3d(std::sin(t), 0.0, std::cos(t)));
    for (int j = 0; j < around; ++j) {
      const int a = i * around + j, b = i * around + (j + 1) % around;
      // (b - centre) x (a - centre) points along +tangent: outward at the far end only.
      if (i == 0) {
        h.faces.emplace_back(centre, a, b);
      } else {
        h.faces.emplace_back(centre, b, a);
      }
    }
  }
  return merged(cup, h);
}

TriangleMesh lying(const TriangleMesh& standing) {
  Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
  turn.linear() = Eigen::AngleAxisd(0.5 * kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  TriangleMesh out = transformed(standing, turn);
  const Eigen::AlignedBox3d box = bounding_box(out);
  const Eigen::Vector3d shift(-box.center().x(), -box.center().y(), -box.min().z());
  for (Eigen::Vector3d& v : out.vertices) v += shift;
  return out;
}

}  // namespace tabletop::synth
