// YCB-Video: a model's `points.xyz`, and a frame's meta JSON (read first; the frame's images are
// absent, so a meta file that passes every check ends in the missing-image error).
#include "fuzz_util.hpp"
#include "tabletop/io/ycb_video.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto xyz = tabletop::fuzz::as_file(data, size, "points.xyz");
  tabletop::fuzz::expect_only_bad_input_errors([&] { tabletop::io::read_xyz_points(xyz); });
  const auto meta = tabletop::fuzz::as_file(data, size, "000001-meta.json");
  const std::vector<std::string> models{"002_master_chef_can", "025_mug"};
  const std::string id = meta.filename().string().substr(0, meta.filename().string().size() - 10);
  tabletop::fuzz::expect_only_bad_input_errors(
      [&] { tabletop::io::read_ycb_video_frame(meta.parent_path(), id, models); });
  return 0;
}
