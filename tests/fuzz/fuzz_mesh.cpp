// Meshes through io::read_mesh (our checks, then assimp): the first byte picks the format (OBJ,
// PLY, STL, OFF), the rest is the file. A PLY file also goes through io::read_ply (the exact
// reader of outside methods' meshes).
#include "fuzz_util.hpp"
#include "tabletop/io/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* kExt[] = {"obj", "ply", "stl", "off"};
  const auto path =
      tabletop::fuzz::as_file(data + 1, size - 1, std::string("mesh.") + kExt[data[0] % 4]);
  tabletop::fuzz::expect_only_bad_input_errors([&] { tabletop::io::read_mesh(path); });
  if (data[0] % 4 == 1)
    tabletop::fuzz::expect_only_bad_input_errors([&] { tabletop::io::read_ply(path); });
  return 0;
}
