// The CGAL half of surface.hpp: the thesis's Delaunay baseline, closed into a watertight mesh.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include "tabletop/shape/surface.hpp"

namespace tabletop::shape {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using Delaunay = CGAL::Delaunay_triangulation_2<K, Tds>;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  return v[m];
}

}  // namespace

TriangleMesh delaunay_mesh(const std::vector<Eigen::Vector3d>& points, const DelaunayParams& params,
                           Rng& rng) {
  if (!(params.edge_factor > 0) || !std::isfinite(params.edge_factor))
    throw std::invalid_argument("delaunay_mesh: edge_factor = " +
                                std::to_string(params.edge_factor) + " (must be finite and > 0)");
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw std::invalid_argument("delaunay_mesh: point " + std::to_string(i) + " is not finite");
  // Uniform sample without replacement (a partial Fisher-Yates shuffle), kept in input order.
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const std::size_t n = std::min(params.samples, points.size());
  for (std::size_t i = 0; i < n; ++i)
    std::swap(order[i], order[i + rng.uniform_index(order.size() - i)]);
  order.resize(n);
  std::sort(order.begin(), order.end());
  std::vector<Eigen::Vector3d> sample;
  for (const auto i : order) sample.push_back(points[i]);
  TriangleMesh mesh;
  if (sample.size() < 3) return mesh;

  std::vector<std::pair<K::Point_2, std::size_t>> sites;
  for (std::size_t i = 0; i < sample.size(); ++i)
    sites.emplace_back(K::Point_2(sample[i].x(), sample[i].y()), i);
  Delaunay dt(sites.begin(), sites.end());
  if (dt.dimension() < 2) return mesh;  // collinear (or coincident) projections

  // Median edge lengths of the triangulation, in the projection and lifted to 3D.
  std::vector<double> len2, len3;
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const std::size_t a = e->first->vertex(Delaunay::cw(e->second))->info();
    const std::size_t b = e->first->vertex(Delaunay::ccw(e->second))->info();
    len2.push_back((sample[a].head<2>() - sample[b].head<2>()).norm());
    len3.push_back((sample[a] - sample[b]).norm());
  }
  const double max2 = params.edge_factor * median(len2);
  const double max3 = params.edge_factor * median(len3);

  std::vector<Eigen::Vector3i> kept;  // counter-clockwise seen from above
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    const Eigen::Vector3i t(static_cast<int>(f->vertex(0)->info()),
                            static_cast<int>(f->vertex(1)->info()),
                            static_cast<int>(f->vertex(2)->info()));
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) {
      const auto& p = sample[static_cast<std::size_t>(t[k])];
      const auto& q = sample[static_cast<std::size_t>(t[(k + 1) % 3])];
      ok = (p.head<2>() - q.head<2>()).norm() <= max2 && (p - q).norm() <= max3;
    }
    if (ok) kept.push_back(t);
  }
  if (kept.empty()) return mesh;

  // Front: the samples; back: their projections on the table (index + m).
  const int m = static_cast<int>(sample.size());
  mesh.vertices = sample;
  for (const auto& p : sample) mesh.vertices.emplace_back(p.x(), p.y(), 0.0);
  std::map<std::pair<int, int>, int> directed;  // directed edge -> uses
  for (const auto& t : kept) {
    mesh.faces.push_back(t);
    mesh.faces.emplace_back(t[0] + m, t[2] + m, t[1] + m);
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  // The outer contour (and the rim of any hole): a directed edge a -> b whose reverse is unused,
  // with the front on its left. The wall (a, a', b'), (a, b', b) faces outwards (to the right).
  for (const auto& [edge, uses] : directed) {
    const auto [a, b] = edge;
    if (directed.count({b, a})) continue;
    mesh.faces.emplace_back(a, a + m, b + m);
    mesh.faces.emplace_back(a, b + m, b);
  }
  // Drop unused vertices (samples in no kept triangle), keeping the order.
  std::vector<int> remap(mesh.vertices.size(), -1);
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k) remap[static_cast<std::size_t>(f[k])] = 0;
  TriangleMesh out;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (remap[i] == 0) {
      remap[i] = static_cast<int>(out.vertices.size());
      out.vertices.push_back(mesh.vertices[i]);
    }
  for (const auto& f : mesh.faces)
    out.faces.emplace_back(remap[static_cast<std::size_t>(f[0])],
                           remap[static_cast<std::size_t>(f[1])],
                           remap[static_cast<std::size_t>(f[2])]);
  return out;
}

}  // namespace tabletop::shape
