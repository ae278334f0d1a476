#include "tabletop/core/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

namespace tabletop {

void check_mesh(const TriangleMesh& mesh, const std::string& who) {
  const int n = static_cast<int>(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (!mesh.vertices[v].allFinite())
      throw std::invalid_argument(who + ": vertex " + std::to_string(v) +
                                  " has a non-finite coordinate");
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.faces[f][k];
      if (i < 0 || i >= n)
        throw std::invalid_argument(who + ": face " + std::to_string(f) + " has vertex index " +
                                    std::to_string(i) + ", outside [0, " + std::to_string(n) + ")");
    }
}

double face_area(const TriangleMesh& mesh, std::size_t f) {
  const Eigen::Vector3i& t = mesh.faces[f];
  const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
  const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
  const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
  return 0.5 * (b - a).cross(c - a).norm();
}

double surface_area(const TriangleMesh& mesh) {
  double area = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) area += face_area(mesh, f);
  return area;
}

double signed_volume(const TriangleMesh& mesh) {
  double volume = 0;
  for (const Eigen::Vector3i& t : mesh.faces) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

Eigen::Vector3d surface_centroid(const TriangleMesh& mesh) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double area = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const Eigen::Vector3i& t = mesh.faces[f];
    const double a = face_area(mesh, f);
    sum += a *
           (mesh.vertices[static_cast<std::size_t>(t[0])] +
            mesh.vertices[static_cast<std::size_t>(t[1])] +
            mesh.vertices[static_cast<std::size_t>(t[2])]) /
           3.0;
    area += a;
  }
  if (!(area > 0)) return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  return sum / area;
}

Eigen::AlignedBox3d bounding_box(const std::vector<Eigen::Vector3d>& points) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : points) box.extend(v);
  return box;
}

Eigen::AlignedBox3d bounding_box(const TriangleMesh& mesh) { return bounding_box(mesh.vertices); }

std::size_t boundary_or_nonmanifold_edges(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> uses;
  for (const Eigen::Vector3i& t : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  return static_cast<std::size_t>(
      std::count_if(uses.begin(), uses.end(), [](const auto& e) { return e.second != 2; }));
}

TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Isometry3d& pose) {
  TriangleMesh out = mesh;
  for (Eigen::Vector3d& v : out.vertices) v = pose * v;
  return out;
}

TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh out = a;
  const int shift = static_cast<int>(a.vertices.size());
  out.vertices.insert(out.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const Eigen::Vector3i& t : b.faces)
    out.faces.push_back(t + Eigen::Vector3i::Constant(shift));
  return out;
}

}  // namespace tabletop
