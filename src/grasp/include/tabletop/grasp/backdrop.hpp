#pragma once
// The object of a photograph taken on a bright backdrop (the Cornell Grasping Dataset: one
// object on a white board, the floor around it): the mask the shape context needs, which the
// dataset does not ship.
#include "tabletop/core/image.hpp"

namespace tabletop::grasp {

/// The object on the backdrop: pixels are bright when their grey level (mean of R, G, B) is above
/// Otsu's threshold over the image; the backdrop is the largest 4-connected bright region; the
/// object is the largest 4-connected region of other pixels that the backdrop encloses (not
/// connected to the image border except through the backdrop). Parameter-free; an empty mask when
/// the backdrop encloses nothing. Throws std::invalid_argument for an inconsistent image.
Mask object_on_backdrop(const RgbImage& image);

/// Otsu's threshold of 8-bit levels: the t maximising the between-class variance of
/// {v <= t} and {v > t} (the lowest such t). 0 for a constant histogram.
int otsu_threshold(const std::vector<std::size_t>& histogram256);

}  // namespace tabletop::grasp
