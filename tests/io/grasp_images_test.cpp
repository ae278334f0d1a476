// Grasp labels and images of Jacquard and Cornell: rectangle geometry, malformed files named by
// file and line, masks of another size or without an object, and the real samples (skipped
// without the data).
#include "tabletop/io/grasp_images.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../data_root.hpp"
#include "tabletop/core/error.hpp"

namespace tabletop::io {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("tabletop_grasp_io_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const DataError& e) {
    return e.what();
  }
  return "(no error)";
}

// OpenCV decodes by content, and Debian's GDCM decoder aborts the process on a malformed DICOM
// file (a ".png" with "DICM" at byte 128; found by tests/fuzz): only the format the name
// promises is decoded, anything else is a one-line error.
TEST(ImageFiles, OnlyTheFormatTheNameSaysIsDecoded) {
  const fs::path d = scratch("formats");
  ASSERT_TRUE(cv::imwrite((d / "ok.png").string(), cv::Mat(2, 3, CV_8UC3, cv::Scalar(1, 2, 3))));
  const RgbImage ok = read_rgb_image(d / "ok.png");
  EXPECT_EQ(ok.width, 3);
  EXPECT_EQ(ok.height, 2);
  EXPECT_EQ(ok.rgb[0], 3);  // RGB order
  std::string dicom(128, '\0');
  dicom += "DICM" + std::string(64, '\x01');
  write(d / "dicom.png", dicom);
  write(d / "pgm.png", std::string("P5\n2 2\n255\n") + std::string(4, '\0'));
  fs::copy_file(d / "ok.png", d / "png.jpg");
  fs::copy_file(d / "ok.png", d / "ok.bmp");
  const std::string not_png = ": not a PNG file (its first bytes are not the format's signature)";
  EXPECT_EQ(error_of([&] { read_rgb_image(d / "dicom.png"); }),
            (d / "dicom.png").string() + not_png);
  EXPECT_EQ(error_of([&] { read_mask_image(d / "pgm.png"); }), (d / "pgm.png").string() + not_png);
  EXPECT_EQ(error_of([&] { read_rgb_image(d / "png.jpg"); }),
            (d / "png.jpg").string() +
                ": not a JPEG file (its first bytes are not the format's signature)");
  EXPECT_EQ(
      error_of([&] { read_rgb_image(d / "ok.bmp"); }),
      (d / "ok.bmp").string() + ": images are read as PNG or JPEG (.png, .jpg, .jpeg), not '.bmp'");
  EXPECT_EQ(error_of([&] { read_rgb_image(d / "none.png"); }),
            (d / "none.png").string() + ": no such image file");
  write(d / "short.png", "\x89PN");
  EXPECT_EQ(error_of([&] { read_rgb_image(d / "short.png"); }),
            (d / "short.png").string() + not_png);
}

TEST(JacquardGrasps, RectangleGeometry) {
  const fs::path d = scratch("jq");
  write(d / "g.txt", "100;50;90;40;10\n\n200.5;60;0;20;8\n");
  const auto g = read_jacquard_grasps(d / "g.txt");
  ASSERT_EQ(g.size(), 2u);
  // Theta 90 degrees clockwise as displayed: the opening runs down the image (+y).
  EXPECT_NEAR(g[0].centre.x(), 100, 1e-12);
  EXPECT_NEAR(g[0].angle_rad, -3.14159265358979323846 / 2, 1e-12);
  EXPECT_NEAR(g[0].corners[1].y() - g[0].corners[0].y(), 40, 1e-9);
  EXPECT_NEAR(g[0].corners[1].x() - g[0].corners[0].x(), 0, 1e-9);
  EXPECT_NEAR((g[0].corners[2] - g[0].corners[1]).norm(), 10, 1e-9);
  const Eigen::Vector2d mean =
      (g[1].corners[0] + g[1].corners[1] + g[1].corners[2] + g[1].corners[3]) / 4;
  EXPECT_NEAR((mean - Eigen::Vector2d(200.5, 60)).norm(), 0, 1e-12);
}

TEST(JacquardGrasps, MalformedLinesNameFileAndLine) {
  const fs::path d = scratch("jq_bad");
  write(d / "a.txt", "1;2;3;4;5\n1;2;three;4;5\n");
  EXPECT_EQ(
      error_of([&] { read_jacquard_grasps(d / "a.txt"); }),
      (d / "a.txt").string() + ":2: expected x;y;theta_deg;opening;jaw_size, got '1;2;three;4;5'");
  write(d / "b.txt", "1;2;3;4\n");
  EXPECT_EQ(error_of([&] { read_jacquard_grasps(d / "b.txt"); }),
            (d / "b.txt").string() + ":1: expected x;y;theta_deg;opening;jaw_size, got '1;2;3;4'");
  write(d / "c.txt", "1;2;3;-4;5\n");
  EXPECT_EQ(error_of([&] { read_jacquard_grasps(d / "c.txt"); }),
            (d / "c.txt").string() + ":1: a negative size: '1;2;3;-4;5'");
  write(d / "e.txt", "\n");
  EXPECT_EQ(error_of([&] { read_jacquard_grasps(d / "e.txt"); }),
            (d / "e.txt").string() + ": no grasps in the file");
}

TEST(CornellGrasps, CornersNaNsAndMalformedLines) {
  const fs::path d = scratch("cornell");
  write(d / "p.txt", "10 20\n30 20\n30 30\n10 30\nNaN NaN\n1 1\n2 2\n3 3\n");
  const auto g = read_cornell_grasps(d / "p.txt");
  ASSERT_EQ(g.size(), 1u);  // the second rectangle has a NaN corner
  EXPECT_EQ(g[0].centre, Eigen::Vector2d(20, 25));
  EXPECT_NEAR(g[0].opening_px, 10, 1e-12);  // corner 1 -> 2
  EXPECT_NEAR(g[0].jaw_px, 20, 1e-12);      // corner 0 -> 1
  write(d / "q.txt", "10 20\n30 x\n");
  EXPECT_EQ(error_of([&] { read_cornell_grasps(d / "q.txt"); }),
            (d / "q.txt").string() + ":2: expected two numbers 'x y', got '30 x'");
  write(d / "r.txt", "1 2\n3 4\n5 6\n");
  EXPECT_EQ(error_of([&] { read_cornell_grasps(d / "r.txt"); }),
            (d / "r.txt").string() + ": 3 corner lines: not a multiple of 4");
}

fs::path data_root() { return tabletop::testing::test_data_root(); }

TEST(JacquardSample, LoadsEveryViewWithMaskAndGrasps) {
  const fs::path dir = data_root() / "grasp_images/jacquard";
  if (!fs::exists(dir)) GTEST_SKIP() << "recorded data absent (" << dir << "); set TABLETOP_DATA";
  const auto views = load_jacquard(dir);
  EXPECT_GE(views.size(), 20u);
  for (const auto& v : views) {
    EXPECT_EQ(v.image.width, 1024);
    EXPECT_EQ(v.mask.width, v.image.width);
    ASSERT_FALSE(v.grasps.empty()) << v.name;
    // Grasp centres lie on (or right next to) the object.
    int on = 0;
    for (const auto& g : v.grasps) {
      const int x = static_cast<int>(std::lround(g.centre.x()));
      const int y = static_cast<int>(std::lround(g.centre.y()));
      on += x >= 0 && y >= 0 && x < v.mask.width && y < v.mask.height && v.mask.at(x, y);
    }
    EXPECT_GT(on, static_cast<int>(v.grasps.size()) / 2) << v.name;
  }
  // A parallel gripper's jaws close from beside the object: with theta read clockwise as
  // displayed, both ends of the opening lie off the mask for most grasps (0.80 of the 3,061 in
  // the shipped sample; 0.50 with the opposite sign).
  int off = 0, n = 0;
  for (const auto& v : views) {
    for (const auto& g : v.grasps) {
      bool both = true;
      for (int k : {0, 1}) {
        const Eigen::Vector2d e = 0.5 * (g.corners[k] + g.corners[3 - k]);  // an end's middle
        const int x = static_cast<int>(e.x()), y = static_cast<int>(e.y());
        both =
            both && !(x >= 0 && y >= 0 && x < v.mask.width && y < v.mask.height && v.mask.at(x, y));
      }
      off += both, ++n;
    }
  }
  EXPECT_GT(static_cast<double>(off) / n, 0.7) << off << " of " << n;
}

// A folder of per-object symbolic links loads like the folders themselves.
TEST(JacquardSample, FollowsDirectorySymlinks) {
  const fs::path dir = data_root() / "grasp_images/jacquard";
  if (!fs::exists(dir)) GTEST_SKIP() << "recorded data absent (" << dir << "); set TABLETOP_DATA";
  const fs::path links = scratch("jq_links");
  int objects = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_directory() || objects == 2) continue;
    fs::create_directory_symlink(fs::absolute(e.path()), links / e.path().filename());
    ++objects;
  }
  fs::create_directory_symlink(links, links / "loop");  // a cycle must not hang the loader
  ASSERT_EQ(objects, 2);
  const auto views = load_jacquard(links);
  std::size_t expected = 0;
  for (const auto& e : fs::directory_iterator(links)) {
    if (e.path().filename() == "loop") continue;
    for (const auto& f : fs::directory_iterator(e.path()))
      expected += f.path().filename().string().find("_RGB.png") != std::string::npos;
  }
  EXPECT_GT(expected, 0u);
  EXPECT_EQ(views.size(), expected);  // each view once, though the loop reaches it again
}

TEST(JacquardSample, BadMasksNameTheFile) {
  const fs::path dir = data_root() / "grasp_images/jacquard";
  if (!fs::exists(dir)) GTEST_SKIP() << "recorded data absent (" << dir << "); set TABLETOP_DATA";
  const fs::path src = *fs::directory_iterator(dir);  // one object folder
  fs::path rgb;
  for (const auto& e : fs::directory_iterator(src))
    if (e.path().filename().string().find("_RGB.png") != std::string::npos) rgb = e.path();
  ASSERT_FALSE(rgb.empty());
  const std::string stem = rgb.filename().string().substr(0, rgb.filename().string().size() - 8);
  for (const std::string kind : {"small", "empty"}) {
    const fs::path d = scratch("jq_mask_" + kind);
    fs::copy_file(rgb, d / rgb.filename());
    fs::copy_file(src / (stem + "_grasps.txt"), d / (stem + "_grasps.txt"));
    // An all-zero mask, 8 x 8 (wrong size) or of the image's size (no object pixel).
    const RgbImage im = read_rgb_image(rgb);
    const int w = kind == "small" ? 8 : im.width, h = kind == "small" ? 8 : im.height;
    ASSERT_TRUE(cv::imwrite((d / (stem + "_mask.png")).string(), cv::Mat::zeros(h, w, CV_8U)));
    const std::string err = error_of([&] { load_jacquard(d); });
    const std::string mask = (d / (stem + "_mask.png")).string();
    if (kind == "small")
      EXPECT_EQ(err, mask + ": mask of 8 x 8 for an image of 1024 x 1024");
    else
      EXPECT_EQ(err, mask + ": the mask has no object pixel");
  }
}

TEST(CornellSample, LoadsTheImageAndItsPositiveRectangles) {
  const fs::path png = data_root() / "grasp_images/cornell/pcd0100r.png";
  if (!fs::exists(png)) GTEST_SKIP() << "recorded data absent (" << png << "); set TABLETOP_DATA";
  const LabelledImage li = load_cornell(png);
  EXPECT_EQ(li.image.width, 640);
  EXPECT_EQ(li.image.height, 480);
  EXPECT_EQ(li.grasps.size(), 4u);  // 16 corner lines
  for (const auto& g : li.grasps) {
    EXPECT_GT(g.opening_px, 5);
    EXPECT_GT(g.centre.x(), 0);
  }
}

}  // namespace
}  // namespace tabletop::io
