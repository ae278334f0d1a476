// The PCL half of surface.hpp: outlier removal, normals and Poisson reconstruction.
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/poisson.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tabletop/shape/surface.hpp"

namespace tabletop::shape {
namespace {

void check_points(const char* fn, const std::vector<Eigen::Vector3d>& points) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw std::invalid_argument(std::string(fn) + ": point " + std::to_string(i) +
                                  " is not finite");
}

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const std::vector<Eigen::Vector3d>& points) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(points.size());
  for (const auto& p : points)
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                   static_cast<float>(p.z())));
  return cloud;
}

}  // namespace

std::vector<std::size_t> remove_outliers(const std::vector<Eigen::Vector3d>& points, int k,
                                         double std_mul) {
  if (k < 1) throw std::invalid_argument("remove_outliers: k = " + std::to_string(k) + " (< 1)");
  if (!std::isfinite(std_mul))
    throw std::invalid_argument("remove_outliers: std_mul is not finite");
  check_points("remove_outliers", points);
  std::vector<std::size_t> kept;
  if (points.size() <= static_cast<std::size_t>(k)) {
    for (std::size_t i = 0; i < points.size(); ++i) kept.push_back(i);
    return kept;
  }
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
  sor.setInputCloud(to_pcl(points));
  sor.setMeanK(k);
  sor.setStddevMulThresh(std_mul);
  pcl::Indices idx;
  sor.filter(idx);
  for (const auto i : idx) kept.push_back(static_cast<std::size_t>(i));
  return kept;
}

std::vector<Eigen::Vector3d> estimate_normals(const std::vector<Eigen::Vector3d>& points, int k,
                                              const Eigen::Vector3d& viewpoint) {
  if (k < 3) throw std::invalid_argument("estimate_normals: k = " + std::to_string(k) + " (< 3)");
  check_points("estimate_normals", points);
  std::vector<Eigen::Vector3d> normals(points.size(), Eigen::Vector3d::Constant(NAN));
  if (points.size() < 3) return normals;
  // PCL's NormalEstimation is this plane fit, but it cannot tell a collinear neighbourhood (an
  // arbitrary normal) from a planar one, so the fit is done here on PCL's k-d tree neighbours.
  const auto cloud = to_pcl(points);
  pcl::search::KdTree<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  const int kk = std::min<int>(k, static_cast<int>(points.size()));
  pcl::Indices idx;
  std::vector<float> d2;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (tree.nearestKSearch((*cloud)[i], kk, idx, d2) < 3) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto j : idx) mean += points[static_cast<std::size_t>(j)];
    mean /= static_cast<double>(idx.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto j : idx) {
      const Eigen::Vector3d d = points[static_cast<std::size_t>(j)] - mean;
      cov += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const Eigen::Vector3d& lambda = eig.eigenvalues();  // ascending
    // A plane needs two directions of spread: collinear (or coincident) neighbours have none.
    if (!(lambda(1) > 1e-10 * lambda(2))) continue;
    Eigen::Vector3d n = eig.eigenvectors().col(0);
    if (n.dot(viewpoint - points[i]) < 0) n = -n;
    normals[i] = n.normalized();
  }
  return normals;
}

TriangleMesh poisson_mesh(const std::vector<Eigen::Vector3d>& points,
                          const std::vector<Eigen::Vector3d>& normals,
                          const std::vector<double>& confidence, const PoissonParams& params) {
  if (normals.size() != points.size())
    throw std::invalid_argument("poisson_mesh: " + std::to_string(normals.size()) +
                                " normals for " + std::to_string(points.size()) + " points");
  if (!confidence.empty() && confidence.size() != points.size())
    throw std::invalid_argument("poisson_mesh: " + std::to_string(confidence.size()) +
                                " confidences for " + std::to_string(points.size()) + " points");
  if (params.depth < 1 || params.depth > 12)
    throw std::invalid_argument("poisson_mesh: depth = " + std::to_string(params.depth) +
                                " (must be in [1, 12])");
  // PCL 1.13's Poisson (its 3rdparty/poisson4 copy of Kazhdan's code) runs at B-spline degree 2
  // only: at 1 it crashes (SIGSEGV), at 3 to 5 its up-sampling throws, at any other degree it
  // logs an error and gives no mesh.
  if (params.degree != 2)
    throw std::invalid_argument("poisson_mesh: degree = " + std::to_string(params.degree) +
                                " (PCL's Poisson supports only degree 2)");
  // PCL takes any float and answers nonsense with an empty mesh (a scale or samples per node of
  // 0 or NaN) or a mesh all the same (a negative scale), or reads a negative or NaN point
  // weight as 0.
  const auto check_at_least = [](float v, int minimum, const char* name) {
    if (!std::isfinite(v) || !(v >= static_cast<float>(minimum)))
      throw std::invalid_argument(std::string("poisson_mesh: ") + name + " = " + std::to_string(v) +
                                  " (must be finite and >= " + std::to_string(minimum) + ")");
  };
  check_at_least(params.samples_per_node, 1, "samples_per_node");
  check_at_least(params.point_weight, 0, "point_weight");
  check_at_least(params.scale, 1, "scale");
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double c = confidence.empty() ? 1.0 : confidence[i];
    if (!(c >= 0 && c <= 1))
      throw std::invalid_argument("poisson_mesh: confidence " + std::to_string(i) + " = " +
                                  std::to_string(c) + " (must be in [0, 1])");
    if (c == 0 || !points[i].allFinite() || !normals[i].allFinite() || !(normals[i].norm() > 0))
      continue;
    const Eigen::Vector3d n = c * normals[i].normalized();
    pcl::PointNormal p;
    p.x = static_cast<float>(points[i].x());
    p.y = static_cast<float>(points[i].y());
    p.z = static_cast<float>(points[i].z());
    p.normal_x = static_cast<float>(n.x());
    p.normal_y = static_cast<float>(n.y());
    p.normal_z = static_cast<float>(n.z());
    cloud->push_back(p);
  }
  TriangleMesh mesh;
  if (cloud->size() < kMinPoissonPoints) return mesh;
  pcl::Poisson<pcl::PointNormal> poisson;
  poisson.setThreads(1);
  poisson.setDepth(params.depth);
  poisson.setSamplesPerNode(params.samples_per_node);
  poisson.setPointWeight(params.point_weight);
  poisson.setScale(params.scale);
  poisson.setDegree(params.degree);
  poisson.setConfidence(!confidence.empty());
  poisson.setManifold(true);
  poisson.setOutputPolygons(false);
  poisson.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointNormal> vertices;
  std::vector<pcl::Vertices> polygons;
  poisson.reconstruct(vertices, polygons);
  mesh.vertices.reserve(vertices.size());
  for (const auto& v : vertices) mesh.vertices.emplace_back(v.x, v.y, v.z);
  for (const auto& poly : polygons) {
    // Triangles only (output_polygons off); fan anything larger to be safe.
    for (std::size_t k = 2; k < poly.vertices.size(); ++k)
      mesh.faces.emplace_back(static_cast<int>(poly.vertices[0]),
                              static_cast<int>(poly.vertices[k - 1]),
                              static_cast<int>(poly.vertices[k]));
  }
  return mesh;
}

}  // namespace tabletop::shape
