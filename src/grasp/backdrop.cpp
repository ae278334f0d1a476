#include "tabletop/grasp/backdrop.hpp"

#include <array>
#include <stdexcept>
#include <vector>

namespace tabletop::grasp {
namespace {

// 4-connected components of the pixels where `in` holds: a label per pixel (-1 outside) and the
// size of each component.
struct Components {
  std::vector<int> label;
  std::vector<std::size_t> size;
};

Components components(const std::vector<std::uint8_t>& in, int w, int h) {
  Components c;
  c.label.assign(in.size(), -1);
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < in.size(); ++seed) {
    if (!in[seed] || c.label[seed] >= 0) continue;
    const int id = static_cast<int>(c.size.size());
    c.size.push_back(0);
    stack.push_back(seed);
    c.label[seed] = id;
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      ++c.size.back();
      const int x = static_cast<int>(k % static_cast<std::size_t>(w));
      const int y = static_cast<int>(k / static_cast<std::size_t>(w));
      const std::array<std::array<int, 2>, 4> nb{{{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}}};
      for (const auto& [nx, ny] : nb) {
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const std::size_t n = static_cast<std::size_t>(ny) * static_cast<std::size_t>(w) +
                              static_cast<std::size_t>(nx);
        if (in[n] && c.label[n] < 0) {
          c.label[n] = id;
          stack.push_back(n);
        }
      }
    }
  }
  return c;
}

int largest(const Components& c) {
  int best = -1;
  for (std::size_t k = 0; k < c.size.size(); ++k)
    if (best < 0 || c.size[k] > c.size[static_cast<std::size_t>(best)]) best = static_cast<int>(k);
  return best;
}

}  // namespace

int otsu_threshold(const std::vector<std::size_t>& hist) {
  if (hist.size() != 256) throw std::invalid_argument("otsu_threshold: 256 bins expected");
  double total = 0, sum = 0;
  for (int v = 0; v < 256; ++v) {
    total += static_cast<double>(hist[static_cast<std::size_t>(v)]);
    sum += v * static_cast<double>(hist[static_cast<std::size_t>(v)]);
  }
  double w0 = 0, sum0 = 0, best = -1;
  int t_best = 0;
  for (int t = 0; t < 255; ++t) {
    w0 += static_cast<double>(hist[static_cast<std::size_t>(t)]);
    sum0 += t * static_cast<double>(hist[static_cast<std::size_t>(t)]);
    const double w1 = total - w0;
    if (w0 == 0 || w1 == 0) continue;
    const double m0 = sum0 / w0, m1 = (sum - sum0) / w1;
    const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
    if (between > best) {
      best = between;
      t_best = t;
    }
  }
  return t_best;
}

Mask object_on_backdrop(const RgbImage& image) {
  check_image(image, "object_on_backdrop");
  const int w = image.width, h = image.height;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  std::vector<std::uint8_t> grey(n);
  std::vector<std::size_t> hist(256, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const int v = (image.rgb[3 * k] + image.rgb[3 * k + 1] + image.rgb[3 * k + 2]) / 3;
    grey[k] = static_cast<std::uint8_t>(v);
    ++hist[static_cast<std::size_t>(v)];
  }
  const int t = otsu_threshold(hist);
  std::vector<std::uint8_t> bright(n);
  for (std::size_t k = 0; k < n; ++k) bright[k] = grey[k] > t;
  const Components b = components(bright, w, h);
  const int board = largest(b);
  Mask out(w, h, 0);
  if (board < 0) return out;
  // Everything else, and which of its components touch the border.
  std::vector<std::uint8_t> other(n);
  for (std::size_t k = 0; k < n; ++k) other[k] = b.label[k] != board;
  Components o = components(other, w, h);
  std::vector<std::uint8_t> outside(o.size.size(), 0);
  for (int x = 0; x < w; ++x)
    for (int y : {0, h - 1}) {
      const int l = o.label[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + x];
      if (l >= 0) outside[static_cast<std::size_t>(l)] = 1;
    }
  for (int y = 0; y < h; ++y)
    for (int x : {0, w - 1}) {
      const int l = o.label[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + x];
      if (l >= 0) outside[static_cast<std::size_t>(l)] = 1;
    }
  int object = -1;
  for (std::size_t k = 0; k < o.size.size(); ++k)
    if (!outside[k] && (object < 0 || o.size[k] > o.size[static_cast<std::size_t>(object)]))
      object = static_cast<int>(k);
  if (object < 0) return out;
  for (std::size_t k = 0; k < n; ++k) out.data[k] = o.label[k] == object;
  return out;
}

}  // namespace tabletop::grasp
