#include "tabletop/io/pcd.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/pcl_config.h>

#include "file_names.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/inputs.hpp"
#include "tabletop/core/table.hpp"

namespace tabletop::io {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw DataError(path.string() + ": " + what);
}

// A coordinate beyond this [m] is not from a table-top sensor (a Kinect sees up to 10 m): such
// values come from another unit or a corrupt file, and would make the maps' grids explode far
// from the file that caused them.
constexpr float kMaxCoordinateM = 1e4f;

// Value of one scalar of type `datatype` stored at `bytes` (unaligned), as double.
bool read_scalar(const std::uint8_t* bytes, std::uint8_t datatype, double& value) {
  using Field = pcl::PCLPointField;
  auto load = [bytes](auto v) {
    std::memcpy(&v, bytes, sizeof(v));
    return static_cast<double>(v);
  };
  switch (datatype) {
    case Field::INT8:
      value = load(std::int8_t{});
      return true;
    case Field::UINT8:
      value = load(std::uint8_t{});
      return true;
    case Field::INT16:
      value = load(std::int16_t{});
      return true;
    case Field::UINT16:
      value = load(std::uint16_t{});
      return true;
    case Field::INT32:
      value = load(std::int32_t{});
      return true;
    case Field::UINT32:
      value = load(std::uint32_t{});
      return true;
    case Field::INT64:
      value = load(std::int64_t{});
      return true;
    case Field::UINT64:
      value = load(std::uint64_t{});
      return true;
    case Field::FLOAT32:
      value = load(float{});
      return true;
    case Field::FLOAT64:
      value = load(double{});
      return true;
    default:
      return false;
  }
}

std::size_t scalar_size(std::uint8_t datatype) {
  using Field = pcl::PCLPointField;
  switch (datatype) {
    case Field::INT8:
    case Field::UINT8:
      return 1;
    case Field::INT16:
    case Field::UINT16:
      return 2;
    case Field::INT32:
    case Field::UINT32:
    case Field::FLOAT32:
      return 4;
    case Field::INT64:
    case Field::UINT64:
    case Field::FLOAT64:
      return 8;
    default:
      return 0;
  }
}

// Index of field `name` in `cloud.fields`, checked to fit inside one point; -1 when absent.
int checked_field(const pcl::PCLPointCloud2& cloud, const std::string& name,
                  const std::filesystem::path& path, bool floating_only) {
  const int index = pcl::getFieldIndex(cloud, name);
  if (index < 0) return -1;
  const pcl::PCLPointField& field = cloud.fields[static_cast<std::size_t>(index)];
  const std::size_t size = scalar_size(field.datatype);
  const bool is_float = field.datatype == pcl::PCLPointField::FLOAT32 ||
                        field.datatype == pcl::PCLPointField::FLOAT64;
  if (size == 0 || (floating_only && !is_float) || (!floating_only && is_float)) {
    fail(path, "field '" + name + "' has unsupported datatype " +
                   std::to_string(static_cast<int>(field.datatype)));
  }
  if (field.offset + size > cloud.point_step) {
    fail(path, "field '" + name + "' at offset " + std::to_string(field.offset) +
                   " does not fit in point_step " + std::to_string(cloud.point_step));
  }
  return index;
}

// Index of the packed colour field (`rgb` or `rgba`, 4 bytes), -1 when there is none.
int colour_field(const pcl::PCLPointCloud2& cloud, const std::filesystem::path& path) {
  for (const char* name : {"rgba", "rgb"}) {
    const int index = pcl::getFieldIndex(cloud, name);
    if (index < 0) continue;
    const pcl::PCLPointField& field = cloud.fields[static_cast<std::size_t>(index)];
    if (scalar_size(field.datatype) != 4 || field.count != 1) {
      fail(path, std::string("field '") + name + "' is not one packed 4-byte colour");
    }
    if (field.offset + 4 > cloud.point_step) {
      fail(path, std::string("field '") + name + "' does not fit in point_step " +
                     std::to_string(cloud.point_step));
    }
    return index;
  }
  return -1;
}

// Splits a file name into runs of digits and non-digits and compares run by run: digit runs by
// numeric value (leading zeros ignored), other runs by character. Ties fall back to plain order.
bool natural_less(const std::string& a, const std::string& b) {
  std::size_t i = 0;
  std::size_t j = 0;
  auto is_digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  while (i < a.size() && j < b.size()) {
    if (is_digit(a[i]) && is_digit(b[j])) {
      std::size_t ie = i;
      std::size_t je = j;
      while (ie < a.size() && is_digit(a[ie])) ++ie;
      while (je < b.size() && is_digit(b[je])) ++je;
      std::size_t is = i;
      std::size_t js = j;
      while (is + 1 < ie && a[is] == '0') ++is;
      while (js + 1 < je && b[js] == '0') ++js;
      const std::size_t len_a = ie - is;
      const std::size_t len_b = je - js;
      if (len_a != len_b) return len_a < len_b;
      const int cmp = a.compare(is, len_a, b, js, len_b);
      if (cmp != 0) return cmp < 0;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  if ((i < a.size()) != (j < b.size())) return i >= a.size();
  return a < b;
}

bool has_pcd_extension(const std::filesystem::path& path) {
  return detail::lower_extension(path) == ".pcd";
}

// The header is checked in full before any body byte is read: the keywords PCD v0.7 requires,
// consistent field lists, WIDTH x HEIGHT = POINTS, a known DATA encoding, and enough bytes for the
// points. PCL's reader trusts the header (it crashed on a text file, and on a binary body whose
// header passed these checks: tests/fuzz), so ascii and binary bodies are read here and only
// binary_compressed ones by PCL.
using HeaderKeys = std::map<std::string, std::vector<std::string>>;

// A header count: digits only, no sign.
std::size_t header_count(const std::filesystem::path& path, const std::string& key,
                         const std::string& v) {
  std::size_t pos = 0;
  unsigned long long x = 0;
  try {
    x = std::stoull(v, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos != v.size() || v.empty() || v[0] == '-')
    fail(path, "PCD header: " + key + " '" + v + "' is not a count");
  return static_cast<std::size_t>(x);
}

// PCL's datatype of a field of TYPE `type` ("F", "I" or "U") and SIZE `size`; 0 when the pair is
// not one PCD allows.
std::uint8_t pcd_datatype(const std::string& type, std::size_t size) {
  using Field = pcl::PCLPointField;
  if (type == "F") return size == 4 ? Field::FLOAT32 : size == 8 ? Field::FLOAT64 : 0;
  const bool s = type == "I";
  if (!s && type != "U") return 0;
  switch (size) {
    case 1:
      return s ? Field::INT8 : Field::UINT8;
    case 2:
      return s ? Field::INT16 : Field::UINT16;
    case 4:
      return s ? Field::INT32 : Field::UINT32;
    case 8:
      return s ? Field::INT64 : Field::UINT64;
    default:
      return 0;
  }
}

// The fields of one point, packed in header order as PCD stores them. Every field is a scalar of
// 1, 2, 4 or 8 bytes of a known type, repeated COUNT times (at most 10,000): a SIZE of 4333333333
// had made PCL allocate 2 GiB (found by tests/fuzz).
void pcd_fields(const std::filesystem::path& path, HeaderKeys& keys, pcl::PCLPointCloud2& cloud) {
  std::uint32_t offset = 0;
  for (std::size_t i = 0; i < keys["FIELDS"].size(); ++i) {
    const std::size_t count =
        keys.count("COUNT") ? header_count(path, "COUNT", keys["COUNT"][i]) : 1;
    const std::size_t size = header_count(path, "SIZE", keys["SIZE"][i]);
    const std::string& type = keys["TYPE"][i];
    const std::uint8_t datatype = pcd_datatype(type, size);
    if (datatype == 0)
      fail(path, "PCD header: field " + keys["FIELDS"][i] + " has TYPE " + type + " and SIZE " +
                     keys["SIZE"][i] + " (F of 4 or 8 bytes, I or U of 1, 2, 4 or 8)");
    if (count < 1 || count > 10000)
      fail(path, "PCD header: field " + keys["FIELDS"][i] + " has COUNT " + std::to_string(count) +
                     " (1 to 10000)");
    pcl::PCLPointField field;
    field.name = keys["FIELDS"][i];
    field.offset = offset;
    field.datatype = datatype;
    field.count = static_cast<std::uint32_t>(count);
    cloud.fields.push_back(field);
    offset += static_cast<std::uint32_t>(size * count);
  }
  cloud.point_step = offset;
}

// The header's lines up to and including DATA, by keyword; `in` is left at the body's first byte.
HeaderKeys read_header_lines(const std::filesystem::path& path, std::istream& in,
                             std::size_t& header_bytes, std::size_t& line_no) {
  HeaderKeys keys;
  std::string line;
  constexpr std::size_t kMaxHeaderBytes = 1 << 16;
  while (std::getline(in, line)) {
    ++line_no;
    header_bytes += line.size() + 1;
    if (header_bytes > kMaxHeaderBytes)
      fail(path, "no PCD header (no DATA line in the first 64 KiB)");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string key;
    words >> key;
    static const std::set<std::string> kKnown{"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                              "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
    if (!kKnown.count(key))
      fail(path, "line " + std::to_string(line_no) + ": not a PCD header line: '" +
                     line.substr(0, 40) + "'");
    std::vector<std::string> values;
    for (std::string w; words >> w;) values.push_back(w);
    keys[key] = values;
    if (key == "DATA") break;
  }
  for (const char* k : {"FIELDS", "SIZE", "TYPE", "WIDTH", "HEIGHT", "POINTS", "DATA"})
    if (!keys.count(k) || keys[k].empty())
      fail(path, std::string("PCD header has no ") + k + " line");
  return keys;
}

// What the header says: the point layout (fields, width, height, point_step; no data yet), the
// body's encoding and where it starts, and the sensor origin.
struct PcdHeader {
  pcl::PCLPointCloud2 cloud;
  std::string encoding;
  std::size_t header_bytes = 0;
  std::size_t line_no = 0;  // lines the header took
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
};

// The sensor pose: 7 finite numbers (a NaN origin would silently change every ray); its
// translation.
Eigen::Vector3f viewpoint_origin(const std::filesystem::path& path, HeaderKeys& keys) {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  if (!keys.count("VIEWPOINT")) return origin;
  const auto& vp = keys["VIEWPOINT"];
  bool ok = vp.size() == 7;
  for (std::size_t i = 0; i < vp.size(); ++i) {
    char* end = nullptr;
    const float x = std::strtof(vp[i].c_str(), &end);
    ok = ok && end != vp[i].c_str() && *end == '\0' && std::isfinite(x);
    if (ok && i < 3) origin[static_cast<Eigen::Index>(i)] = x;
  }
  if (!ok) fail(path, "PCD header: VIEWPOINT must be 7 finite numbers (tx ty tz qw qx qy qz)");
  return origin;
}

PcdHeader read_pcd_header(const std::filesystem::path& path, std::istream& in) {
  PcdHeader h;
  HeaderKeys keys = read_header_lines(path, in, h.header_bytes, h.line_no);
  const std::size_t nf = keys["FIELDS"].size();
  if (keys["SIZE"].size() != nf || keys["TYPE"].size() != nf ||
      (keys.count("COUNT") && keys["COUNT"].size() != nf))
    fail(path, "PCD header: FIELDS, SIZE, TYPE and COUNT list different numbers of fields");
  pcd_fields(path, keys, h.cloud);
  const std::size_t point_bytes = h.cloud.point_step;
  const std::size_t width = header_count(path, "WIDTH", keys["WIDTH"][0]);
  const std::size_t height = header_count(path, "HEIGHT", keys["HEIGHT"][0]);
  const std::size_t points = header_count(path, "POINTS", keys["POINTS"][0]);
  // A reader allocates POINTS x the point's bytes up front, whatever the body holds.
  constexpr std::size_t kMaxPoints = std::size_t{1} << 28;  // 268 million: 16x a Kinect v2 frame
  if (points > kMaxPoints || (height > 0 && width > kMaxPoints / height))
    fail(path, "PCD header: POINTS " + keys["POINTS"][0] + " (at most " +
                   std::to_string(kMaxPoints) + ")");
  if (width * height != points)
    fail(path, "PCD header: WIDTH x HEIGHT (" + std::to_string(width) + " x " +
                   std::to_string(height) + ") is not POINTS (" + std::to_string(points) + ")");
  h.cloud.width = static_cast<std::uint32_t>(width);
  h.cloud.height = static_cast<std::uint32_t>(height);
  h.cloud.row_step = static_cast<std::uint32_t>(width * point_bytes);
  h.encoding = keys["DATA"][0];
  const std::string& data = h.encoding;
  if (data != "ascii" && data != "binary" && data != "binary_compressed")
    fail(path, "PCD header: DATA '" + data + "' is not ascii, binary or binary_compressed");
  std::error_code ec;
  const std::size_t file_bytes = std::filesystem::file_size(path, ec);
  const std::size_t body = file_bytes > h.header_bytes ? file_bytes - h.header_bytes : 0;
  if (data == "binary" && body < points * point_bytes)
    fail(path, "PCD body holds " + std::to_string(body) + " bytes; " + std::to_string(points) +
                   " points need " + std::to_string(points * point_bytes));
  if (data == "binary_compressed" && points > 0 && body < 8)
    fail(path, "PCD body is too short for binary_compressed data");
  // LZF expands at most about 90-fold (a back reference of up to 264 bytes costs 3): a body that
  // claims more is not a compressed cloud of that size (PCL would allocate it first).
  if (data == "binary_compressed" && points * point_bytes > 100 * body + (1u << 20))
    fail(path, "PCD body holds " + std::to_string(body) + " compressed bytes; " +
                   std::to_string(points) + " points of " + std::to_string(point_bytes) +
                   " bytes cannot come from them");
  h.origin = viewpoint_origin(path, keys);
  // x, y and z are scalars.
  for (const pcl::PCLPointField& f : h.cloud.fields)
    if ((f.name == "x" || f.name == "y" || f.name == "z") && f.count != 1)
      fail(path, "PCD header: field " + f.name + " has COUNT " + std::to_string(f.count) +
                     "; x, y and z must be single values");
  return h;
}

// Stores the ASCII value `w` as one scalar of `datatype` at `out`; false when `w` is not a value
// of that type. Floats are read as PCL reads them (strtof / strtod; "nan" in any case is NaN);
// integers must be whole numbers in the type's range (PCL wraps -1 to 4294967295 and truncates
// 2.7 to 2 without a word).
bool store_ascii_value(const std::string& w, std::uint8_t datatype, std::uint8_t* out) {
  using Field = pcl::PCLPointField;
  char* end = nullptr;
  if (datatype == Field::FLOAT32) {
    const float v = std::strtof(w.c_str(), &end);
    std::memcpy(out, &v, sizeof v);
    return end != w.c_str() && *end == '\0';
  }
  if (datatype == Field::FLOAT64) {
    const double v = std::strtod(w.c_str(), &end);
    std::memcpy(out, &v, sizeof v);
    return end != w.c_str() && *end == '\0';
  }
  const bool is_signed = datatype == Field::INT8 || datatype == Field::INT16 ||
                         datatype == Field::INT32 || datatype == Field::INT64;
  const std::size_t size = scalar_size(datatype);
  if (w.empty() || std::isspace(static_cast<unsigned char>(w[0]))) return false;
  errno = 0;
  if (is_signed) {
    const long long v = std::strtoll(w.c_str(), &end, 10);
    const long long lim =
        size == 8 ? std::numeric_limits<long long>::max() : (1LL << (8 * size - 1)) - 1;
    if (end == w.c_str() || *end != '\0' || errno == ERANGE || v > lim || v < -lim - 1)
      return false;
    std::memcpy(out, &v, size);  // little-endian: the low bytes
    return true;
  }
  if (w[0] == '-') return false;
  const unsigned long long v = std::strtoull(w.c_str(), &end, 10);
  const unsigned long long lim =
      size == 8 ? std::numeric_limits<unsigned long long>::max() : (1ULL << (8 * size)) - 1;
  if (end == w.c_str() || *end != '\0' || errno == ERANGE || v > lim) return false;
  std::memcpy(out, &v, size);
  return true;
}

// An ASCII body: POINTS lines of exactly the header's values, each of its field's type.
void read_ascii_body(const std::filesystem::path& path, std::istream& in, PcdHeader& h) {
  pcl::PCLPointCloud2& cloud = h.cloud;
  const std::size_t points = static_cast<std::size_t>(cloud.width) * cloud.height;
  std::size_t values = 0;
  for (const pcl::PCLPointField& f : cloud.fields) values += f.count;
  static const char* const kTypeNames[] = {"",   "I1", "U1", "I2", "U2", "I4",
                                           "U4", "F4", "F8", "I8", "U8"};
  std::size_t seen = 0;
  std::size_t line_no = h.line_no;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (++seen > points)
      fail(path, "line " + std::to_string(line_no) + ": more point lines than POINTS (" +
                     std::to_string(points) + ")");
    cloud.data.resize(seen * cloud.point_step);
    std::uint8_t* point = cloud.data.data() + (seen - 1) * cloud.point_step;
    std::istringstream words(line);
    std::size_t k = 0;
    std::size_t field = 0;
    std::size_t repeat = 0;
    for (std::string w; words >> w; ++k) {
      if (k >= values) continue;  // counted, reported below
      const pcl::PCLPointField& f = cloud.fields[field];
      const std::size_t size = scalar_size(f.datatype);
      if (!store_ascii_value(w, f.datatype, point + f.offset + repeat * size)) {
        const std::string type = f.datatype < 11 ? kTypeNames[f.datatype] : "?";
        fail(path, "line " + std::to_string(line_no) + ": '" + w.substr(0, 20) +
                       "' is not a value of field " + f.name + " (" + type.substr(0, 1) + ", " +
                       type.substr(1) + " bytes)");
      }
      if (++repeat == f.count) {
        repeat = 0;
        ++field;
      }
    }
    if (k != values)
      fail(path, "line " + std::to_string(line_no) + ": " + std::to_string(k) +
                     " values; the header's fields need " + std::to_string(values));
  }
  if (seen < points)
    fail(path,
         std::to_string(seen) + " point lines; the header says POINTS " + std::to_string(points));
}

// A binary body: the points packed back to back, as the header lays them out (its size was
// checked against the file's).
void read_binary_body(const std::filesystem::path& path, std::istream& in, PcdHeader& h) {
  h.cloud.data.resize(static_cast<std::size_t>(h.cloud.row_step) * h.cloud.height);
  in.read(reinterpret_cast<char*>(h.cloud.data.data()),
          static_cast<std::streamsize>(h.cloud.data.size()));
  if (static_cast<std::size_t>(in.gcount()) != h.cloud.data.size())
    fail(path, "PCD body ends after " + std::to_string(in.gcount()) + " of " +
                   std::to_string(h.cloud.data.size()) + " bytes");
}

// A binary_compressed body, by PCL (LZF and the field-by-field layout), after the header checks.
void read_compressed_body(const std::filesystem::path& path, PcdHeader& h) {
  pcl::PCLPointCloud2 cloud;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  int pcd_version = 0;
  int status = -1;
  // PCL's own warnings never reach the user: every problem they could report is checked above
  // (header) or below, with the file named.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  try {
    pcl::PCDReader reader;
    status = reader.read(path.string(), cloud, origin, orientation, pcd_version);
  } catch (const std::exception& e) {
    fail(path, std::string("unreadable PCD: ") + e.what());
  }
  if (status < 0) {
    fail(path, "unreadable PCD (pcl::PCDReader status " + std::to_string(status) + ")");
  }
  h.cloud = std::move(cloud);
}

}  // namespace

std::string pcl_version() { return PCL_VERSION_PRETTY; }

std::size_t PointCloud::count_finite() const {
  return static_cast<std::size_t>(std::count_if(
      points.begin(), points.end(), [](const Eigen::Vector3f& p) { return p.allFinite(); }));
}

PointCloud read_pcd(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(path, "file does not exist");
  if (!std::filesystem::is_regular_file(path, ec)) fail(path, "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the file");
  note_input(path);
  PcdHeader header = read_pcd_header(path, in);
  if (header.encoding == "ascii")
    read_ascii_body(path, in, header);
  else if (header.encoding == "binary")
    read_binary_body(path, in, header);
  else
    read_compressed_body(path, header);
  const pcl::PCLPointCloud2& cloud = header.cloud;
  const Eigen::Vector3f origin = header.origin;
  const int ix = checked_field(cloud, "x", path, true);
  const int iy = checked_field(cloud, "y", path, true);
  const int iz = checked_field(cloud, "z", path, true);
  if (ix < 0 || iy < 0 || iz < 0) fail(path, "no x/y/z fields");
  const int il = checked_field(cloud, "label", path, false);
  const int ic = colour_field(cloud, path);

  const std::size_t n = static_cast<std::size_t>(cloud.width) * cloud.height;
  if (n == 0) fail(path, "zero points");
  if (cloud.row_step < static_cast<std::size_t>(cloud.width) * cloud.point_step ||
      cloud.data.size() < static_cast<std::size_t>(cloud.row_step) * cloud.height) {
    fail(path, "data holds " + std::to_string(cloud.data.size()) + " bytes, fewer than " +
                   std::to_string(cloud.width) + " x " + std::to_string(cloud.height) +
                   " points need");
  }

  PointCloud out;
  out.width = cloud.width;
  out.height = cloud.height;
  out.sensor_origin = origin;
  out.points.resize(n);
  if (il >= 0) out.labels.resize(n);
  if (ic >= 0) out.colours.resize(n);

  const std::uint32_t off_x = cloud.fields[static_cast<std::size_t>(ix)].offset;
  const std::uint32_t off_y = cloud.fields[static_cast<std::size_t>(iy)].offset;
  const std::uint32_t off_z = cloud.fields[static_cast<std::size_t>(iz)].offset;
  const std::uint8_t type_x = cloud.fields[static_cast<std::size_t>(ix)].datatype;
  const std::uint8_t type_y = cloud.fields[static_cast<std::size_t>(iy)].datatype;
  const std::uint8_t type_z = cloud.fields[static_cast<std::size_t>(iz)].datatype;
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

  std::size_t i = 0;
  for (std::uint32_t row = 0; row < cloud.height; ++row) {
    const std::uint8_t* row_bytes =
        cloud.data.data() + static_cast<std::size_t>(row) * cloud.row_step;
    for (std::uint32_t col = 0; col < cloud.width; ++col, ++i) {
      const std::uint8_t* p = row_bytes + static_cast<std::size_t>(col) * cloud.point_step;
      double x = 0.0;
      double y = 0.0;
      double z = 0.0;
      read_scalar(p + off_x, type_x, x);
      read_scalar(p + off_y, type_y, y);
      read_scalar(p + off_z, type_z, z);
      Eigen::Vector3f v(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
      if (v.allFinite() && v.cwiseAbs().maxCoeff() > kMaxCoordinateM)
        fail(path, "point " + std::to_string(i) + ": coordinate " +
                       number_label(v.cwiseAbs().maxCoeff()) +
                       " beyond +-10 km: not a cloud in metres from a table-top sensor");
      out.points[i] = v.allFinite() ? v : Eigen::Vector3f::Constant(kNaN);
      if (il >= 0) {
        const pcl::PCLPointField& f = cloud.fields[static_cast<std::size_t>(il)];
        double label = 0.0;
        read_scalar(p + f.offset, f.datatype, label);
        out.labels[i] = label < 0.0 ? 0u : static_cast<std::uint32_t>(label);
      }
      if (ic >= 0) {
        // PCL packs colour as 4 bytes b, g, r, a (little-endian 0xAARRGGBB), as float or uint.
        const std::uint8_t* c = p + cloud.fields[static_cast<std::size_t>(ic)].offset;
        out.colours[i] = {c[2], c[1], c[0]};
      }
    }
  }
  return out;
}

std::vector<std::filesystem::path> list_pcd_files(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw DataError("list_pcd_files: " + dir.string() + ": not an existing directory");
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (!has_pcd_extension(entry.path())) continue;
    std::error_code lec;
    if (entry.is_symlink(lec) && !std::filesystem::exists(entry.path(), lec))
      throw DataError(entry.path().string() + ": broken symbolic link (its target " +
                      std::filesystem::read_symlink(entry.path(), lec).string() +
                      " does not exist)");
    if (entry.is_regular_file(lec)) files.push_back(entry.path());
  }
  if (ec) throw DataError("list_pcd_files: " + dir.string() + ": " + ec.message());
  if (files.empty()) throw DataError("list_pcd_files: " + dir.string() + ": holds no .pcd file");
  std::sort(files.begin(), files.end(),
            [](const std::filesystem::path& a, const std::filesystem::path& b) {
              return natural_less(a.filename().string(), b.filename().string());
            });
  return files;
}

}  // namespace tabletop::io
