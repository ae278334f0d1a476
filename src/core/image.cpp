#include "tabletop/core/image.hpp"

#include <stdexcept>

namespace tabletop {

void check_image(const RgbImage& image, const std::string& who) {
  if (image.width <= 0 || image.height <= 0)
    throw std::invalid_argument(who + ": image of " + std::to_string(image.width) + " x " +
                                std::to_string(image.height) + " pixels");
  if (image.rgb.size() != 3 * static_cast<std::size_t>(image.width) * image.height)
    throw std::invalid_argument(who + ": image data of " + std::to_string(image.rgb.size()) +
                                " bytes for " + std::to_string(image.width) + " x " +
                                std::to_string(image.height) + " RGB pixels");
}

void check_mask(const Mask& mask, int width, int height, const std::string& who) {
  if (mask.width != width || mask.height != height ||
      mask.data.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw std::invalid_argument(who + ": mask of " + std::to_string(mask.width) + " x " +
                                std::to_string(mask.height) + " for an image of " +
                                std::to_string(width) + " x " + std::to_string(height));
}

}  // namespace tabletop
