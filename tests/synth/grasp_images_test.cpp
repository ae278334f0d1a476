// The grasp-image renderer: a box's mask against its analytic projection, depth against the ray
// caster, labels on the object for every class, and reproducibility.
#include "tabletop/synth/grasp_images.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tabletop/synth/household_meshes.hpp"
#include "tabletop/synth/mesh_scene.hpp"

namespace tabletop::synth {
namespace {

// Inside the convex polygon (counter-clockwise or clockwise) given by its hull points?
bool inside_hull(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& q) {
  int sign = 0;
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Eigen::Vector2d a = hull[k], b = hull[(k + 1) % hull.size()];
    const double c = (b - a).x() * (q - a).y() - (b - a).y() * (q - a).x();
    const int s = c > 0 ? 1 : (c < 0 ? -1 : 0);
    if (s == 0) continue;
    if (sign == 0) sign = s;
    if (s != sign) return false;
  }
  return true;
}

std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

TEST(RenderLabelled, ABoxMaskIsItsProjectedHull) {
  LabelledMesh box{box_mesh(0.1, 0.06, 0.08), {}};
  box.grasp_face.assign(box.mesh.faces.size(), 0);
  box.grasp_face[0] = 1;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const CameraPose cam = look_at({-0.35, -0.2, 0.3}, {0, 0, 0.04});
  const PinholeIntrinsics in;
  Rng rng(1);
  const Rendering r = render_labelled(box, pose, cam, in, Appearance{}, rng);
  // The silhouette of a convex box is the convex hull of its projected corners.
  std::vector<Eigen::Vector2d> corners;
  const Eigen::Isometry3d cam_from_obj = cam.table_from_camera.inverse() * pose;
  for (const auto& v : box.mesh.vertices) {
    const Eigen::Vector3d c = cam_from_obj * v;
    corners.emplace_back(in.fx * c.x() / c.z() + in.cx, in.fy * c.y() / c.z() + in.cy);
  }
  const auto hull = convex_hull(corners);
  double perimeter = 0;
  for (std::size_t k = 0; k < hull.size(); ++k)
    perimeter += (hull[(k + 1) % hull.size()] - hull[k]).norm();
  int differ = 0, inside = 0;
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      const bool want = inside_hull(hull, {x, y});
      inside += want;
      differ += want != (r.object.at(x, y) == 1);
    }
  EXPECT_GT(inside, 5000);
  // Only pixel centres exactly on the outline can disagree (ties at edges): a handful at most.
  EXPECT_LT(differ, 0.05 * perimeter) << "inside " << inside;
  // Depth equals the ray caster's along each pixel's ray (to float precision).
  const MeshRayCaster cast(transformed(box.mesh, pose), false);
  int checked = 0;
  for (int y = 0; y < in.height; y += 7)
    for (int x = 0; x < in.width; x += 7) {
      if (!r.object.at(x, y)) continue;
      const Eigen::Vector3d d = pixel_direction(in, x, y);
      Ray ray;
      ray.origin = cam.table_from_camera.translation();
      ray.direction = (cam.table_from_camera.linear() * d).normalized();
      const RayHit hit = cast(ray, 5.0);
      ASSERT_TRUE(hit.hit);
      EXPECT_NEAR(r.depth.at(x, y), hit.t / d.norm(), 1e-5);
      ++checked;
    }
  EXPECT_GT(checked, 50);
  // The labelled face's pixels are a subset of the object's.
  for (std::size_t i = 0; i < r.grasp.data.size(); ++i)
    if (r.grasp.data[i]) {
      ASSERT_EQ(r.object.data[i], 1);
    }
}

TEST(RandomGraspImage, EveryClassHasItsGraspRegionOnTheObject) {
  for (const auto& name : grasp_class_names()) {
    Rng rng(42);
    int with_grasp = 0;
    for (int k = 0; k < 6; ++k) {
      const Rendering r = random_grasp_image(grasp_class(name), {}, rng);
      std::size_t obj = 0, grasp = 0;
      for (std::size_t i = 0; i < r.object.data.size(); ++i) {
        obj += r.object.data[i];
        grasp += r.grasp.data[i];
        if (r.grasp.data[i]) {
          ASSERT_EQ(r.object.data[i], 1) << name;
        }
      }
      EXPECT_GT(obj, 500u) << name;   // the object is in view
      EXPECT_LT(grasp, obj) << name;  // the region is part of it
      with_grasp += grasp > 0;
    }
    // The region can be hidden in a view (a handle behind the mug), but not in most.
    EXPECT_GE(with_grasp, 4) << name;
  }
}

TEST(RandomGraspImage, IsAFunctionOfTheSeed) {
  Rng a(5), b(5);
  const Rendering ra = random_grasp_image(GraspClass::kMug, {}, a);
  const Rendering rb = random_grasp_image(GraspClass::kMug, {}, b);
  EXPECT_EQ(ra.image.rgb, rb.image.rgb);
  EXPECT_EQ(ra.grasp.data, rb.grasp.data);
}

TEST(GraspClass, NamesRoundTripAndUnknownNamesAreErrors) {
  for (const auto& n : grasp_class_names())
    EXPECT_EQ(grasp_class_names()[static_cast<std::size_t>(grasp_class(n))], n);
  EXPECT_THROW(grasp_class("teapot"), std::invalid_argument);
  Rng rng(1);
  EXPECT_THROW(grasp_class_mesh(GraspClass::kBook, 0.7, rng), std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::synth
