#include "tabletop/synth/grasp_images.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "argument_checks.hpp"
#include "tabletop/synth/household_meshes.hpp"

namespace tabletop::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A box centred on the z axis, z in [z0, z0 + sz], each side cut into a grid of about `cell_m`
// squares (so that grasp regions can be smaller than a side), faces outward.
TriangleMesh tessellated_box(double sx, double sy, double sz, double z0, double cell_m) {
  TriangleMesh m;
  const Eigen::Vector3d lo(-sx / 2, -sy / 2, z0);
  // Each side: origin corner o, edge vectors u, v with u x v pointing outwards.
  struct Side {
    Eigen::Vector3d o, u, v;
  };
  const Eigen::Vector3d ex(sx, 0, 0), ey(0, sy, 0), ez(0, 0, sz);
  const std::vector<Side> sides{{lo, ey, ex},      {lo + ez, ex, ey}, {lo, ex, ez},
                                {lo + ey, ez, ex}, {lo, ez, ey},      {lo + ex, ey, ez}};
  for (const Side& s : sides) {
    const int nu = std::max(1, static_cast<int>(std::ceil(s.u.norm() / cell_m)));
    const int nv = std::max(1, static_cast<int>(std::ceil(s.v.norm() / cell_m)));
    const int base = static_cast<int>(m.vertices.size());
    for (int j = 0; j <= nv; ++j)
      for (int i = 0; i <= nu; ++i)
        m.vertices.push_back(s.o + s.u * (static_cast<double>(i) / nu) +
                             s.v * (static_cast<double>(j) / nv));
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        const int a = base + j * (nu + 1) + i, b = a + 1, c = a + nu + 2, d = a + nu + 1;
        m.faces.emplace_back(a, b, c);
        m.faces.emplace_back(a, c, d);
      }
  }
  return m;
}

Eigen::Vector3d centroid(const TriangleMesh& m, std::size_t f) {
  return (m.vertices[m.faces[f][0]] + m.vertices[m.faces[f][1]] + m.vertices[m.faces[f][2]]) / 3;
}

Eigen::Vector3d face_normal(const TriangleMesh& m, std::size_t f) {
  const Eigen::Vector3d a = m.vertices[m.faces[f][0]], b = m.vertices[m.faces[f][1]],
                        c = m.vertices[m.faces[f][2]];
  return (b - a).cross(c - a).normalized();
}

template <typename Pred>
LabelledMesh label(TriangleMesh mesh, Pred in_region) {
  LabelledMesh out;
  out.grasp_face.resize(mesh.faces.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    out.grasp_face[f] = in_region(centroid(mesh, f), face_normal(mesh, f)) ? 1 : 0;
  out.mesh = std::move(mesh);
  return out;
}

// A profile (r, z) with extra points every `step_m` along each segment, so bands of z or r can
// be labelled face by face.
std::vector<Eigen::Vector2d> refined(const std::vector<Eigen::Vector2d>& p, double step_m) {
  std::vector<Eigen::Vector2d> out{p.front()};
  for (std::size_t k = 1; k < p.size(); ++k) {
    const int n = std::max(1, static_cast<int>(std::ceil((p[k] - p[k - 1]).norm() / step_m)));
    for (int i = 1; i <= n; ++i) out.push_back(p[k - 1] + (p[k] - p[k - 1]) * (double(i) / n));
  }
  return out;
}

}  // namespace

const std::vector<std::string>& grasp_class_names() {
  static const std::vector<std::string> kNames{"book", "cereal_bowl", "eraser", "martini_glass",
                                               "cup",  "pencil",      "mug",    "stapler"};
  return kNames;
}

GraspClass grasp_class(const std::string& name) {
  const auto& n = grasp_class_names();
  const auto it = std::find(n.begin(), n.end(), name);
  if (it == n.end()) {
    std::string all;
    for (const auto& s : n) all += (all.empty() ? "" : ", ") + s;
    throw std::invalid_argument("grasp class '" + name + "' is not one of " + all);
  }
  return static_cast<GraspClass>(it - n.begin());
}

LabelledMesh grasp_class_mesh(GraspClass c, double jitter, Rng& rng) {
  if (!(jitter >= 0 && jitter < 0.5))
    detail::fail("grasp_class_mesh", "jitter", detail::to_text(jitter), "must be in [0, 0.5)");
  auto j = [&](double v) { return v * (1 + rng.uniform(-jitter, jitter)); };
  switch (c) {
    case GraspClass::kBook: {
      const double w = j(0.155), l = j(0.23), t = j(0.03);
      // Lying flat: picked up by pinching an edge, the middle half of any of its four sides.
      return label(tessellated_box(w, l, t, 0, 0.01),
                   [=](const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
                     return (std::abs(n.x()) > 0.9 && std::abs(p.y()) < l / 4) ||
                            (std::abs(n.y()) > 0.9 && std::abs(p.x()) < w / 4);
                   });
    }
    case GraspClass::kEraser: {
      const double lx = j(0.05), ly = j(0.02), lz = j(0.012);
      return label(tessellated_box(lx, ly, lz, 0, 0.004),
                   [=](const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
                     return std::abs(n.y()) > 0.9 && std::abs(p.x()) < lx / 6;
                   });
    }
    case GraspClass::kStapler: {
      const double l = j(0.16), w = j(0.035), base_h = j(0.012), arm_h = j(0.025);
      const TriangleMesh base = tessellated_box(l, w, base_h, 0, 0.01);
      TriangleMesh arm = tessellated_box(0.94 * l, 0.85 * w, arm_h, base_h, 0.01);
      const double top = base_h + arm_h;
      return label(merged(base, arm), [=](const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
        return n.z() > 0.9 && p.z() > top - 1e-9 && p.x() < 0;
      });
    }
    case GraspClass::kPencil: {
      const double r = j(0.0045), len = j(0.17);
      const TriangleMesh standing =
          revolved_mesh(refined({{0, 0}, {r, 0}, {r, 0.92 * len}, {0, len}}, len / 24), 12);
      const TriangleMesh m = lying(standing);  // along y after lying (turned about x)
      return label(m, [=](const Eigen::Vector3d& p, const Eigen::Vector3d&) {
        return std::abs(p.y()) < len / 6;
      });
    }
    case GraspClass::kMug:
    case GraspClass::kCup: {
      const bool mug = c == GraspClass::kMug;
      const double radius = j(mug ? 0.04 : 0.042), height = j(mug ? 0.095 : 0.06);
      const double wall = mug ? 0.005 : 0.004;
      const double hr = 0.3 * height, tube = mug ? 0.007 : 0.005;  // handle radius
      return label(
          mug_mesh(radius, wall, mug ? 0.008 : 0.006, height, hr, tube),
          [=](const Eigen::Vector3d& p, const Eigen::Vector3d&) { return p.x() > radius + 0.001; });
    }
    case GraspClass::kMartiniGlass: {
      const double base_r = j(0.035), stem_r = j(0.004), stem_top = j(0.1), bowl_r = j(0.055),
                   top = stem_top + j(0.07);
      const TriangleMesh m = revolved_mesh(refined({{0, 0},
                                                    {base_r, 0},
                                                    {base_r, 0.004},
                                                    {stem_r, 0.008},
                                                    {stem_r, stem_top},
                                                    {bowl_r, top},
                                                    {0, top}},
                                                   0.01),
                                           32);
      return label(m, [=](const Eigen::Vector3d& p, const Eigen::Vector3d&) {
        return p.z() > 0.012 && p.z() < stem_top && std::hypot(p.x(), p.y()) < 1.5 * stem_r;
      });
    }
    case GraspClass::kCerealBowl: {
      const double r = j(0.075), h = j(0.065), wall = 0.004;
      const TriangleMesh m = revolved_mesh(refined({{0, 0},
                                                    {0.4 * r, 0},
                                                    {0.8 * r, 0.45 * h},
                                                    {r, h},
                                                    {r - wall, h},
                                                    {0.8 * r - wall, 0.45 * h + wall},
                                                    {0.4 * r - wall, wall},
                                                    {0, wall}},
                                                   0.006),
                                           40);
      return label(m, [=](const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
        return p.z() > 0.8 * h &&
               Eigen::Vector2d(n.x(), n.y()).dot(Eigen::Vector2d(p.x(), p.y())) > 0;
      });
    }
  }
  throw std::logic_error("grasp_class_mesh: unknown class");
}

Rendering render_labelled(const LabelledMesh& object, const Eigen::Isometry3d& table_from_object,
                          const CameraPose& camera, const PinholeIntrinsics& in,
                          const Appearance& look, Rng& rng) {
  constexpr const char* kFn = "render_labelled";
  check_mesh(object.mesh, kFn);
  if (object.grasp_face.size() != object.mesh.faces.size())
    detail::fail(kFn, "grasp_face", std::to_string(object.grasp_face.size()) + " labels",
                 "must have one per face (" + std::to_string(object.mesh.faces.size()) + ")");
  if (in.width <= 0 || in.height <= 0 || !(in.fx > 0) || !(in.fy > 0))
    detail::fail(kFn, "intrinsics", std::to_string(in.width) + " x " + std::to_string(in.height),
                 "must be a positive size with positive focal lengths");
  const int w = in.width, h = in.height;
  Rendering out;
  out.image = {w, h, std::vector<std::uint8_t>(3 * static_cast<std::size_t>(w) * h)};
  out.object = Mask(w, h, 0);
  out.grasp = Mask(w, h, 0);
  out.depth = Grid2<float>(w, h, std::numeric_limits<float>::infinity());
  std::vector<int> face_at(static_cast<std::size_t>(w) * h, -1);
  std::vector<Eigen::Vector3f> obj_at(static_cast<std::size_t>(w) * h);
  const Eigen::Isometry3d cam_from_obj = camera.table_from_camera.inverse() * table_from_object;
  std::vector<Eigen::Vector3d> pc(object.mesh.vertices.size());
  for (std::size_t i = 0; i < pc.size(); ++i) pc[i] = cam_from_obj * object.mesh.vertices[i];
  constexpr double kNear = 1e-3;
  for (std::size_t f = 0; f < object.mesh.faces.size(); ++f) {
    const auto& t = object.mesh.faces[f];
    const Eigen::Vector3d a = pc[t[0]], b = pc[t[1]], c = pc[t[2]];
    if (a.z() < kNear || b.z() < kNear || c.z() < kNear) continue;  // (objects are in front)
    const Eigen::Vector2d pa(in.fx * a.x() / a.z() + in.cx, in.fy * a.y() / a.z() + in.cy);
    const Eigen::Vector2d pb(in.fx * b.x() / b.z() + in.cx, in.fy * b.y() / b.z() + in.cy);
    const Eigen::Vector2d pcc(in.fx * c.x() / c.z() + in.cx, in.fy * c.y() / c.z() + in.cy);
    const double area = (pb - pa).x() * (pcc - pa).y() - (pb - pa).y() * (pcc - pa).x();
    if (area == 0) continue;
    const int x0 = std::max(0, static_cast<int>(std::ceil(std::min({pa.x(), pb.x(), pcc.x()}))));
    const int x1 =
        std::min(w - 1, static_cast<int>(std::floor(std::max({pa.x(), pb.x(), pcc.x()}))));
    const int y0 = std::max(0, static_cast<int>(std::ceil(std::min({pa.y(), pb.y(), pcc.y()}))));
    const int y1 =
        std::min(h - 1, static_cast<int>(std::floor(std::max({pa.y(), pb.y(), pcc.y()}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d q(x, y);
        auto edge = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v,
                       const Eigen::Vector2d& p) {
          return (v - u).x() * (p - u).y() - (v - u).y() * (p - u).x();
        };
        const double w0 = edge(pb, pcc, q) / area, w1 = edge(pcc, pa, q) / area,
                     w2 = edge(pa, pb, q) / area;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        // Perspective-correct depth: 1/z is linear in the image.
        const double inv_z = w0 / a.z() + w1 / b.z() + w2 / c.z();
        const double z = 1 / inv_z;
        const std::size_t i = static_cast<std::size_t>(y) * w + x;
        if (!(z < out.depth.data[i])) continue;
        out.depth.data[i] = static_cast<float>(z);
        face_at[i] = static_cast<int>(f);
        const Eigen::Vector3d po =
            (w0 / a.z() * object.mesh.vertices[t[0]] + w1 / b.z() * object.mesh.vertices[t[1]] +
             w2 / c.z() * object.mesh.vertices[t[2]]) *
            z;
        obj_at[i] = po.cast<float>();
      }
  }
  const Eigen::Vector3d light = look.light_camera.normalized();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      Eigen::Vector3d rgb;
      const int f = face_at[i];
      if (f < 0) {
        const double s = static_cast<double>(y) / std::max(1, h - 1);
        rgb = (1 - s) * look.background_top + s * look.background_bottom;
      } else {
        out.object.data[i] = 1;
        out.grasp.data[i] = object.grasp_face[static_cast<std::size_t>(f)];
        const auto& t = object.mesh.faces[static_cast<std::size_t>(f)];
        Eigen::Vector3d n = (pc[t[1]] - pc[t[0]]).cross(pc[t[2]] - pc[t[0]]).normalized();
        if (n.dot(-pc[t[0]]) < 0) n = -n;  // face the camera
        const double shade = look.ambient + (1 - look.ambient) * std::max(0.0, n.dot(light));
        Eigen::Vector3d base = look.object_rgb;
        if (look.stripe_period_m > 0 && look.stripe_fraction > 0) {
          const double u = obj_at[i].z() / look.stripe_period_m;
          if (u - std::floor(u) < look.stripe_fraction) base = look.stripe_rgb;
        }
        rgb = shade * base;
      }
      for (int k = 0; k < 3; ++k) {
        const double v = rgb[k] + (look.pixel_noise > 0 ? rng.normal(0, look.pixel_noise) : 0.0);
        out.image.rgb[3 * i + static_cast<std::size_t>(k)] =
            static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
      }
    }
  return out;
}

Rendering random_grasp_image(GraspClass c, const GraspImageParams& p, Rng& rng) {
  const LabelledMesh obj = grasp_class_mesh(c, p.size_jitter, rng);
  // Pose: a random turn about the vertical and a small tilt, centred on the origin.
  const double yaw = rng.uniform(0, 2 * kPi);
  const double tilt_axis = rng.uniform(0, 2 * kPi);
  const double tilt = rng.uniform(-p.tilt_max_deg, p.tilt_max_deg) * kPi / 180;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      (Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(tilt_axis), std::sin(tilt_axis), 0)) *
       Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))
          .toRotationMatrix();
  const Eigen::Vector3d centre = pose * bounding_box(obj.mesh).center();
  pose.translation() = -centre;
  const double dist = rng.uniform(p.distance_min_m, p.distance_max_m);
  const double elev = rng.uniform(p.elevation_min_deg, p.elevation_max_deg) * kPi / 180;
  const double az = rng.uniform(0, 2 * kPi);
  const Eigen::Vector3d eye = dist * Eigen::Vector3d(std::cos(elev) * std::cos(az),
                                                     std::cos(elev) * std::sin(az), std::sin(elev));
  const CameraPose cam = look_at(eye, Eigen::Vector3d::Zero());
  Appearance a;
  for (int k = 0; k < 3; ++k) {
    a.object_rgb[k] = rng.uniform(40, 230);
    a.stripe_rgb[k] = rng.uniform(40, 230);
    a.background_top[k] = rng.uniform(30, 220);
    a.background_bottom[k] = rng.uniform(30, 220);
  }
  a.stripe_fraction = rng.uniform() < 0.5 ? rng.uniform(0.2, 0.6) : 0.0;
  a.stripe_period_m = rng.uniform(0.01, 0.04);
  a.light_camera = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 0.2), -1);
  a.ambient = rng.uniform(0.2, 0.5);
  a.pixel_noise = p.pixel_noise;
  return render_labelled(obj, pose, cam, p.intrinsics, a, rng);
}

}  // namespace tabletop::synth
