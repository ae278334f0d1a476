// io::read_pcd against PCL's own writer and reader: the ascii and binary bodies are read by
// tabletop itself, the binary_compressed ones by PCL, and all three must give what PCL gives.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "tabletop/core/error.hpp"
#include "tabletop/io/pcd.hpp"

namespace tabletop::io {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "tabletop_pcd_reference";
  fs::create_directories(dir);
  return dir / name;
}

// An organised 7 x 5 cloud with labels and colours, every fourth point without depth.
pcl::PointCloud<pcl::PointXYZRGBL> reference_cloud() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> coord(-2.0f, 2.0f);
  std::uniform_int_distribution<int> byte(0, 255);
  pcl::PointCloud<pcl::PointXYZRGBL> cloud(7, 5);
  cloud.is_dense = false;
  cloud.sensor_origin_ = Eigen::Vector4f(0.5f, -1.0f, 2.0f, 0.0f);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    pcl::PointXYZRGBL& p = cloud[i];
    const float nan = std::numeric_limits<float>::quiet_NaN();
    p.x = i % 4 == 3 ? nan : coord(rng);
    p.y = i % 4 == 3 ? nan : coord(rng);
    p.z = i % 4 == 3 ? nan : coord(rng);
    p.r = static_cast<std::uint8_t>(byte(rng));
    p.g = static_cast<std::uint8_t>(byte(rng));
    p.b = static_cast<std::uint8_t>(byte(rng));
    p.a = 255;
    p.label = i == 0 ? 4294967295u : static_cast<std::uint32_t>(i * 7919);
  }
  return cloud;
}

bool same_float(float a, float b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

// What PCL's reader makes of `path` equals what read_pcd makes of it, value for value; for the
// binary encodings both also equal `written` exactly (ascii keeps PCL's 8 significant digits).
void expect_as_pcl_reads(const fs::path& path, const pcl::PointCloud<pcl::PointXYZRGBL>& written,
                         bool exact) {
  pcl::PointCloud<pcl::PointXYZRGBL> pcl_read;
  ASSERT_EQ(pcl::io::loadPCDFile(path.string(), pcl_read), 0) << path;
  const PointCloud ours = read_pcd(path);
  ASSERT_EQ(ours.width, pcl_read.width);
  ASSERT_EQ(ours.height, pcl_read.height);
  ASSERT_EQ(ours.points.size(), pcl_read.size());
  ASSERT_EQ(ours.labels.size(), pcl_read.size());
  ASSERT_EQ(ours.colours.size(), pcl_read.size());
  EXPECT_TRUE(ours.sensor_origin.isApprox(pcl_read.sensor_origin_.head<3>()));
  for (std::size_t i = 0; i < pcl_read.size(); ++i) {
    const pcl::PointXYZRGBL& p = pcl_read[i];
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(same_float(ours.points[i][k], p.getVector3fMap()[k])) << path << " point " << i;
      if (exact) {
        EXPECT_TRUE(same_float(ours.points[i][k], written[i].getVector3fMap()[k])) << i;
      }
    }
    EXPECT_EQ(ours.labels[i], p.label) << path << " point " << i;
    EXPECT_EQ(ours.colours[i], (Rgb{p.r, p.g, p.b})) << path << " point " << i;
    EXPECT_EQ(ours.labels[i], written[i].label);
    EXPECT_EQ(ours.colours[i], (Rgb{written[i].r, written[i].g, written[i].b}));
  }
}

TEST(PcdReferenceTest, AsciiBinaryAndCompressedReadAsPclReadsThem) {
  const auto cloud = reference_cloud();
  const fs::path ascii = scratch("ascii.pcd");
  const fs::path binary = scratch("binary.pcd");
  const fs::path compressed = scratch("compressed.pcd");
  ASSERT_EQ(pcl::io::savePCDFileASCII(ascii.string(), cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinary(binary.string(), cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(compressed.string(), cloud), 0);
  expect_as_pcl_reads(ascii, cloud, false);
  expect_as_pcl_reads(binary, cloud, true);
  expect_as_pcl_reads(compressed, cloud, true);
}

TEST(PcdReferenceTest, DoublePrecisionAndPaddedFieldsReadAsPclReadsThem) {
  // x y z as float64, an ignored 2-byte field and an int8 field of 3 values between them.
  const fs::path path = scratch("double.pcd");
  {
    std::ofstream out(path, std::ios::binary);
    out << "VERSION 0.7\nFIELDS x pad y q z\nSIZE 8 2 8 1 8\nTYPE F U F I F\nCOUNT 1 1 1 3 1\n"
           "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary\n";
    for (double v : {0.25, -1.5}) {
      const double xyz[3] = {v, 2 * v, 3 * v};
      const std::uint16_t pad = 7;
      const std::int8_t q[3] = {-1, 0, 1};
      out.write(reinterpret_cast<const char*>(&xyz[0]), 8);
      out.write(reinterpret_cast<const char*>(&pad), 2);
      out.write(reinterpret_cast<const char*>(&xyz[1]), 8);
      out.write(reinterpret_cast<const char*>(q), 3);
      out.write(reinterpret_cast<const char*>(&xyz[2]), 8);
    }
  }
  // PCL's typed clouds do not convert float64 fields, so its raw cloud is the reference.
  pcl::PCLPointCloud2 pcl_read;
  ASSERT_EQ(pcl::io::loadPCDFile(path.string(), pcl_read), 0);
  ASSERT_EQ(pcl_read.point_step, 8u + 2u + 8u + 3u + 8u);
  const PointCloud ours = read_pcd(path);
  ASSERT_EQ(ours.points.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    for (int k = 0; k < 3; ++k) {
      const int field = pcl::getFieldIndex(pcl_read, std::string(1, "xyz"[k]));
      ASSERT_GE(field, 0);
      double v = 0.0;
      std::memcpy(&v,
                  pcl_read.data.data() + i * pcl_read.point_step + pcl_read.fields[field].offset,
                  sizeof v);
      EXPECT_EQ(ours.points[i][k], static_cast<float>(v)) << i << " " << k;
    }
  }
  EXPECT_EQ(ours.points[1], Eigen::Vector3f(-1.5f, -3.0f, -4.5f));
}

std::string error_of(const fs::path& path) {
  try {
    read_pcd(path);
  } catch (const DataError& e) {
    return e.what();
  }
  return "(no error)";
}

fs::path ascii_pcd(const std::string& name, const std::string& type, const std::string& size,
                   const std::string& value) {
  const fs::path path = scratch(name);
  std::ofstream out(path, std::ios::binary);
  out << "VERSION 0.7\nFIELDS x y z label\nSIZE 4 4 4 " << size << "\nTYPE F F F " << type
      << "\nCOUNT 1 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n0 0 1 " << value << "\n";
  return path;
}

// PCL wraps -1 to 4294967295, truncates 2.7 to 2 and makes 4294967296 into 0 without a word;
// tabletop reads whole numbers of the field's range and names the others.
TEST(PcdReferenceTest, AsciiIntegersMustBeWholeNumbersOfTheirRange) {
  EXPECT_EQ(read_pcd(ascii_pcd("max.pcd", "U", "4", "4294967295")).labels[0], 4294967295u);
  EXPECT_EQ(read_pcd(ascii_pcd("min8.pcd", "I", "1", "-128")).labels[0], 0u);  // negative -> 0
  EXPECT_EQ(read_pcd(ascii_pcd("plus.pcd", "U", "2", "+65535")).labels[0], 65535u);
  for (const auto& [type, size, value] :
       {std::tuple<std::string, std::string, std::string>{"U", "4", "-1"},
        {"U", "4", "2.7"},
        {"U", "4", "4294967296"},
        {"U", "1", "256"},
        {"I", "1", "-129"},
        {"I", "2", "32768"},
        {"U", "8", "18446744073709551616"},
        {"I", "4", "nan"},
        {"U", "4", "0x10"}}) {
    const fs::path path = ascii_pcd("bad.pcd", type, size, value);
    EXPECT_EQ(error_of(path), path.string() + ": line 10: '" + value +
                                  "' is not a value of field label (" + type + ", " + size +
                                  " bytes)");
  }
}

// Found by tests/fuzz (5d75ab3's CI run): a binary body whose header passed every check crashed
// PCL's PCDReader with SIGSEGV. Read by tabletop, its first point's x is the bytes "COLU".
TEST(PcdReferenceTest, TheBinaryBodyThatCrashedPclIsAnError) {
  const fs::path path =
      fs::path(TABLETOP_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "fuzz_pcd" / "binary_segv";
  ASSERT_TRUE(fs::exists(path)) << path;
  EXPECT_EQ(error_of(path), path.string() +
                                ": point 0: coordinate 1.404e+13 beyond +-10 km: not a cloud in "
                                "metres from a table-top sensor");
}

}  // namespace
}  // namespace tabletop::io
