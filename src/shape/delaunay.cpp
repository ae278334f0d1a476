// The CGAL half of surface.hpp: the thesis's Delaunay baseline, closed into a watertight mesh.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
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

// The cap of one contour loop: a constrained Delaunay triangulation whose faces carry their
// nesting depth (odd = inside the loop).
using CVb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using CFb =
    CGAL::Constrained_triangulation_face_base_2<K,
                                                CGAL::Triangulation_face_base_with_info_2<int, K>>;
using CTds = CGAL::Triangulation_data_structure_2<CVb, CFb>;
using Cdt =
    CGAL::Constrained_Delaunay_triangulation_2<K, CTds, CGAL::No_constraint_intersection_tag>;

// Faces of the region enclosed by `loop` (vertex indices into pts, in order), oriented against
// the loop's own direction, so that each loop edge a -> b gets a cap edge b -> a.
std::vector<Eigen::Vector3i> cap_loop(const std::vector<int>& loop,
                                      const std::vector<Eigen::Vector3d>& pts) {
  std::vector<Eigen::Vector3i> faces;
  if (loop.size() < 3) return faces;
  double area2 = 0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const auto& p = pts[static_cast<std::size_t>(loop[k])];
    const auto& q = pts[static_cast<std::size_t>(loop[(k + 1) % loop.size()])];
    area2 += p.x() * q.y() - q.x() * p.y();
  }
  if (area2 == 0) return faces;
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> vh;
  for (const int i : loop) {
    const auto& p = pts[static_cast<std::size_t>(i)];
    vh.push_back(cdt.insert(K::Point_2(p.x(), p.y())));
    vh.back()->info() = i;
  }
  try {
    for (std::size_t k = 0; k < vh.size(); ++k)
      if (vh[k] != vh[(k + 1) % vh.size()]) cdt.insert_constraint(vh[k], vh[(k + 1) % vh.size()]);
  } catch (const std::exception&) {
    return faces;  // a self-crossing contour (cannot come from a planar triangulation's rim)
  }
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  // Nesting depth by flood fill from the infinite face, crossing a constraint adds one.
  std::vector<Cdt::Face_handle> frontier{cdt.infinite_face()};
  cdt.infinite_face()->info() = 0;
  for (int depth = 0; !frontier.empty(); ++depth) {
    std::vector<Cdt::Face_handle> next;
    while (!frontier.empty()) {
      const Cdt::Face_handle f = frontier.back();
      frontier.pop_back();
      for (int e = 0; e < 3; ++e) {
        const Cdt::Face_handle n = f->neighbor(e);
        if (n->info() != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(f, e))) {
          n->info() = depth + 1;
          next.push_back(n);
        } else {
          n->info() = depth;
          frontier.push_back(n);
        }
      }
    }
    frontier = std::move(next);
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info() % 2 != 1) continue;
    const int a = f->vertex(0)->info(), b = f->vertex(1)->info(), c = f->vertex(2)->info();
    // CGAL's faces are counter-clockwise; a counter-clockwise loop (the outer contour) needs
    // clockwise cap faces, a clockwise one (a hole's rim) counter-clockwise ones.
    faces.push_back(area2 > 0 ? Eigen::Vector3i(a, c, b) : Eigen::Vector3i(a, b, c));
  }
  return faces;
}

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

  std::map<std::pair<int, int>, int> directed;  // directed edge -> uses
  for (const auto& t : kept)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  // The contour (outer outline and holes' rims): directed edges a -> b whose reverse is unused,
  // with the front on their left.
  std::multimap<int, int> rim;
  for (const auto& [edge, uses] : directed)
    if (!directed.count({edge.second, edge.first})) rim.emplace(edge.first, edge.second);

  const int m = static_cast<int>(sample.size());
  mesh.vertices = sample;
  mesh.faces = kept;
  if (params.back == DelaunayBack::kTable) {
    // Back: the samples projected on the table (index + m), facing down; walls (a, a', b'),
    // (a, b', b) between the contour and its projection face outwards (to the right of a -> b).
    for (const auto& p : sample) mesh.vertices.emplace_back(p.x(), p.y(), 0.0);
    for (const auto& t : kept) mesh.faces.emplace_back(t[0] + m, t[2] + m, t[1] + m);
    for (const auto& [a, b] : rim) {
      mesh.faces.emplace_back(a, a + m, b + m);
      mesh.faces.emplace_back(a, b + m, b);
    }
  } else {
    // Back: each contour loop triangulated again (its own constrained Delaunay triangulation of
    // the loop's vertices), lifted to their heights and facing the other way.
    while (!rim.empty()) {
      std::vector<int> loop;
      auto it = rim.begin();
      const int start = it->first;
      int at = start;
      while (true) {
        it = rim.find(at);
        if (it == rim.end()) break;  // an open chain (cannot happen for a triangulation's rim)
        loop.push_back(at);
        at = it->second;
        rim.erase(it);
        if (at == start) break;
      }
      for (const auto& f : cap_loop(loop, sample)) mesh.faces.push_back(f);
    }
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
