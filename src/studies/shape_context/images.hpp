#pragma once
// Study 7's images as the models see them: per-patch shape-context and filter-bank descriptors
// with the patch labels, the degraded segmentations of the robustness test, the Jacquard views
// as renderings, and the half-size image of the probability-map figures.
#include <string>
#include <vector>

#include "shape_context/options.hpp"
#include "tabletop/core/image.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/grasp/patch_features.hpp"
#include "tabletop/io/grasp_images.hpp"
#include "tabletop/synth/grasp_images.hpp"

namespace tabletop::studies::shape_context {

struct ImageFeatures {
  grasp::PatchFeatures sc, fb;
  std::vector<int> label;  // per patch: 1 positive, 0 negative, -1 not scored
};

/// The descriptors of every patch of a rendering and its labels: a patch is scored when enough
/// of it is object (or any of it grasp region), positive when enough of it is grasp region
/// (patches.positive_fraction), or with `point_labels` when it holds a grasp point (any pixel
/// of the grasp mask: Jacquard's rectangle centres).
ImageFeatures features_of(const synth::Rendering& r, const Options& opt, Rng& rng,
                          bool point_labels = false);

/// Appends the feature row of a patch for a model: shape context, filter bank, or both.
void append_row(const ImageFeatures& f, std::size_t patch, bool sc, bool fb,
                std::vector<double>* out);

/// The segmentations of decreasing quality of the robustness test (thesis sec. 7.4.5 used zero
/// disparity, a dominant plane and hue; here the true mask is degraded in three documented
/// ways): "dilated" leaks `dilate_px` into the background; "ragged" is eroded by 3 px with 20%
/// of the pixels in a 9 px band across its outline (from 6 px inside to 3 px outside) flipped at
/// random; "box" is the object's bounding box.
Mask degraded(const Mask& m, const std::string& level, int dilate_px, Rng& rng);

/// The image at half size as binary PPM (for the probability-map figure), the grasp region
/// tinted magenta so the labels show.
std::string half_size_ppm(const RgbImage& im, const Mask& grasp);

/// A Jacquard view as a rendering: its image and mask, and as grasp mask either the rectangles'
/// centre pixels (the grasp points; score with point_labels) or the union of the rectangles on
/// the object.
synth::Rendering jacquard_rendering(const io::LabelledImage& li, JacquardLabel label);

}  // namespace tabletop::studies::shape_context
