// Grasp label files: Jacquard's `x;y;theta;opening;jaw` lines and Cornell's corner lines.
#include "fuzz_util.hpp"
#include "tabletop/io/grasp_images.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto jacquard = tabletop::fuzz::as_file(data, size, "grasps.txt");
  tabletop::fuzz::expect_only_bad_input_errors(
      [&] { tabletop::io::read_jacquard_grasps(jacquard); });
  tabletop::fuzz::expect_only_bad_input_errors(
      [&] { tabletop::io::read_cornell_grasps(jacquard); });
  return 0;
}
