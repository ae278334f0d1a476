#include "tabletop/io/pcd.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../data_root.hpp"
#include "tabletop/core/error.hpp"

namespace tabletop::io {
namespace {

namespace fs = std::filesystem;

// Root of the recorded data (the shared/data folder): $TABLETOP_DATA, else the build's default.
fs::path data_root() { return tabletop::testing::test_data_root(); }

// A fresh scratch directory for one test, removed by the fixture.
class PcdFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / (std::string("tabletop_pcd_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path write(const std::string& name, const std::string& content) const {
    const fs::path path = dir_ / name;
    std::ofstream out(path, std::ios::binary);
    out << content;
    return path;
  }
  fs::path dir_;
};

TEST(ReadPcdTest, ReadsOrganisedMosdSceneWithLabels) {
  const fs::path path = data_root() / "mosd" / "learn" / "learn0.pcd";
  if (!fs::exists(path)) GTEST_SKIP() << "recorded data absent: " << path << " (set TABLETOP_DATA)";
  const PointCloud cloud = read_pcd(path);
  EXPECT_EQ(cloud.width, 640u);
  EXPECT_EQ(cloud.height, 480u);
  EXPECT_TRUE(cloud.is_organised());
  ASSERT_EQ(cloud.points.size(), 640u * 480u);
  EXPECT_EQ(cloud.labels.size(), cloud.points.size());
  EXPECT_GT(cloud.count_finite(), 100000u);
  EXPECT_TRUE(cloud.sensor_origin.isZero());
  // Camera frame: every measured point lies in front of the camera, within Kinect range.
  for (const Eigen::Vector3f& p : cloud.points) {
    if (!p.allFinite()) {
      EXPECT_TRUE(std::isnan(p.x()) && std::isnan(p.y()) && std::isnan(p.z()));
      continue;
    }
    ASSERT_GT(p.z(), 0.0f);
    ASSERT_LT(p.z(), 10.0f);
  }
}

TEST(ReadPcdTest, MugSceneHasNoLabels) {
  const fs::path path = data_root() / "pcl" / "table_scene_mug_stereo_textured.pcd";
  if (!fs::exists(path)) GTEST_SKIP() << "recorded data absent: " << path << " (set TABLETOP_DATA)";
  const PointCloud cloud = read_pcd(path);
  EXPECT_EQ(cloud.width, 640u);
  EXPECT_EQ(cloud.height, 480u);
  EXPECT_EQ(cloud.points.size(), 640u * 480u);
  EXPECT_TRUE(cloud.labels.empty());
  EXPECT_GT(cloud.count_finite(), 0u);
}

TEST_F(PcdFilesTest, MissingFileThrowsNamingThePath) {
  const fs::path path = dir_ / "no_such_cloud.pcd";
  try {
    read_pcd(path);
    FAIL() << "expected DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST_F(PcdFilesTest, GarbageFileThrows) {
  const fs::path path = write("garbage.pcd", "this is not a point cloud\n\x01\x02\x03 \xff\xfe\n");
  try {
    read_pcd(path);
    FAIL() << "expected DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST_F(PcdFilesTest, ReadsAsciiLabelsViewpointAndInvalidPoints) {
  const fs::path path = write("small.pcd",
                              "# .PCD v0.7 - Point Cloud Data file format\n"
                              "VERSION 0.7\n"
                              "FIELDS x y z label\n"
                              "SIZE 4 4 4 4\n"
                              "TYPE F F F U\n"
                              "COUNT 1 1 1 1\n"
                              "WIDTH 3\n"
                              "HEIGHT 1\n"
                              "VIEWPOINT 0.5 -1 2 1 0 0 0\n"
                              "POINTS 3\n"
                              "DATA ascii\n"
                              "0.1 0.2 0.3 7\n"
                              "nan nan nan 0\n"
                              "-1 2.5 4 42\n");
  const PointCloud cloud = read_pcd(path);
  EXPECT_EQ(cloud.width, 3u);
  EXPECT_EQ(cloud.height, 1u);
  EXPECT_FALSE(cloud.is_organised());
  ASSERT_EQ(cloud.points.size(), 3u);
  EXPECT_EQ(cloud.count_finite(), 2u);
  EXPECT_TRUE(cloud.points[0].isApprox(Eigen::Vector3f(0.1f, 0.2f, 0.3f)));
  EXPECT_TRUE(std::isnan(cloud.points[1].z()));
  EXPECT_TRUE(cloud.points[2].isApprox(Eigen::Vector3f(-1.0f, 2.5f, 4.0f)));
  ASSERT_EQ(cloud.labels.size(), 3u);
  EXPECT_EQ(cloud.labels[0], 7u);
  EXPECT_EQ(cloud.labels[2], 42u);
  EXPECT_TRUE(cloud.sensor_origin.isApprox(Eigen::Vector3f(0.5f, -1.0f, 2.0f)));
}

TEST_F(PcdFilesTest, ReadsPackedColours) {
  // rgba 0xFF00FF00 = 4278255360 (a ff, r 00, g ff, b 00); 0xFF102030 = 4279246896.
  const fs::path path = write("colour.pcd",
                              "VERSION 0.7\n"
                              "FIELDS x y z rgba\n"
                              "SIZE 4 4 4 4\n"
                              "TYPE F F F U\n"
                              "COUNT 1 1 1 1\n"
                              "WIDTH 2\n"
                              "HEIGHT 1\n"
                              "POINTS 2\n"
                              "DATA ascii\n"
                              "0 0 1 4278255360\n"
                              "0 1 1 4279246896\n");
  const PointCloud cloud = read_pcd(path);
  ASSERT_EQ(cloud.colours.size(), 2u);
  EXPECT_EQ(cloud.colours[0], (Rgb{0, 255, 0}));
  EXPECT_EQ(cloud.colours[1], (Rgb{0x10, 0x20, 0x30}));
  EXPECT_TRUE(cloud.labels.empty());
}

TEST(ReadPcdTest, MosdSceneHasColours) {
  const fs::path path = data_root() / "mosd" / "learn" / "learn0.pcd";
  if (!fs::exists(path)) GTEST_SKIP() << "recorded data absent: " << path << " (set TABLETOP_DATA)";
  const PointCloud cloud = read_pcd(path);
  ASSERT_EQ(cloud.colours.size(), cloud.points.size());
  int distinct_red = 0;
  std::vector<bool> seen(256, false);
  for (const Rgb& c : cloud.colours) {
    if (!seen[c.r]) ++distinct_red, seen[c.r] = true;
  }
  EXPECT_GT(distinct_red, 100);  // a real image, not one flat colour
}

TEST_F(PcdFilesTest, CloudWithoutXyzThrows) {
  const fs::path path = write("intensity.pcd",
                              "VERSION 0.7\n"
                              "FIELDS intensity\n"
                              "SIZE 4\n"
                              "TYPE F\n"
                              "COUNT 1\n"
                              "WIDTH 2\n"
                              "HEIGHT 1\n"
                              "VIEWPOINT 0 0 0 1 0 0 0\n"
                              "POINTS 2\n"
                              "DATA ascii\n"
                              "1\n"
                              "2\n");
  try {
    read_pcd(path);
    FAIL() << "expected DataError";
  } catch (const DataError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find("x/y/z"), std::string::npos) << what;
  }
}

// Malformed ASCII bodies and headers are one-line errors naming the file and the line.
TEST_F(PcdFilesTest, MalformedAsciiLinesViewpointsAndCountsThrow) {
  auto pcd = [&](const std::string& name, const std::string& count, const std::string& viewpoint,
                 const std::string& body, int points) {
    return write(name, "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT " + count +
                           "\nWIDTH " + std::to_string(points) + "\nHEIGHT 1\nVIEWPOINT " +
                           viewpoint + "\nPOINTS " + std::to_string(points) + "\nDATA ascii\n" +
                           body);
  };
  auto error = [](const fs::path& p) -> std::string {
    try {
      read_pcd(p);
    } catch (const DataError& e) {
      return e.what();
    }
    return "(no error)";
  };
  const std::string vp = "0 0 0 1 0 0 0";
  const fs::path good = pcd("good.pcd", "1 1 1", vp, "0.1 0.2 0.3\n\nnan nan nan\n", 2);
  EXPECT_EQ(read_pcd(good).points.size(), 2u);  // blank lines are skipped
  const fs::path two = pcd("two.pcd", "1 1 1", vp, "0.1 0.2 0.3\n0.1 0.2\n", 2);
  EXPECT_EQ(error(two), two.string() + ": line 12: 2 values; the header's fields need 3");
  const fs::path four = pcd("four.pcd", "1 1 1", vp, "0.1 0.2 0.3 0.4\n0 0 0\n", 2);
  EXPECT_EQ(error(four), four.string() + ": line 11: 4 values; the header's fields need 3");
  const fs::path word = pcd("word.pcd", "1 1 1", vp, "0.1 abc 0.3\n0 0 0\n", 2);
  EXPECT_EQ(error(word), word.string() + ": line 11: 'abc' is not a value of field y (F, 4 bytes)");
  const fs::path few = pcd("few.pcd", "1 1 1", vp, "0.1 0.2 0.3\n", 2);
  EXPECT_EQ(error(few), few.string() + ": 1 point lines; the header says POINTS 2");
  const fs::path count = pcd("count.pcd", "2 1 1", vp, "0 0 0 0\n", 1);
  EXPECT_EQ(error(count),
            count.string() + ": PCD header: field x has COUNT 2; x, y and z must be single values");
  const fs::path size = write("size.pcd",
                              "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4333333333\nTYPE F F "
                              "F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA "
                              "ascii\n0 0 0\n");
  EXPECT_EQ(error(size), size.string() +
                             ": PCD header: field z has TYPE F and SIZE 4333333333 (F "
                             "of 4 or 8 bytes, I or U of 1, 2, 4 or 8)");
  const fs::path points = write("points.pcd",
                                "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                                "WIDTH 1000000000\nHEIGHT 1\nPOINTS "
                                "1000000000\nDATA ascii\n0 0 0\n");
  EXPECT_EQ(error(points), points.string() + ": PCD header: POINTS 1000000000 (at most 268435456)");
  const fs::path many = pcd("many.pcd", "1 1 100000", vp, "0 0 0\n", 1);
  EXPECT_EQ(error(many), many.string() + ": PCD header: field z has COUNT 100000 (1 to 10000)");
  const fs::path huge = pcd("huge.pcd", "1 1 1", vp, "0.1 0.2 1.0\n1e30 0.2 1.0\n", 2);
  EXPECT_EQ(error(huge), huge.string() +
                             ": point 1: coordinate 1e+30 beyond +-10 km: not a "
                             "cloud in metres from a table-top sensor");
  const fs::path far = pcd("far.pcd", "1 1 1", vp, "9999 -9999 0.5\n", 1);
  EXPECT_EQ(read_pcd(far).points.size(), 1u);  // 10 km is the bound, inclusive below
  const fs::path nan_vp = pcd("nan_vp.pcd", "1 1 1", "nan 0 0 1 0 0 0", "0 0 0\n", 1);
  EXPECT_EQ(error(nan_vp), nan_vp.string() +
                               ": PCD header: VIEWPOINT must be 7 finite numbers (tx ty tz qw "
                               "qx qy qz)");
}

TEST_F(PcdFilesTest, EmptyCloudThrows) {
  const fs::path path = write("empty.pcd",
                              "VERSION 0.7\n"
                              "FIELDS x y z\n"
                              "SIZE 4 4 4\n"
                              "TYPE F F F\n"
                              "COUNT 1 1 1\n"
                              "WIDTH 0\n"
                              "HEIGHT 1\n"
                              "VIEWPOINT 0 0 0 1 0 0 0\n"
                              "POINTS 0\n"
                              "DATA ascii\n");
  EXPECT_THROW(read_pcd(path), DataError);
}

TEST_F(PcdFilesTest, ListsPcdFilesInNaturalOrder) {
  for (const char* name : {"learn10.pcd", "learn2.pcd", "learn1.pcd", "learn02b.pcd"}) {
    write(name, "x");
  }
  write("notes.txt", "not a cloud");
  fs::create_directories(dir_ / "sub.pcd");  // a directory, not a file
  const std::vector<fs::path> files = list_pcd_files(dir_);
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[0].filename().string(), "learn1.pcd");
  EXPECT_EQ(files[1].filename().string(), "learn2.pcd");
  EXPECT_EQ(files[2].filename().string(), "learn02b.pcd");
  EXPECT_EQ(files[3].filename().string(), "learn10.pcd");
}

TEST_F(PcdFilesTest, ListingMissingOrEmptyDirectoryThrows) {
  EXPECT_THROW(list_pcd_files(dir_ / "absent"), DataError);
  write("readme.txt", "no clouds here");
  EXPECT_THROW(list_pcd_files(dir_), DataError);
}

TEST_F(PcdFilesTest, ABrokenLinkIsNamedItself) {
  write("a.pcd", "x");
  fs::create_symlink(dir_ / "gone/b.pcd", dir_ / "b.pcd");
  try {
    list_pcd_files(dir_);
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()), (dir_ / "b.pcd").string() +
                                         ": broken symbolic link (its target " +
                                         (dir_ / "gone/b.pcd").string() + " does not exist)");
  }
}

TEST(ListPcdFilesTest, ListsMosdLearnSplit) {
  const fs::path dir = data_root() / "mosd" / "learn";
  if (!fs::is_directory(dir)) {
    GTEST_SKIP() << "recorded data absent: " << dir << " (set TABLETOP_DATA)";
  }
  const std::vector<fs::path> files = list_pcd_files(dir);
  ASSERT_GE(files.size(), 11u);
  EXPECT_EQ(files[0].filename().string(), "learn0.pcd");
  EXPECT_EQ(files[2].filename().string(), "learn2.pcd");
  EXPECT_EQ(files[10].filename().string(), "learn10.pcd");
}

}  // namespace
}  // namespace tabletop::io
