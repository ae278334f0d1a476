#include "tabletop/synth/scene2d.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tabletop::synth {

bool Shape2D::contains(double x, double y) const {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  const double u = c * (x - cx) + s * (y - cy);
  const double v = -s * (x - cx) + c * (y - cy);
  if (kind == ShapeKind::kRectangle) return std::fabs(u) <= a && std::fabs(v) <= b;
  return (u * u) / (a * a) + (v * v) / (b * b) <= 1.0;
}

Scene2D generate_scene2d(const Scene2DParams& p, Rng& rng) {
  if (p.cols <= 0 || p.rows <= 0)
    throw std::invalid_argument("generate_scene2d: grid size must be positive");
  if (p.objects < 0 || !(p.min_size_cells > 0) || p.min_size_cells > p.max_size_cells ||
      !(p.max_aspect >= 1))
    throw std::invalid_argument(
        "generate_scene2d: need objects >= 0, 0 < min_size <= max_size, "
        "max_aspect >= 1");
  Scene2D scene;
  scene.cols = p.cols;
  scene.rows = p.rows;
  for (int k = 0; k < p.objects; ++k) {
    Shape2D s;
    s.kind = static_cast<ShapeKind>(rng.uniform_index(3));
    s.a = rng.uniform(p.min_size_cells, p.max_size_cells);
    const double aspect = s.kind == ShapeKind::kCircle ? 1.0 : rng.uniform(1.0, p.max_aspect);
    s.b = s.a / aspect;
    s.angle_rad = rng.uniform(0.0, M_PI);
    s.cx = rng.uniform(0.0, p.cols - 1.0);
    s.cy = rng.uniform(0.0, p.rows - 1.0);
    scene.shapes.push_back(s);
  }
  scene.occupied.assign(static_cast<std::size_t>(p.cols) * p.rows, 0);
  for (int v = 0; v < p.rows; ++v)
    for (int w = 0; w < p.cols; ++w)
      for (const auto& s : scene.shapes)
        if (s.contains(w, v)) {
          scene.occupied[static_cast<std::size_t>(v) * p.cols + w] = 1;
          break;
        }
  return scene;
}

maps::BeamScan simulate_scan(const Scene2D& scene, const maps::CameraPose2D& pose,
                             const maps::BeamSensorParams& params, Rng& rng, double step_cells) {
  maps::BeamScan scan;
  scan.pose = pose;
  scan.beam_angles_rad = maps::beam_angles(params);
  for (double angle : scan.beam_angles_rad) {
    const double dir = pose.heading_rad + angle;
    const double dx = std::cos(dir), dy = std::sin(dir);
    double range = params.max_range_cells;
    bool hit = false;
    for (double t = 0; t <= params.max_range_cells; t += step_cells) {
      const long w = std::lround(pose.position.x() + t * dx);
      const long v = std::lround(pose.position.y() + t * dy);
      if (w < 0 || v < 0 || w >= scene.cols || v >= scene.rows) continue;
      if (scene.occupied[static_cast<std::size_t>(v) * scene.cols + w]) {
        range = t;
        hit = true;
        break;
      }
    }
    // A hit's range gets Gaussian noise (a range cannot be negative); a miss reads the maximum.
    scan.ranges_cells.push_back(
        hit ? std::max(0.0, range + rng.normal(0.0, params.range_noise_cells)) : range);
    scan.hit.push_back(hit ? 1 : 0);
  }
  return scan;
}

}  // namespace tabletop::synth
