// PCD files (ascii, binary, binary_compressed) through io::read_pcd.
#include "fuzz_util.hpp"
#include "tabletop/io/pcd.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tabletop::fuzz::as_file(data, size, "cloud.pcd");
  tabletop::fuzz::expect_only_bad_input_errors([&] { tabletop::io::read_pcd(path); });
  return 0;
}
