#pragma once
// Re-segmentation of a labelled point set by iterated graph cuts (GrabCut, Rother et al. 2004,
// on points as the thesis did, ch. 5.3): per label a colour model (a Gaussian mixture fitted by
// OpenCV's cv::ml::EM) and a position model (one 3D Gaussian); the energy
//   E(l) = sum_i [-ln p(c_i | colour_{l_i}) - position_weight ln N(x_i | position_{l_i})]
//        + smoothness * sum_{(i,j) in kNN} exp(-beta |c_i - c_j|^2) [l_i != l_j]
// with beta = 1 / (2 <|c_i - c_j|^2>) over the graph's edges (GrabCut's contrast term) is
// minimised by graph cut (two labels) or alpha-expansion (more), the models are fitted again on
// the new labels, until a round changes at most settled_share of the labels, or max_iterations.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "tabletop/segment/entropy_features.hpp"

namespace tabletop::segment {

struct ResegmentParams {
  int neighbours = 10;           // k of the k-nearest-neighbour graph over the points
  int colour_components = 3;     // Gaussian components per label's colour model
  int max_fit_points = 300;      // at most this many points per label fit its models (strided)
  double smoothness = 2.0;       // weight of the Potts term
  double position_weight = 1.0;  // weight of the position model's -ln likelihood
  int max_iterations = 6;        // model-fit / cut rounds
  int em_iterations = 20;        // at most this many EM steps per colour-mixture fit
  double settled_share = 0.001;  // a round changing at most this share of the labels ends it
  int max_sweeps = 5;            // alpha-expansion sweeps per round (more than two labels)
  std::uint64_t seed = 1;        // seeds cv::theRNG() before every EM fit (k-means start)
};

/// Throws tabletop::DataError naming the field when a value is invalid.
void validate(const ResegmentParams& params);

struct ResegmentResult {
  std::vector<int> labels;     // per point, in [0, labels)
  int iterations = 0;          // rounds run
  bool converged = false;      // the last round changed at most settled_share of the labels
  std::vector<double> energy;  // E after each round's cut
  std::vector<int> changed;    // labels changed in each round
};

/// The undirected k-nearest-neighbour graph of the points (PCL's kd-tree): each point joined to
/// its `neighbours` nearest others; each pair once, as (i, j) with i < j, sorted.
std::vector<std::pair<int, int>> knn_graph(const std::vector<Eigen::Vector3f>& points,
                                           int neighbours);

/// Re-segments the points (any frame [m]) with colours, starting from `initial` labels in
/// [-1, labels): -1 marks a point without a label, which the first round's models do not see
/// (seeds: GrabCut's strokes). Points marked in `fixed` (empty: none) keep their initial label
/// (>= 0) in every round: their cost is 0 for it and 1e9 for the others. A label left without
/// points keeps no model and no point can take it again (its cost is 1e9). Throws
/// tabletop::DataError for mismatched sizes, an initial label out of range, a fixed point without
/// a label, no labelled point, a non-finite point, labels < 1, or invalid params.
ResegmentResult resegment(const std::vector<Eigen::Vector3f>& points,
                          const std::vector<Rgb>& colours, const std::vector<int>& initial,
                          int labels, const ResegmentParams& params,
                          const std::vector<bool>& fixed = {});

}  // namespace tabletop::segment
