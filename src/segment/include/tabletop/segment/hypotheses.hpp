#pragma once
// Bottom-up object hypotheses of a table-top cloud (thesis ch. 5.1): the points above the support
// plane, clustered by Euclidean distance (PCL's EuclideanClusterExtraction); touching objects fall
// into one cluster, which is the error the entropy features are to detect. And the ground-truth
// kind of a hypothesis by a purity rule.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace tabletop::segment {

/// The elements of `v` at `indices` (a segment's points, colours, labels), in that order.
template <class T>
std::vector<T> gather(const std::vector<T>& v, const std::vector<int>& indices) {
  std::vector<T> out;
  out.reserve(indices.size());
  for (int i : indices) out.push_back(v[static_cast<std::size_t>(i)]);
  return out;
}

struct ClusterParams {
  double tolerance_m = 0.01;  // two points closer than this join one cluster [m]
  int min_points = 100;       // smaller clusters are dropped (noise, fragments)
  int max_points = 1000000;   // larger clusters are dropped
};

/// Throws tabletop::DataError naming the field when a value is invalid.
void validate(const ClusterParams& params);

/// Clusters of the points at `indices` (into `points`, any frame [m]): each a sorted list of
/// indices into `points`; clusters ordered by their smallest index. Non-finite points at the
/// given indices throw tabletop::DataError.
std::vector<std::vector<int>> euclidean_clusters(const std::vector<Eigen::Vector3f>& points,
                                                 const std::vector<int>& indices,
                                                 const ClusterParams& params);

/// Indices of the finite points whose height above the plane n.x + offset = 0 (|n| = 1) lies in
/// (min_height_m, max_height_m].
std::vector<int> points_above_plane(const std::vector<Eigen::Vector3f>& points,
                                    const Eigen::Vector3d& normal, double offset,
                                    double min_height_m, double max_height_m);

/// The purity rule. An object is *in* a hypothesis when it gives at least min_share of the
/// hypothesis's points and at least min_object_points of them. A hypothesis is
///   kIncorrect when two or more objects are in it (a merge);
///   kCorrect when exactly one object is in it and the hypothesis holds at least min_coverage of
///            that object's points in the cloud (one whole object);
///   kFragment otherwise (part of one object, or no object: table or noise) -- neither class,
///            left out of the classifier's data.
struct PurityParams {
  double min_share = 0.05;
  int min_object_points = 30;
  double min_coverage = 0.8;
};
void validate(const PurityParams& params);

enum class HypothesisKind { kCorrect, kIncorrect, kFragment };
const char* kind_name(HypothesisKind kind);  // correct, incorrect, fragment

struct HypothesisTruth {
  HypothesisKind kind = HypothesisKind::kFragment;
  std::vector<int> objects;  // the objects in it, by decreasing share
  int majority = -1;         // the object with most points in it, -1 when none
};

/// The pairs (a < b) of objects whose points come closer than max_distance_m [m]: a merge of the
/// two is the error the protocol's incorrect segments stand for. object_of_point: per point its
/// object, negative for none (left out). Sorted. Throws tabletop::DataError for mismatched sizes
/// or max_distance_m not finite and > 0.
std::vector<std::pair<int, int>> touching_objects(const std::vector<Eigen::Vector3f>& points,
                                                  const std::vector<int>& object_of_point,
                                                  double max_distance_m);

/// Applies the purity rule to a hypothesis (indices into the cloud) given every point's object id
/// (negative = no object: table, background).
HypothesisTruth hypothesis_truth(const std::vector<int>& hypothesis,
                                 const std::vector<int>& object_of_point,
                                 const PurityParams& params);

}  // namespace tabletop::segment
