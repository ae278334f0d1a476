#include "tabletop/grasp/repeatability.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace tabletop::grasp {

std::vector<GraspLabel> grasp_labels(const Mask& grasp) {
  std::vector<GraspLabel> out;
  std::vector<char> seen(grasp.data.size(), 0);
  for (int y0 = 0; y0 < grasp.height; ++y0)
    for (int x0 = 0; x0 < grasp.width; ++x0) {
      const std::size_t i0 = static_cast<std::size_t>(y0) * grasp.width + x0;
      if (!grasp.data[i0] || seen[i0]) continue;
      GraspLabel l;
      std::vector<std::pair<int, int>> stack{{x0, y0}};
      seen[i0] = 1;
      while (!stack.empty()) {
        const auto [x, y] = stack.back();
        stack.pop_back();
        l.pixels.emplace_back(x, y);
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int u = x + dx, v = y + dy;
            if (u < 0 || v < 0 || u >= grasp.width || v >= grasp.height) continue;
            const std::size_t j = static_cast<std::size_t>(v) * grasp.width + u;
            if (grasp.data[j] && !seen[j]) seen[j] = 1, stack.emplace_back(u, v);
          }
      }
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (const auto& q : l.pixels) mean += q;
      mean /= static_cast<double>(l.pixels.size());
      Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
      for (const auto& q : l.pixels) cov += (q - mean) * (q - mean).transpose();
      cov /= static_cast<double>(l.pixels.size());
      const double lmax =
          0.5 *
          (cov.trace() + std::sqrt(std::pow(cov(0, 0) - cov(1, 1), 2) + 4 * cov(0, 1) * cov(0, 1)));
      l.major_px = std::max(1.0, 4 * std::sqrt(lmax));
      out.push_back(std::move(l));
    }
  return out;
}

// The repeatability term of one point: exp(-d^2 / 2) with d its distance to the nearest label's
// border over twice that label's major axis (0 inside a label); 0 beyond 3 (3 sigma) or
// without labels.
double repeat_term(const Eigen::Vector2d& q, const Mask& grasp,
                   const std::vector<GraspLabel>& labels) {
  const int x = static_cast<int>(q.x()), y = static_cast<int>(q.y());
  if (x >= 0 && y >= 0 && x < grasp.width && y < grasp.height && grasp.at(x, y)) return 1.0;
  double d = INFINITY;
  for (const auto& l : labels) {
    double best = INFINITY;
    for (const auto& pxl : l.pixels) best = std::min(best, (pxl - q).squaredNorm());
    d = std::min(d, std::sqrt(best) / (2 * l.major_px));
  }
  return d > 3 ? 0.0 : std::exp(-d * d / 2);
}

// The `count` best local maxima (8-neighbourhood, ties to the earlier patch) of a patch map;
// unscored patches are NaN. Returns patch indices, best first.
std::vector<std::size_t> best_maxima(const std::vector<double>& map, int cols, int rows,
                                     std::size_t count) {
  std::vector<std::size_t> maxima;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * cols + c;
      if (std::isnan(map[i])) continue;
      bool is_max = true;
      for (int dr = -1; dr <= 1 && is_max; ++dr)
        for (int dc = -1; dc <= 1 && is_max; ++dc) {
          if (!dr && !dc) continue;
          const int rr = r + dr, cc = c + dc;
          if (rr < 0 || cc < 0 || rr >= rows || cc >= cols) continue;
          const std::size_t j = static_cast<std::size_t>(rr) * cols + cc;
          if (std::isnan(map[j])) continue;
          if (map[j] > map[i] || (map[j] == map[i] && j < i)) is_max = false;
        }
      if (is_max) maxima.push_back(i);
    }
  std::stable_sort(maxima.begin(), maxima.end(),
                   [&](std::size_t a, std::size_t b) { return map[a] > map[b]; });
  if (maxima.size() > count) maxima.resize(count);
  return maxima;
}

}  // namespace tabletop::grasp
