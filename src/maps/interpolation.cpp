#include "tabletop/maps/interpolation.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/function_objects.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/interpolation_functions.h>
#include <CGAL/natural_neighbor_coordinates_2.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace tabletop::maps {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The sites that take part: finite coordinates and value.
struct Sites {
  std::vector<double> x, y, z;
  std::size_t size() const { return z.size(); }
};

Sites valid_sites(const Eigen::MatrixXd& points, const Eigen::VectorXd& values,
                  const Eigen::MatrixXd& queries, const char* who) {
  if (points.cols() != 2)
    throw std::invalid_argument(std::string(who) + ": points must have 2 columns (x, y), got " +
                                std::to_string(points.cols()));
  if (values.size() != points.rows())
    throw std::invalid_argument(std::string(who) + ": values has " + std::to_string(values.size()) +
                                " entries, points has " + std::to_string(points.rows()) + " rows");
  if (queries.cols() != 2)
    throw std::invalid_argument(std::string(who) + ": queries must have 2 columns (x, y), got " +
                                std::to_string(queries.cols()));
  Sites s;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if (!std::isfinite(points(i, 0)) || !std::isfinite(points(i, 1)) || !std::isfinite(values(i)))
      continue;
    s.x.push_back(points(i, 0));
    s.y.push_back(points(i, 1));
    s.z.push_back(values(i));
  }
  return s;
}

Interpolated unpredicted(Eigen::Index queries) {
  Interpolated r;
  r.value.assign(static_cast<std::size_t>(queries), kNaN);
  r.predicted.assign(static_cast<std::size_t>(queries), 0);
  return r;
}

void set_coverage(Interpolated& r) {
  if (r.predicted.empty()) {
    r.coverage = kNaN;
    return;
  }
  const auto n = std::count(r.predicted.begin(), r.predicted.end(), std::uint8_t{1});
  r.coverage = static_cast<double>(n) / static_cast<double>(r.predicted.size());
}

bool finite_query(const Eigen::MatrixXd& q, Eigen::Index i) {
  return std::isfinite(q(i, 0)) && std::isfinite(q(i, 1));
}

// Sites bucketed in square cells (about one site per cell) for exact nearest-site queries.
class NearestGrid {
 public:
  explicit NearestGrid(const Sites& s) : s_(s) {
    const auto [xmin, xmax] = std::minmax_element(s.x.begin(), s.x.end());
    const auto [ymin, ymax] = std::minmax_element(s.y.begin(), s.y.end());
    x0_ = *xmin;
    y0_ = *ymin;
    const double ex = *xmax - x0_, ey = *ymax - y0_;
    const double n = static_cast<double>(s.size());
    // At least max(extent) / n, so a degenerate (collinear) set still gets O(n) cells.
    cell_ = std::max(std::sqrt(ex * ey / n), std::max(ex, ey) / n);
    if (!(cell_ > 0) || !std::isfinite(cell_)) cell_ = 1.0;
    nx_ = static_cast<std::int64_t>(std::floor(ex / cell_)) + 1;
    ny_ = static_cast<std::int64_t>(std::floor(ey / cell_)) + 1;
    // Counting sort of the sites by cell (CSR layout).
    std::vector<std::int64_t> cell_of(s.size());
    start_.assign(static_cast<std::size_t>(nx_ * ny_ + 1), 0);
    for (std::size_t k = 0; k < s.size(); ++k) {
      const std::int64_t i = std::min(nx_ - 1, static_cast<std::int64_t>((s.x[k] - x0_) / cell_));
      const std::int64_t j = std::min(ny_ - 1, static_cast<std::int64_t>((s.y[k] - y0_) / cell_));
      cell_of[k] = j * nx_ + i;
      ++start_[static_cast<std::size_t>(cell_of[k] + 1)];
    }
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    items_.resize(s.size());
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t k = 0; k < s.size(); ++k)
      items_[fill[static_cast<std::size_t>(cell_of[k])]++] = k;
  }

  // Index of the nearest site to (qx, qy) (finite); ties go to the lowest index.
  std::size_t nearest(double qx, double qy) const {
    // Cell coordinates of the query, possibly outside the grid. Beyond +-2^40 cells they are
    // clamped, and the ring bound is then not used (every cell is searched).
    constexpr double kLimit = 1099511627776.0;
    const double fi = std::floor((qx - x0_) / cell_), fj = std::floor((qy - y0_) / cell_);
    const bool exact = std::fabs(fi) < kLimit && std::fabs(fj) < kLimit;
    const auto ci = static_cast<std::int64_t>(std::clamp(fi, -kLimit, kLimit));
    const auto cj = static_cast<std::int64_t>(std::clamp(fj, -kLimit, kLimit));
    // Chebyshev ring distances (in cells) to the nearest and the farthest cell of the grid.
    const std::int64_t r_first =
        std::max<std::int64_t>({0, -ci, ci - (nx_ - 1), -cj, cj - (ny_ - 1)});
    const std::int64_t r_last = std::max({ci, nx_ - 1 - ci, cj, ny_ - 1 - cj});
    double best_d2 = std::numeric_limits<double>::infinity();
    std::size_t best = s_.size();
    auto visit = [&](std::int64_t i, std::int64_t j) {
      if (i < 0 || i >= nx_ || j < 0 || j >= ny_) return;
      const auto c = static_cast<std::size_t>(j * nx_ + i);
      for (std::size_t p = start_[c]; p < start_[c + 1]; ++p) {
        const std::size_t k = items_[p];
        const double dx = s_.x[k] - qx, dy = s_.y[k] - qy;
        const double d2 = dx * dx + dy * dy;
        if (d2 < best_d2 || (d2 == best_d2 && k < best)) {
          best_d2 = d2;
          best = k;
        }
      }
    };
    for (std::int64_t r = r_first; r <= r_last; ++r) {
      if (r == 0) {
        visit(ci, cj);
      } else {
        const std::int64_t i_lo = std::max<std::int64_t>(ci - r, 0);
        const std::int64_t i_hi = std::min<std::int64_t>(ci + r, nx_ - 1);
        for (std::int64_t i = i_lo; i <= i_hi; ++i) {
          if (i == ci - r || i == ci + r) {
            const std::int64_t j_lo = std::max<std::int64_t>(cj - r, 0);
            const std::int64_t j_hi = std::min<std::int64_t>(cj + r, ny_ - 1);
            for (std::int64_t j = j_lo; j <= j_hi; ++j) visit(i, j);
          } else {
            visit(i, cj - r);
            visit(i, cj + r);
          }
        }
      }
      // Every unvisited site lies in ring r + 1 or beyond, at a distance >= r * cell.
      const double bound = static_cast<double>(r) * cell_;
      if (exact && best < s_.size() && best_d2 < bound * bound) break;
    }
    return best;
  }

 private:
  const Sites& s_;
  double x0_ = 0, y0_ = 0, cell_ = 1;
  std::int64_t nx_ = 1, ny_ = 1;
  std::vector<std::size_t> start_;  // sites of cell c: items_[start_[c] .. start_[c + 1])
  std::vector<std::size_t> items_;
};

using GeomKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = GeomKernel::Point_2;
// Each vertex holds the index of its merged site value.
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, GeomKernel>;
using FaceBase = CGAL::Triangulation_face_base_2<GeomKernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<GeomKernel, Tds>;
using Coordinate = std::pair<Delaunay::Vertex_handle, GeomKernel::FT>;

// Value functor of CGAL::linear_interpolation: the merged value of a vertex.
struct VertexValue {
  using result_type = std::pair<double, bool>;
  const std::vector<double>* values;
  result_type operator()(const Delaunay::Vertex_handle& v) const {
    return {(*values)[v->info()], true};
  }
};

}  // namespace

Interpolated interpolate_nearest(const Eigen::MatrixXd& points, const Eigen::VectorXd& values,
                                 const Eigen::MatrixXd& queries) {
  const Sites s = valid_sites(points, values, queries, "interpolate_nearest");
  Interpolated r = unpredicted(queries.rows());
  if (s.size() > 0) {
    const NearestGrid grid(s);
    for (Eigen::Index q = 0; q < queries.rows(); ++q) {
      if (!finite_query(queries, q)) continue;
      r.value[static_cast<std::size_t>(q)] = s.z[grid.nearest(queries(q, 0), queries(q, 1))];
      r.predicted[static_cast<std::size_t>(q)] = 1;
    }
  }
  set_coverage(r);
  return r;
}

Interpolated interpolate_natural_neighbor(const Eigen::MatrixXd& points,
                                          const Eigen::VectorXd& values,
                                          const Eigen::MatrixXd& queries) {
  const Sites s = valid_sites(points, values, queries, "interpolate_natural_neighbor");
  Interpolated r = unpredicted(queries.rows());
  // Insertion in Hilbert order (deterministic: CGAL seeds its shuffle with a fixed rand48).
  std::vector<Point> pts;
  pts.reserve(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) pts.emplace_back(s.x[k], s.y[k]);
  std::vector<std::size_t> order(s.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  using SortTraits =
      CGAL::Spatial_sort_traits_adapter_2<GeomKernel,
                                          CGAL::Pointer_property_map<Point>::const_type>;
  if (!pts.empty())
    CGAL::hilbert_sort(order.begin(), order.end(),
                       SortTraits(CGAL::make_property_map(std::as_const(pts))));

  Delaunay dt;
  std::vector<double> sum;  // per merged site
  std::vector<int> count;
  Delaunay::Face_handle hint;
  for (std::size_t k : order) {
    const std::size_t before = dt.number_of_vertices();
    const Delaunay::Vertex_handle v = dt.insert(pts[k], hint);
    hint = v->face();
    if (dt.number_of_vertices() > before) {
      v->info() = sum.size();
      sum.push_back(s.z[k]);
      count.push_back(1);
    } else {  // coincident with an earlier site
      sum[v->info()] += s.z[k];
      ++count[v->info()];
    }
  }
  std::vector<double> merged(sum.size());
  for (std::size_t m = 0; m < sum.size(); ++m) merged[m] = sum[m] / count[m];

  if (dt.dimension() == 2) {
    std::vector<Coordinate> coords;
    Delaunay::Face_handle start;
    for (Eigen::Index q = 0; q < queries.rows(); ++q) {
      if (!finite_query(queries, q)) continue;
      const Point p(queries(q, 0), queries(q, 1));
      Delaunay::Locate_type lt;
      int li = 0;
      start = dt.locate(p, lt, li, start);
      if (lt == Delaunay::OUTSIDE_CONVEX_HULL || lt == Delaunay::OUTSIDE_AFFINE_HULL) continue;
      coords.clear();
      const auto result = CGAL::natural_neighbor_coordinates_2(dt, p, std::back_inserter(coords),
                                                               CGAL::Identity<Coordinate>(), start);
      if (!result.third || coords.empty() || !(result.second > 0)) continue;
      r.value[static_cast<std::size_t>(q)] = CGAL::linear_interpolation(
          coords.begin(), coords.end(), result.second, VertexValue{&merged});
      r.predicted[static_cast<std::size_t>(q)] = 1;
    }
  }
  set_coverage(r);
  return r;
}

Interpolated interpolate_trivial(const Eigen::MatrixXd& points, const Eigen::VectorXd& values,
                                 const Eigen::MatrixXd& queries) {
  const Sites s = valid_sites(points, values, queries, "interpolate_trivial");
  Interpolated r = unpredicted(queries.rows());
  if (s.size() > 0) {
    const double mean =
        std::accumulate(s.z.begin(), s.z.end(), 0.0) / static_cast<double>(s.size());
    std::fill(r.value.begin(), r.value.end(), mean);
    std::fill(r.predicted.begin(), r.predicted.end(), std::uint8_t{1});
  }
  set_coverage(r);
  return r;
}

}  // namespace tabletop::maps
