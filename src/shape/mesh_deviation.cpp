#include "tabletop/shape/mesh_deviation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <list>
#include <numeric>
#include <stdexcept>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

namespace tabletop::shape {
namespace {

using K = CGAL::Simple_cartesian<double>;
using Triangle = K::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

K::Point_3 point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

std::vector<Triangle> usable_triangles(const TriangleMesh& mesh) {
  std::vector<Triangle> out;
  out.reserve(mesh.faces.size());
  for (const Eigen::Vector3i& f : mesh.faces) {
    Triangle t(point(mesh.vertices[static_cast<std::size_t>(f[0])]),
               point(mesh.vertices[static_cast<std::size_t>(f[1])]),
               point(mesh.vertices[static_cast<std::size_t>(f[2])]));
    if (!t.is_degenerate()) out.push_back(t);
  }
  return out;
}

double interpolated(const std::vector<double>& sorted, double q) {
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

std::vector<Eigen::Vector3d> sample_surface(const TriangleMesh& mesh, std::size_t n, Rng& rng) {
  check_mesh(mesh, "sample_surface");
  std::vector<double> cumulative(mesh.faces.size());
  double total = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    total += face_area(mesh, f);
    cumulative[f] = total;
  }
  if (n > 0 && !(total > 0))
    throw std::invalid_argument("sample_surface: the mesh has no area (" +
                                std::to_string(mesh.faces.size()) + " faces)");
  std::vector<Eigen::Vector3d> out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double target = rng.uniform() * total;
    std::size_t f = static_cast<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), target) - cumulative.begin());
    f = std::min(f, mesh.faces.size() - 1);
    // A zero-area face has cumulative equal to its predecessor's and is never chosen.
    const Eigen::Vector3i& t = mesh.faces[f];
    const double su = std::sqrt(rng.uniform()), v = rng.uniform();
    out.push_back((1 - su) * mesh.vertices[static_cast<std::size_t>(t[0])] +
                  su * (1 - v) * mesh.vertices[static_cast<std::size_t>(t[1])] +
                  su * v * mesh.vertices[static_cast<std::size_t>(t[2])]);
  }
  return out;
}

std::vector<double> distances_to_mesh(const std::vector<Eigen::Vector3d>& points,
                                      const TriangleMesh& mesh) {
  check_mesh(mesh, "distances_to_mesh");
  const std::vector<Triangle> triangles = usable_triangles(mesh);
  if (triangles.empty())
    throw std::invalid_argument("distances_to_mesh: the mesh has no non-degenerate face (" +
                                std::to_string(mesh.faces.size()) + " faces)");
  Tree tree(triangles.begin(), triangles.end());
  tree.accelerate_distance_queries();
  std::vector<double> out;
  out.reserve(points.size());
  for (const Eigen::Vector3d& p : points) out.push_back(std::sqrt(tree.squared_distance(point(p))));
  return out;
}

DeviationStats summarize_distances(std::vector<double> d) {
  DeviationStats s;
  s.samples = d.size();
  if (d.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.min = s.q1 = s.median = s.q3 = s.max = s.mean = nan;
    return s;
  }
  std::sort(d.begin(), d.end());
  s.min = d.front();
  s.max = d.back();
  s.q1 = interpolated(d, 0.25);
  s.median = interpolated(d, 0.5);
  s.q3 = interpolated(d, 0.75);
  s.mean = std::accumulate(d.begin(), d.end(), 0.0) / static_cast<double>(d.size());
  return s;
}

MeshDeviation mesh_deviation(const TriangleMesh& truth, const TriangleMesh& reconstruction,
                             std::size_t samples, Rng& rng) {
  MeshDeviation out;
  const std::vector<Eigen::Vector3d> points = sample_surface(truth, samples, rng);
  check_mesh(reconstruction, "mesh_deviation");
  if (usable_triangles(reconstruction).empty()) {
    out.status = "empty_reconstruction";
    out.stats = summarize_distances({});
    return out;
  }
  out.stats = summarize_distances(distances_to_mesh(points, reconstruction));
  return out;
}

}  // namespace tabletop::shape
