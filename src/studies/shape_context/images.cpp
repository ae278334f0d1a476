#include "shape_context/images.hpp"

#include <algorithm>
#include <cmath>

#include "tabletop/grasp/filter_bank.hpp"
#include "tabletop/grasp/shape_context.hpp"

namespace tabletop::studies::shape_context {
namespace {

// Square (Chebyshev) dilation of a mask by r pixels: separable running maxima.
Mask dilated(const Mask& m, int r) {
  Mask tmp(m.width, m.height, 0), out(m.width, m.height, 0);
  for (int y = 0; y < m.height; ++y) {
    int last = -1000000;  // column of the last set pixel seen from the left, then from the right
    for (int x = 0; x < m.width; ++x) {
      if (m.at(x, y)) last = x;
      if (x - last <= r) tmp.at(x, y) = 1;
    }
    last = 1000000;
    for (int x = m.width - 1; x >= 0; --x) {
      if (m.at(x, y)) last = x;
      if (last - x <= r) tmp.at(x, y) = 1;
    }
  }
  for (int x = 0; x < m.width; ++x) {
    int last = -1000000;
    for (int y = 0; y < m.height; ++y) {
      if (tmp.at(x, y)) last = y;
      if (y - last <= r) out.at(x, y) = 1;
    }
    last = 1000000;
    for (int y = m.height - 1; y >= 0; --y) {
      if (tmp.at(x, y)) last = y;
      if (last - y <= r) out.at(x, y) = 1;
    }
  }
  return out;
}

Mask inverted(const Mask& m) {
  Mask out = m;
  for (auto& v : out.data) v = !v;
  return out;
}

}  // namespace

ImageFeatures features_of(const synth::Rendering& r, const Options& opt, Rng& rng,
                          bool point_labels) {
  const grasp::ShapeContextParams& scp = opt.shape_context;
  grasp::FilterBankParams fbp;
  fbp.patch_px = scp.patch_px;
  fbp.window_radii = scp.window_radii;
  ImageFeatures f;
  const auto pts = grasp::object_contour(r.image, r.object, scp, rng);
  const auto hist = grasp::shape_context_histograms(pts, scp);
  f.sc = grasp::shape_context_patches(pts, hist, r.image.width, r.image.height, scp);
  f.fb = grasp::filter_bank_patches(r.image, fbp);
  const double pos = opt.patches.positive_fraction;
  const double obj = opt.patches.object_fraction;
  const int pp = scp.patch_px;
  f.label.assign(static_cast<std::size_t>(f.sc.cols) * f.sc.rows, -1);
  for (int pr = 0; pr < f.sc.rows; ++pr)
    for (int pc = 0; pc < f.sc.cols; ++pc) {
      int o = 0, g = 0;
      for (int y = pr * pp; y < (pr + 1) * pp; ++y)
        for (int x = pc * pp; x < (pc + 1) * pp; ++x) o += r.object.at(x, y), g += r.grasp.at(x, y);
      const double n = pp * pp;
      if (o / n < obj && g == 0) continue;
      f.label[static_cast<std::size_t>(pr) * f.sc.cols + pc] =
          (point_labels ? g >= 1 : g / n >= pos) ? 1 : 0;
    }
  return f;
}

void append_row(const ImageFeatures& f, std::size_t patch, bool sc, bool fb,
                std::vector<double>* out) {
  if (sc)
    for (int k = 0; k < f.sc.dim; ++k)
      out->push_back(f.sc.data[patch * static_cast<std::size_t>(f.sc.dim) + k]);
  if (fb)
    for (int k = 0; k < f.fb.dim; ++k)
      out->push_back(f.fb.data[patch * static_cast<std::size_t>(f.fb.dim) + k]);
}

Mask degraded(const Mask& m, const std::string& level, int dilate_px, Rng& rng) {
  if (level == "dilated") return dilated(m, dilate_px);
  if (level == "ragged") {
    Mask eroded = inverted(dilated(inverted(m), 3));
    const Mask outer = dilated(m, 3), inner = inverted(dilated(inverted(m), 6));
    for (std::size_t i = 0; i < eroded.data.size(); ++i)
      if (outer.data[i] && !inner.data[i] && rng.uniform() < 0.2) eroded.data[i] = !eroded.data[i];
    return eroded;
  }
  // box
  int x0 = m.width, x1 = -1, y0 = m.height, y1 = -1;
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x)
      if (m.at(x, y))
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  Mask out(m.width, m.height, 0);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) out.at(x, y) = 1;
  return out;
}

std::string half_size_ppm(const RgbImage& im, const Mask& grasp) {
  const int w = im.width / 2, h = im.height / 2;
  std::string out = "P6\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool g = grasp.at(2 * x, 2 * y) != 0;
      for (int k = 0; k < 3; ++k) {
        const int v = im.rgb[im.index(2 * x, 2 * y) + static_cast<std::size_t>(k)];
        out += static_cast<char>(g ? (k == 1 ? v / 3 : (v + 255) / 2) : v);
      }
    }
  return out;
}

synth::Rendering jacquard_rendering(const io::LabelledImage& li, JacquardLabel label) {
  synth::Rendering r;
  r.image = li.image;
  r.object = li.mask;
  r.grasp = Mask(li.mask.width, li.mask.height, 0);
  for (const auto& g : li.grasps) {
    if (label == JacquardLabel::kCentres) {  // the grasp point: the rectangle's centre pixel
      const int x = static_cast<int>(std::lround(g.centre.x()));
      const int y = static_cast<int>(std::lround(g.centre.y()));
      if (x >= 0 && y >= 0 && x < r.grasp.width && y < r.grasp.height) r.grasp.at(x, y) = 1;
      continue;
    }
    const Eigen::Vector2d u(std::cos(g.angle_rad), -std::sin(g.angle_rad)), v(-u.y(), u.x());
    const double reach = 0.5 * std::hypot(g.opening_px, g.jaw_px) + 1;
    const int x0 = std::max(0, static_cast<int>(g.centre.x() - reach));
    const int x1 = std::min(r.grasp.width - 1, static_cast<int>(g.centre.x() + reach));
    const int y0 = std::max(0, static_cast<int>(g.centre.y() - reach));
    const int y1 = std::min(r.grasp.height - 1, static_cast<int>(g.centre.y() + reach));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d d = Eigen::Vector2d(x, y) - g.centre;
        if (std::abs(d.dot(u)) <= 0.5 * g.opening_px && std::abs(d.dot(v)) <= 0.5 * g.jaw_px &&
            r.object.at(x, y))
          r.grasp.at(x, y) = 1;
      }
  }
  return r;
}

}  // namespace tabletop::studies::shape_context
