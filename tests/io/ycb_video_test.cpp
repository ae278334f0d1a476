// YCB-Video frames and models: the recorded frames read with consistent poses (every object's
// model, projected by its ground-truth pose, lands on that object's label pixels), and bad
// files are named with their line or field.
#include "tabletop/io/ycb_video.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "../data_root.hpp"
#include "tabletop/core/error.hpp"

namespace tabletop::io {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("tabletop_ycbv_io_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(YcbVideo, ModelProjectionsLandOnTheirLabels) {
  const fs::path root = tabletop::testing::test_data_root() / "ycb_video";
  if (!fs::exists(root / "frames"))
    GTEST_SKIP() << "recorded data absent (" << root << "); set TABLETOP_DATA";
  const auto models = ycb_video_model_names(root / "models");
  ASSERT_EQ(models.size(), 21u);
  EXPECT_EQ(models.front(), "002_master_chef_can");
  const auto ids = ycb_video_frame_ids(root / "frames");
  ASSERT_EQ(ids, (std::vector<std::string>{"000001", "000002"}));
  const YcbVideoFrame f = read_ycb_video_frame(root / "frames", "000001", models);
  EXPECT_EQ(f.width, 640);
  EXPECT_EQ(f.height, 480);
  ASSERT_EQ(f.objects.size(), 3u);
  EXPECT_EQ(f.objects[0].model, "009_gelatin_box");
  EXPECT_EQ(f.objects[1].model, "025_mug");
  EXPECT_EQ(f.objects[2].model, "061_foam_brick");
  for (const auto& o : f.objects) {
    const auto pts = read_xyz_points(root / "models" / o.model / "points.xyz");
    EXPECT_EQ(pts.size(), 2621u);
    // Points on the visible side project into the object's own label; the hidden side projects
    // onto the object or whatever occludes it, so require a clear majority, not all.
    std::size_t inside = 0, on_label = 0;
    for (const auto& p : pts) {
      const Eigen::Vector3d c = o.camera_from_object * p;
      ASSERT_GT(c.z(), 0.2) << o.model;
      const int u = static_cast<int>(std::lround(f.fx * c.x() / c.z() + f.cx));
      const int v = static_cast<int>(std::lround(f.fy * c.y() / c.z() + f.cy));
      if (u < 0 || v < 0 || u >= f.width || v >= f.height) continue;
      ++inside;
      on_label += f.label[static_cast<std::size_t>(v) * f.width + u] == o.class_index;
    }
    EXPECT_GT(inside, pts.size() * 9 / 10) << o.model;
    EXPECT_GT(on_label, inside * 6 / 10) << o.model;
  }
}

TEST(YcbVideo, XyzLinesAreChecked) {
  const fs::path d = scratch("xyz");
  write(d / "ok.xyz", "0 0 0\n\n1 2 3\n");
  EXPECT_EQ(read_xyz_points(d / "ok.xyz").size(), 2u);
  write(d / "bad.xyz", "0 0 0\n1 2\n");
  try {
    read_xyz_points(d / "bad.xyz");
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()),
              (d / "bad.xyz").string() + ":2: '1 2' is not three finite numbers x y z");
  }
  write(d / "nan.xyz", "0 nan 0\n");
  EXPECT_THROW(read_xyz_points(d / "nan.xyz"), DataError);
  write(d / "empty.xyz", "\n");
  EXPECT_THROW(read_xyz_points(d / "empty.xyz"), DataError);
  EXPECT_THROW(read_xyz_points(d / "missing.xyz"), DataError);
}

TEST(YcbVideo, BadMetaFilesNameTheField) {
  const fs::path d = scratch("meta");
  const std::vector<std::string> models{"a", "b"};
  write(d / "1-meta.json",
        "{\"cls_indexes\": [3], \"poses\": [[[1,0,0,0],[0,1,0,0],[0,0,1,1]]],"
        " \"intrinsic_matrix\": [[500,0,320],[0,500,240],[0,0,1]],"
        " \"factor_depth\": [10000]}");
  try {
    read_ycb_video_frame(d, "1", models);
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        (d / "1-meta.json").string() + ": cls_indexes[0]: 3.000000 is not a model index (1 to 2)");
  }
  write(d / "2-meta.json",
        "{\"cls_indexes\": [1], \"poses\": [[[2,0,0,0],[0,1,0,0],[0,0,1,1]]],"
        " \"intrinsic_matrix\": [[500,0,320],[0,500,240],[0,0,1]],"
        " \"factor_depth\": [10000]}");
  EXPECT_THROW(read_ycb_video_frame(d, "2", models), DataError);  // not a rotation
  write(d / "3-meta.json", "{\"cls_indexes\": [1]}");
  try {
    read_ycb_video_frame(d, "3", models);
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()), (d / "3-meta.json").string() + ": poses: missing");
  }
  // A valid meta file without its images.
  write(d / "4-meta.json",
        "{\"cls_indexes\": [1], \"poses\": [[[1,0,0,0],[0,1,0,0],[0,0,1,1]]],"
        " \"intrinsic_matrix\": [[500,0,320],[0,500,240],[0,0,1]],"
        " \"factor_depth\": [10000]}");
  try {
    read_ycb_video_frame(d, "4", models);
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()), (d / "4-depth.png").string() + ": no such file");
  }
}

}  // namespace
}  // namespace tabletop::io
