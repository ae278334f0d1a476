#include "tabletop/synth/mesh_scene.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

namespace tabletop::synth {

namespace {
using K = CGAL::Simple_cartesian<double>;
using Triangle = K::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

K::Point_3 point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
Eigen::Vector3d vec(const K::Point_3& p) { return {p.x(), p.y(), p.z()}; }

// The intersection is a boost::variant before CGAL 6 and a std::variant from it.
template <class T, class Variant>
const T* alternative(const Variant& v) {
  if constexpr (requires { std::get_if<T>(&v); }) {
    return std::get_if<T>(&v);
  } else {
    return boost::get<T>(&v);
  }
}
}  // namespace

struct MeshRayCaster::Impl {
  std::vector<Triangle> triangles;
  std::optional<Tree> tree;
  bool with_table = false;
  double half = 1.0;
};

MeshRayCaster::MeshRayCaster(const TriangleMesh& object, bool with_table,
                             double table_half_size_m) {
  check_mesh(object, "MeshRayCaster");
  if (!(std::isfinite(table_half_size_m) && table_half_size_m > 0))
    throw std::invalid_argument("MeshRayCaster: table_half_size_m must be finite and > 0, got " +
                                std::to_string(table_half_size_m));
  auto impl = std::make_shared<Impl>();
  for (const Eigen::Vector3i& f : object.faces) {
    Triangle t(point(object.vertices[static_cast<std::size_t>(f[0])]),
               point(object.vertices[static_cast<std::size_t>(f[1])]),
               point(object.vertices[static_cast<std::size_t>(f[2])]));
    if (!t.is_degenerate()) impl->triangles.push_back(t);
  }
  if (impl->triangles.empty())
    throw std::invalid_argument("MeshRayCaster: the mesh has no non-degenerate face (" +
                                std::to_string(object.faces.size()) + " faces)");
  impl->tree.emplace(impl->triangles.begin(), impl->triangles.end());
  impl->tree->build();
  impl->with_table = with_table;
  impl->half = table_half_size_m;
  impl_ = std::move(impl);
}

RayHit MeshRayCaster::operator()(const Ray& ray, double max_range_m) const {
  if (!ray.origin.allFinite())
    throw std::invalid_argument("MeshRayCaster: ray.origin must be finite");
  if (!ray.direction.allFinite() || ray.direction.squaredNorm() == 0)
    throw std::invalid_argument("MeshRayCaster: ray.direction must be finite and non-zero");
  if (!(max_range_m > 0))
    throw std::invalid_argument("MeshRayCaster: max_range_m must be > 0, got " +
                                std::to_string(max_range_m));
  const Eigen::Vector3d d = ray.direction.normalized();
  RayHit best;
  double best_t = max_range_m;
  const K::Ray_3 query(point(ray.origin), K::Vector_3(d.x(), d.y(), d.z()));
  // first_intersection: the intersection nearest to the ray's source (CGAL >= 5.3).
  if (const auto hit = impl_->tree->first_intersection(query)) {
    if (const K::Point_3* p = alternative<K::Point_3>(hit->first)) {
      const double t = (vec(*p) - ray.origin).dot(d);
      if (t >= 0 && t <= best_t) {
        const Triangle& tri = *hit->second;
        Eigen::Vector3d n = (vec(tri.vertex(1)) - vec(tri.vertex(0)))
                                .cross(vec(tri.vertex(2)) - vec(tri.vertex(0)))
                                .normalized();
        if (n.dot(d) > 0) n = -n;
        best = {true, t, ray.origin + t * d, n, kMeshObjectId};
        best_t = t;
      }
    } else if (const K::Segment_3* s = alternative<K::Segment_3>(hit->first)) {
      // The ray runs in the triangle's plane: the segment's nearer end.
      const double t0 = (vec(s->source()) - ray.origin).dot(d);
      const double t1 = (vec(s->target()) - ray.origin).dot(d);
      const double t = std::max(0.0, std::min(t0, t1));
      if (t <= best_t) {
        best = {true, t, ray.origin + t * d, Eigen::Vector3d::Zero(), kMeshObjectId};
        best_t = t;
      }
    }
  }
  if (impl_->with_table && d.z() != 0) {
    const double t = -ray.origin.z() / d.z();
    const Eigen::Vector3d p = ray.origin + t * d;
    if (t > 0 && t < best_t && std::abs(p.x()) <= impl_->half && std::abs(p.y()) <= impl_->half) {
      best = {true, t, p, Eigen::Vector3d(0, 0, d.z() < 0 ? 1 : -1), kTableId};
    }
  }
  return best;
}

}  // namespace tabletop::synth
