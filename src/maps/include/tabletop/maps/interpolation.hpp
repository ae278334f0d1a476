#pragma once
// Baseline predictors of a height map from scattered observations (study 3, thesis ch. 4.2):
// nearest-neighbour and natural-neighbour (Sibson 1981) interpolation and the trivial model (the
// data mean everywhere). Data sites are (x, y) with values z; predictions are made at query
// points. Natural-neighbour interpolation is defined only inside the convex hull of the sites,
// so every result carries a mask of the predicted queries and its coverage.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace tabletop::maps {

struct Interpolated {
  std::vector<double> value;            // one per query; NaN where not predicted
  std::vector<std::uint8_t> predicted;  // 1 where the method gave a value, else 0
  double coverage = 0;                  // predicted / queries; NaN when there are no queries
};

// Common contract: `points` is n x 2 (x, y), `values` has n entries, `queries` is q x 2, all in
// the same units. Sites with a non-finite coordinate or value are ignored; queries with a
// non-finite coordinate are not predicted. Wrong shapes throw std::invalid_argument.

/// Exact nearest site (Euclidean) by grid bucketing (about one site per cell, rings searched
/// outwards until no closer site can exist); ties go to the lowest site index. Every finite
/// query is predicted when at least one site is valid.
Interpolated interpolate_nearest(const Eigen::MatrixXd& points, const Eigen::VectorXd& values,
                                 const Eigen::MatrixXd& queries);

/// Sibson's natural-neighbour interpolation on the Delaunay triangulation of the sites (CGAL):
/// z(q) = sum_i lambda_i(q) z_i with the natural-neighbour coordinates lambda_i. Reproduces
/// linear functions exactly. Queries inside the convex hull or on its boundary are predicted;
/// queries outside are not. Coincident sites are merged and take the mean of their values.
/// Fewer than three non-collinear sites (no 2D hull): nothing is predicted.
Interpolated interpolate_natural_neighbor(const Eigen::MatrixXd& points,
                                          const Eigen::VectorXd& values,
                                          const Eigen::MatrixXd& queries);

/// The trivial model: the mean of the valid site values at every query (its position, finite or
/// not, is not used). Nothing is predicted when no site is valid.
Interpolated interpolate_trivial(const Eigen::MatrixXd& points, const Eigen::VectorXd& values,
                                 const Eigen::MatrixXd& queries);

}  // namespace tabletop::maps
