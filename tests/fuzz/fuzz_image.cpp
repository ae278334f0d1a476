// PNG images and masks through io::read_rgb_image and io::read_mask_image (OpenCV's decoder).
#include "fuzz_util.hpp"
#include "tabletop/io/grasp_images.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tabletop::fuzz::as_file(data, size, "image.png");
  tabletop::fuzz::expect_only_bad_input_errors([&] { tabletop::io::read_rgb_image(path); });
  tabletop::fuzz::expect_only_bad_input_errors([&] { tabletop::io::read_mask_image(path); });
  return 0;
}
