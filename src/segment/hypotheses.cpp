#include "tabletop/segment/hypotheses.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include "tabletop/core/error.hpp"

namespace tabletop::segment {
namespace {

[[noreturn]] void fail(const std::string& what, const std::string& field, double value,
                       const std::string& rule) {
  std::ostringstream os;
  os << what << ": " << field << " = " << value << " " << rule;
  throw DataError(os.str());
}

}  // namespace

void validate(const ClusterParams& p) {
  if (!(std::isfinite(p.tolerance_m) && p.tolerance_m > 0)) {
    fail("cluster params", "tolerance_m", p.tolerance_m, "must be finite and > 0");
  }
  if (p.min_points < 1) fail("cluster params", "min_points", p.min_points, "must be >= 1");
  if (p.max_points < p.min_points) {
    fail("cluster params", "max_points", p.max_points, "must be >= min_points");
  }
}

void validate(const PurityParams& p) {
  if (!(p.min_share > 0 && p.min_share <= 0.5)) {
    fail("purity params", "min_share", p.min_share, "must be in (0, 0.5]");
  }
  if (p.min_object_points < 1) {
    fail("purity params", "min_object_points", p.min_object_points, "must be >= 1");
  }
  if (!(p.min_coverage > 0 && p.min_coverage <= 1)) {
    fail("purity params", "min_coverage", p.min_coverage, "must be in (0, 1]");
  }
}

std::vector<std::vector<int>> euclidean_clusters(const std::vector<Eigen::Vector3f>& points,
                                                 const std::vector<int>& indices,
                                                 const ClusterParams& params) {
  validate(params);
  std::vector<std::vector<int>> out;
  if (indices.empty()) return out;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(indices.size());
  for (int i : indices) {
    if (i < 0 || i >= static_cast<int>(points.size())) {
      throw DataError("euclidean clusters: index " + std::to_string(i) + " is out of range");
    }
    const Eigen::Vector3f& p = points[i];
    if (!p.allFinite()) {
      throw DataError("euclidean clusters: point " + std::to_string(i) + " is not finite");
    }
    cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(cloud);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
  extraction.setClusterTolerance(params.tolerance_m);
  extraction.setMinClusterSize(params.min_points);
  extraction.setMaxClusterSize(params.max_points);
  extraction.setSearchMethod(tree);
  extraction.setInputCloud(cloud);
  std::vector<pcl::PointIndices> found;
  extraction.extract(found);
  for (const pcl::PointIndices& c : found) {
    std::vector<int> members;
    members.reserve(c.indices.size());
    for (int k : c.indices) members.push_back(indices[k]);
    std::sort(members.begin(), members.end());
    out.push_back(std::move(members));
  }
  std::sort(out.begin(), out.end(),
            [](const std::vector<int>& a, const std::vector<int>& b) { return a[0] < b[0]; });
  return out;
}

std::vector<int> points_above_plane(const std::vector<Eigen::Vector3f>& points,
                                    const Eigen::Vector3d& normal, double offset,
                                    double min_height_m, double max_height_m) {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (!points[i].allFinite()) continue;
    const double h = normal.dot(points[i].cast<double>()) + offset;
    if (h > min_height_m && h <= max_height_m) out.push_back(i);
  }
  return out;
}

std::vector<std::pair<int, int>> touching_objects(const std::vector<Eigen::Vector3f>& points,
                                                  const std::vector<int>& object_of_point,
                                                  double max_distance_m) {
  if (points.size() != object_of_point.size()) {
    throw DataError("touching objects: " + std::to_string(points.size()) + " points but " +
                    std::to_string(object_of_point.size()) + " object ids");
  }
  if (!(std::isfinite(max_distance_m) && max_distance_m > 0)) {
    throw DataError("touching objects: max_distance_m = " + std::to_string(max_distance_m) +
                    " must be finite and > 0");
  }
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<int> owner;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (object_of_point[i] < 0 || !points[i].allFinite()) continue;
    cloud->push_back(pcl::PointXYZ(points[i].x(), points[i].y(), points[i].z()));
    owner.push_back(object_of_point[i]);
  }
  std::set<std::pair<int, int>> pairs;
  if (cloud->empty()) return {};
  pcl::search::KdTree<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  std::vector<int> idx;
  std::vector<float> dist;
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    tree.radiusSearch((*cloud)[i], max_distance_m, idx, dist);
    for (int j : idx) {
      if (owner[j] != owner[i])
        pairs.insert({std::min(owner[i], owner[j]), std::max(owner[i], owner[j])});
    }
  }
  return {pairs.begin(), pairs.end()};
}

const char* kind_name(HypothesisKind kind) {
  switch (kind) {
    case HypothesisKind::kCorrect:
      return "correct";
    case HypothesisKind::kIncorrect:
      return "incorrect";
    case HypothesisKind::kFragment:
      return "fragment";
  }
  return "?";
}

HypothesisTruth hypothesis_truth(const std::vector<int>& hypothesis,
                                 const std::vector<int>& object_of_point,
                                 const PurityParams& params) {
  validate(params);
  std::map<int, int> in_hypothesis;
  for (int i : hypothesis) {
    if (i < 0 || i >= static_cast<int>(object_of_point.size())) {
      throw DataError("hypothesis truth: point " + std::to_string(i) + " is out of range");
    }
    if (object_of_point[i] >= 0) ++in_hypothesis[object_of_point[i]];
  }
  std::vector<std::pair<int, int>> by_count;  // (count, object)
  for (const auto& [object, count] : in_hypothesis) by_count.emplace_back(count, object);
  std::sort(by_count.begin(), by_count.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  HypothesisTruth out;
  if (!by_count.empty()) out.majority = by_count[0].second;
  const double n = static_cast<double>(hypothesis.size());
  for (const auto& [count, object] : by_count) {
    if (count >= params.min_object_points && count >= params.min_share * n) {
      out.objects.push_back(object);
    }
  }
  if (out.objects.size() >= 2) {
    out.kind = HypothesisKind::kIncorrect;
  } else if (out.objects.size() == 1) {
    const int object = out.objects[0];
    const long total = std::count(object_of_point.begin(), object_of_point.end(), object);
    const double coverage = static_cast<double>(in_hypothesis[object]) / static_cast<double>(total);
    out.kind =
        coverage >= params.min_coverage ? HypothesisKind::kCorrect : HypothesisKind::kFragment;
  }
  return out;
}

}  // namespace tabletop::segment
