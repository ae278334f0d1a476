#include "tabletop/io/mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "file_names.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/inputs.hpp"
#include "tabletop/core/run_dir.hpp"

namespace tabletop::io {

namespace {

// assimp's PLY parser can loop forever on a malformed header (seen with Debian's assimp 5.2) and
// crashes on a face index outside the vertices or a truncated body, so a PLY file is checked
// here first. The header: "ply", one format line, then only comment, obj_info, element <name>
// <count> and property lines up to end_header, within the first 64 KiB. The body: every
// element's count of records (ASCII: one line each, with the values its properties need;
// binary: the bytes they need), and every face index within 0 .. vertices - 1.
struct PlyProperty {
  std::string type, name;
  bool list = false;
  std::string count_type;  // of a list
};
struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

int ply_type_bytes(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32")
    return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

template <class T>
double as_double(const unsigned char* v) {
  T x;
  std::memcpy(&x, v, sizeof(T));
  return static_cast<double>(x);
}

// One binary value of PLY type `t` as a double (integers exactly up to 2^53).
double ply_value(const unsigned char* b, const std::string& t, bool big_endian) {
  unsigned char v[8];
  const int n = ply_type_bytes(t);
  for (int i = 0; i < n; ++i) v[i] = b[big_endian ? n - 1 - i : i];
  if (t == "char" || t == "int8") return as_double<std::int8_t>(v);
  if (t == "uchar" || t == "uint8") return as_double<std::uint8_t>(v);
  if (t == "short" || t == "int16") return as_double<std::int16_t>(v);
  if (t == "ushort" || t == "uint16") return as_double<std::uint16_t>(v);
  if (t == "int" || t == "int32") return as_double<std::int32_t>(v);
  if (t == "uint" || t == "uint32") return as_double<std::uint32_t>(v);
  if (t == "float" || t == "float32") return as_double<float>(v);
  return as_double<double>(v);
}

struct PlyHeader {
  std::string format;  // ascii | binary_little_endian | binary_big_endian
  std::vector<PlyElement> elements;
  long long vertices = 0;
  int lines = 0;  // header lines, end_header included
};

// What a body walk keeps for read_ply (none for read_mesh's check): the vertices' x, y, z and
// nx, ny, nz by property position, and the faces' corner lists fanned into triangles.
struct PlyCollect {
  PlyContent content;
  std::vector<double> values;      // one record's scalar values, by property position
  std::vector<long long> corners;  // one face record's vertex indices
};

// The positions of x, y, z (and nx, ny, nz: all three or none) among an element's properties;
// -1 where absent.
struct PlyVertexLayout {
  int axis[3] = {-1, -1, -1};
  int normal[3] = {-1, -1, -1};
  bool has_normals() const { return normal[0] >= 0 && normal[1] >= 0 && normal[2] >= 0; }
};

PlyVertexLayout vertex_layout(const PlyElement& e) {
  PlyVertexLayout l;
  const char* axes[3] = {"x", "y", "z"};
  const char* normals[3] = {"nx", "ny", "nz"};
  for (std::size_t p = 0; p < e.properties.size(); ++p)
    for (int k = 0; k < 3; ++k) {
      if (e.properties[p].list) continue;
      if (e.properties[p].name == axes[k]) l.axis[k] = static_cast<int>(p);
      if (e.properties[p].name == normals[k]) l.normal[k] = static_cast<int>(p);
    }
  return l;
}

// Whether property p of e is the face list read_ply takes the corners from.
bool is_face_list(const PlyElement& e, std::size_t p) {
  const PlyProperty& prop = e.properties[p];
  return e.name == "face" && prop.list &&
         (prop.name == "vertex_indices" || prop.name == "vertex_index");
}

// Keeps one record of e (read_ply): a vertex's coordinates and normal, a face's triangles.
void keep_record(PlyCollect& c, const PlyElement& e, const PlyVertexLayout& l) {
  if (e.name == "vertex") {
    Eigen::Vector3d v, n;
    for (int k = 0; k < 3; ++k) v[k] = c.values[static_cast<std::size_t>(l.axis[k])];
    c.content.vertices.push_back(v);
    if (l.has_normals()) {
      for (int k = 0; k < 3; ++k) n[k] = c.values[static_cast<std::size_t>(l.normal[k])];
      c.content.normals.push_back(n);
    }
  } else if (e.name == "face") {
    for (std::size_t k = 2; k < c.corners.size(); ++k)
      c.content.faces.emplace_back(static_cast<int>(c.corners[0]),
                                   static_cast<int>(c.corners[k - 1]),
                                   static_cast<int>(c.corners[k]));
  }
  c.corners.clear();
}

// Reads the header from `in`, leaving it at the body's first byte.
PlyHeader read_ply_header(const std::filesystem::path& path, std::istream& in) {
  PlyHeader h;
  std::string line;
  std::size_t bytes = 0;
  const auto fail = [&](const std::string& why) {
    throw DataError(path.string() + ":" + std::to_string(h.lines) + ": invalid PLY header: " + why);
  };
  while (std::getline(in, line)) {
    ++h.lines;
    bytes += line.size() + 1;
    if (bytes > 65536) fail("no end_header in the first 64 KiB");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (h.lines == 1) {
      if (line != "ply") fail("the first line is not 'ply'");
      continue;
    }
    if (word == "end_header") {
      if (h.format.empty()) fail("no format line before end_header");
      for (const PlyElement& e : h.elements)
        if (e.name == "vertex") h.vertices = e.count;
      return h;
    }
    if (word == "format") {
      std::string version;
      words >> h.format >> version;
      if (h.format != "ascii" && h.format != "binary_little_endian" &&
          h.format != "binary_big_endian")
        fail("unknown format '" + h.format + "'");
    } else if (word == "element") {
      PlyElement e;
      if (!(words >> e.name >> e.count) || e.count < 0)
        fail("malformed element line '" + line + "'");
      h.elements.push_back(e);
    } else if (word == "property") {
      PlyProperty prop;
      if (!(words >> prop.type)) fail("malformed property line '" + line + "'");
      if (prop.type == "list") {
        prop.list = true;
        if (!(words >> prop.count_type >> prop.type >> prop.name))
          fail("malformed property line '" + line + "'");
        if (!ply_type_bytes(prop.count_type)) fail("unknown type '" + prop.count_type + "'");
      } else if (!(words >> prop.name)) {
        fail("malformed property line '" + line + "'");
      }
      if (!ply_type_bytes(prop.type)) fail("unknown type '" + prop.type + "'");
      if (h.elements.empty()) fail("a property before any element");
      h.elements.back().properties.push_back(prop);
    } else if (word != "comment" && word != "obj_info") {
      fail("unexpected line '" + line.substr(0, 40) + "'");
    }
  }
  fail("no end_header");
  return h;  // not reached
}

[[noreturn]] void ply_body_fail(const std::filesystem::path& path, const std::string& why) {
  throw DataError(path.string() + ": invalid PLY body: " + why);
}

// Faces with more corners than this are refused before assimp sees them: its triangulation of
// an n-gon takes O(n^2) time (a 100,000-corner face kept it busy for over a minute), and no
// mesh a table-top study reads has such faces.
constexpr long long kMaxFaceCorners = 1024;

// A face of fewer than 3 corners is no face (assimp's triangulation asserts on some: found by
// tests/fuzz).
std::string too_few_corners(long long n) {
  return "a face of " + std::to_string(n) + " corner" + (n == 1 ? "" : "s") + " (at least 3)";
}

std::string too_many_corners(long long n) {
  return "a face of " + std::to_string(n) + " corners (at most " + std::to_string(kMaxFaceCorners) +
         ")";
}

void check_corners(const std::filesystem::path& path, long long corners, long long line) {
  if (corners > kMaxFaceCorners || corners < 3)
    throw DataError(path.string() + ": line " + std::to_string(line) + ": " +
                    (corners < 3 ? too_few_corners(corners) : too_many_corners(corners)));
}

// OBJ: every `v` line's coordinates (assimp reads "nan" or "1.2.3" as some number) and every `f`
// line's corner count.
void check_obj(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path.string() + ": cannot open mesh file");
  std::string line;
  long long number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    std::string first;
    if (!(words >> first) || first[0] == '#') continue;
    if (first == "v") {  // x y z [w | r g b]: the coordinates must be finite numbers
      for (int k = 0; k < 3; ++k) {
        std::string w;
        char* end = nullptr;
        const bool read = static_cast<bool>(words >> w);
        const double v = read ? std::strtod(w.c_str(), &end) : 0;
        if (!read || *end != '\0' || !std::isfinite(v))
          throw DataError(path.string() + ": line " + std::to_string(number) + ": " +
                          (read ? "'" + w + "' is not a finite coordinate"
                                : std::string("a vertex needs x, y and z")));
      }
    }
    if (first != "f") continue;
    long long corners = 0;
    for (std::string w; words >> w;) ++corners;
    check_corners(path, corners, number);
  }
}

// The vertex and face counts of an OFF header as assimp 5.2's OFF reader takes them, which it
// allocates before reading further: its grammar, not the format's, since assimp is what reads
// the file. Between tokens it skips blanks, line ends and '#' lines. The first token may start
// with the prefixes ST, C, N, 4 and n (in that order), then OFF; the counts may follow OFF with
// no blank ("OFF4 1111111111111111111" declares 4 vertices and that many faces: it had made
// assimp ask for 11.7 GB; found by tests/fuzz). Without OFF the counts start where the prefixes
// end. With n, a dimension comes first. A count is a run of digits (assimp's strtoul10, which
// wraps past 2^32). `parsed` is false where assimp itself refuses the header.
struct OffHeader {
  bool parsed = false;
  long long vertices = 0, faces = 0;
  long long line = 1;     // the line of the face count
  std::size_t after = 0;  // where the line after the face count's begins
};

OffHeader read_off_header(const std::filesystem::path& path, const std::string& s) {
  const std::size_t n = s.size();
  std::size_t p = 0;
  auto skip = [&] {
    for (;;) {
      while (p < n && (s[p] == ' ' || s[p] == '\t' || s[p] == '\r' || s[p] == '\n')) ++p;
      if (p >= n || s[p] != '#') return;
      while (p < n && s[p] != '\n') ++p;
    }
  };
  auto line_at = [&](std::size_t q) {
    return 1 + static_cast<long long>(
                   std::count(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(q), '\n'));
  };
  auto digits = [&] {  // a count; one that would wrap is refused, as no file can hold it
    const std::size_t from = p;
    while (p < n && s[p] >= '0' && s[p] <= '9') ++p;
    const std::string run = s.substr(from, p - from);
    if (run.size() > 10 || (run.size() == 10 && run > "4294967295"))
      throw DataError(path.string() + ": line " + std::to_string(line_at(from)) + ": OFF count '" +
                      run + "' is not a count");
    return run.empty() ? 0LL : std::stoll(run);
  };
  OffHeader h;
  skip();
  if (p + 2 < n && s.compare(p, 2, "ST") == 0) p += 2;
  for (const char prefix : {'C', 'N', '4'})
    if (p + 1 < n && s[p] == prefix) ++p;
  bool dimension = false;
  if (p + 1 < n && s[p] == 'n') dimension = true, ++p;
  if (p + 3 < n && s.compare(p, 3, "OFF") == 0) {
    p += 3;
    skip();
  } else {
    skip();
    if (p + 1 >= n || s[p] < '0' || s[p] > '9') return h;  // assimp: "OFF: Header is invalid"
  }
  if (dimension) {
    if (digits() > 3) return h;  // assimp: "higher than 3 unsupported"
    skip();
  }
  h.vertices = digits();
  skip();
  const std::size_t faces_at = p;
  h.faces = digits();
  if (h.vertices == 0 || h.faces == 0) return h;  // assimp: "There are no valid vertices/faces"
  h.line = line_at(faces_at);
  const std::size_t eol = s.find('\n', p);
  h.after = eol == std::string::npos ? n : eol + 1;
  h.parsed = true;
  return h;
}

// assimp 5.2's OFF reader drops a face of more than 9 corners without a word.
constexpr long long kMaxOffFaceCorners = 9;

// OFF: the header's counts (above) must be what the file holds, checked before assimp allocates
// them. In the body assimp reads one line per vertex, then one per face: a blank or comment line
// there it takes for one (an error among the vertices, a face silently lost among the faces), so
// such lines are refused; before the first vertex it skips them, and so does this. Every face
// needs 3 to 9 corners.
void check_off(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path.string() + ": cannot open mesh file");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // assimp converts UTF-16 and UTF-32 text to UTF-8 before parsing, which this check would not
  // see, so those are refused; a UTF-8 byte-order mark it drops, and so does this.
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) {
    text.erase(0, 3);
  } else if (text.compare(0, 2, "\xFE\xFF") == 0 || text.compare(0, 2, "\xFF\xFE") == 0 ||
             text.compare(0, 4, std::string("\0\0\xFE\xFF", 4)) == 0) {
    throw DataError(path.string() +
                    ": a UTF-16 or UTF-32 byte-order mark; OFF files are read as ASCII text");
  }
  const OffHeader h = read_off_header(path, text);
  if (!h.parsed) return;  // assimp refuses it with its own message
  std::istringstream rest(text);
  rest.seekg(static_cast<std::streamoff>(h.after));
  std::string line;
  long long number = h.line, vertices_left = h.vertices, faces_seen = 0;
  bool body = false;  // a vertex line has been read
  while ((vertices_left > 0 || faces_seen < h.faces) && std::getline(rest, line)) {
    ++number;
    if (line.find_first_not_of('\r') == std::string::npos) continue;  // an empty line
    std::istringstream words(line);
    std::string first;
    if (!(words >> first) || first[0] == '#') {
      if (!body) continue;
      throw DataError(path.string() + ": line " + std::to_string(number) +
                      ": a blank or comment line among the OFF vertices and faces (assimp reads "
                      "it as one)");
    }
    body = true;
    if (vertices_left > 0) {
      --vertices_left;
      continue;
    }
    ++faces_seen;
    const long long corners = std::atoll(first.c_str());
    check_corners(path, corners, number);
    if (corners > kMaxOffFaceCorners)
      throw DataError(path.string() + ": line " + std::to_string(number) + ": a face of " +
                      std::to_string(corners) + " corners (at most " +
                      std::to_string(kMaxOffFaceCorners) +
                      " in OFF: assimp drops larger faces; use OBJ or PLY)");
  }
  if (vertices_left > 0 || faces_seen < h.faces)
    throw DataError(path.string() + ": the OFF header declares " + std::to_string(h.vertices) +
                    " vertices and " + std::to_string(h.faces) + " faces; the file holds " +
                    std::to_string(h.vertices - vertices_left) + " and " +
                    std::to_string(faces_seen));
}

// A face's vertex index must name a vertex.
void check_ply_index(const std::filesystem::path& path, const PlyHeader& h, const PlyElement& e,
                     long long record, double idx) {
  if (e.name == "face" &&
      !(idx >= 0 && idx < static_cast<double>(h.vertices) && idx == std::floor(idx)))
    ply_body_fail(path, "face " + std::to_string(record) + " has vertex index " +
                            std::to_string(static_cast<long long>(idx)) + ", outside 0.." +
                            std::to_string(h.vertices - 1));
}

// ASCII: every element's records one line each, with exactly the values its properties need,
// each a number (strtod's syntax). With `keep`, the vertices and faces are kept.
void check_ply_ascii_body(const std::filesystem::path& path, const PlyHeader& h, std::istream& in,
                          PlyCollect* keep = nullptr) {
  std::string line;
  int number = h.lines;
  const auto fail_line = [&](const std::string& why) {
    ply_body_fail(path, "line " + std::to_string(number) + ": " + why);
  };
  for (const PlyElement& e : h.elements) {
    const PlyVertexLayout layout = vertex_layout(e);
    if (keep) keep->values.assign(e.properties.size(), 0);
    for (long long r = 0; r < e.count; ++r) {
      do {
        if (!std::getline(in, line))
          ply_body_fail(path, "the header declares " + std::to_string(e.count) + " " + e.name +
                                  " records, the file holds " + std::to_string(r));
        ++number;
      } while (line.find_first_not_of(" \t\r") == std::string::npos);
      std::istringstream words(line);
      const auto next = [&] {
        std::string w;
        if (!(words >> w)) fail_line("too few values for " + e.name);
        char* end = nullptr;
        const double v = std::strtod(w.c_str(), &end);
        if (end == w.c_str() || *end != '\0') fail_line("'" + w + "' is not a number");
        return v;
      };
      for (std::size_t p = 0; p < e.properties.size(); ++p) {
        const PlyProperty& prop = e.properties[p];
        const double v = next();
        if (!prop.list) {
          if (keep) keep->values[p] = v;
          continue;
        }
        if (!(v >= 0 && v == std::floor(v))) fail_line("a list count of " + std::to_string(v));
        if (v > static_cast<double>(kMaxFaceCorners))
          fail_line(too_many_corners(static_cast<long long>(v)));
        if (e.name == "face" && v < 3) fail_line(too_few_corners(static_cast<long long>(v)));
        for (long long k = 0; k < static_cast<long long>(v); ++k) {
          const double idx = next();
          check_ply_index(path, h, e, r, idx);
          if (keep && is_face_list(e, p)) keep->corners.push_back(static_cast<long long>(idx));
        }
      }
      std::string extra;
      if (words >> extra) fail_line("more values than " + e.name + " has");
      if (keep) keep_record(*keep, e, layout);
    }
  }
}

// Binary: the bytes every record needs, lists parsed. With `keep`, the vertices and faces are
// kept.
void check_ply_binary_body(const std::filesystem::path& path, const PlyHeader& h, std::istream& in,
                           PlyCollect* keep = nullptr) {
  const bool big = h.format == "binary_big_endian";
  const std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto* b = reinterpret_cast<const unsigned char*>(body.data());
  std::size_t at = 0;
  auto take = [&](const std::string& type, const PlyElement& e, long long r) {
    const std::size_t n = static_cast<std::size_t>(ply_type_bytes(type));
    if (at + n > body.size())
      ply_body_fail(path, "the file ends in " + e.name + " record " + std::to_string(r) + " of " +
                              std::to_string(e.count) + " (truncated)");
    const double v = ply_value(b + at, type, big);
    at += n;
    return v;
  };
  for (const PlyElement& e : h.elements) {
    const PlyVertexLayout layout = vertex_layout(e);
    if (keep) keep->values.assign(e.properties.size(), 0);
    for (long long r = 0; r < e.count; ++r) {
      for (std::size_t p = 0; p < e.properties.size(); ++p) {
        const PlyProperty& prop = e.properties[p];
        if (!prop.list) {
          const double v = take(prop.type, e, r);
          if (keep) keep->values[p] = v;
          continue;
        }
        const double n = take(prop.count_type, e, r);
        if (!(n >= 0))
          ply_body_fail(path, e.name + " record " + std::to_string(r) + ": a negative count");
        if (n > static_cast<double>(kMaxFaceCorners))
          ply_body_fail(path, e.name + " record " + std::to_string(r) + ": " +
                                  too_many_corners(static_cast<long long>(n)));
        if (e.name == "face" && n < 3)
          ply_body_fail(path, e.name + " record " + std::to_string(r) + ": " +
                                  too_few_corners(static_cast<long long>(n)));
        for (long long k = 0; k < static_cast<long long>(n); ++k) {
          const double idx = take(prop.type, e, r);
          check_ply_index(path, h, e, r, idx);
          if (keep && is_face_list(e, p)) keep->corners.push_back(static_cast<long long>(idx));
        }
      }
      if (keep) keep_record(*keep, e, layout);
    }
  }
}

// The vertex element needs scalar x, y and z; a face element needs a list of vertex indices
// (assimp aborts on a binary PLY without y: found by tests/fuzz).
void check_ply_elements(const std::filesystem::path& path, const PlyHeader& h) {
  auto fail = [&](const std::string& why) {
    throw DataError(path.string() + ": invalid PLY header: " + why);
  };
  for (const PlyElement& e : h.elements) {
    auto has = [&](const std::string& name, bool list) {
      return std::any_of(e.properties.begin(), e.properties.end(),
                         [&](const PlyProperty& p) { return p.name == name && p.list == list; });
    };
    if (e.name == "vertex")
      for (const char* axis : {"x", "y", "z"})
        if (!has(axis, false))
          fail("the vertex element has no scalar property " + std::string(axis));
    if (e.name == "face" && !has("vertex_indices", true) && !has("vertex_index", true))
      fail("the face element has no list property vertex_indices");
  }
}

// Checks a PLY file's header and body; with `keep`, keeps its vertices and faces.
void check_ply(const std::filesystem::path& path, PlyCollect* keep = nullptr) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path.string() + ": cannot open mesh file");
  const PlyHeader h = read_ply_header(path, in);
  check_ply_elements(path, h);
  if (h.format == "ascii")
    check_ply_ascii_body(path, h, in, keep);
  else
    check_ply_binary_body(path, h, in, keep);
}

}  // namespace

TriangleMesh read_mesh(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw DataError(path.string() + ": no such mesh file");
  note_input(path);
  const std::string ext = detail::lower_extension(path);
  if (ext == ".ply") check_ply(path);
  if (ext == ".obj") check_obj(path);
  if (ext == ".off") check_off(path);
  Assimp::Importer importer;
  // Points and lines are removed so that only triangles remain after triangulation.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(path.string(), aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                           aiProcess_JoinIdenticalVertices |
                                           aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!scene) {
    std::string why = importer.GetErrorString();
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    for (char& c : why)
      if (c == '\n' || c == '\r') c = ' ';
    throw DataError(path.string() + ": cannot read mesh: " + why);
  }
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < in->mNumVertices; ++v)
      mesh.vertices.emplace_back(in->mVertices[v].x, in->mVertices[v].y, in->mVertices[v].z);
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.faces.emplace_back(base + static_cast<int>(face.mIndices[0]),
                              base + static_cast<int>(face.mIndices[1]),
                              base + static_cast<int>(face.mIndices[2]));
    }
  }
  if (mesh.faces.empty())
    throw DataError(path.string() + ": mesh has no triangles (" +
                    std::to_string(mesh.vertices.size()) + " vertices)");
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (!mesh.vertices[v].allFinite())
      throw DataError(path.string() + ": vertex " + std::to_string(v) +
                      " has a non-finite coordinate");
  return mesh;
}

std::string ply_bytes(const TriangleMesh& mesh) {
  check_mesh(mesh, "ply_bytes");
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by tabletop\n";
  out += "element vertex " + std::to_string(mesh.vertices.size()) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  out += "element face " + std::to_string(mesh.faces.size()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  const auto put = [&](const auto& value) {
    char bytes[sizeof value];
    std::memcpy(bytes, &value, sizeof value);  // x86-64 and aarch64 are little-endian
    out.append(bytes, sizeof value);
  };
  for (const Eigen::Vector3d& v : mesh.vertices)
    for (int k = 0; k < 3; ++k) put(static_cast<float>(v[k]));
  for (const Eigen::Vector3i& f : mesh.faces) {
    put(std::uint8_t{3});
    for (int k = 0; k < 3; ++k) put(static_cast<std::int32_t>(f[k]));
  }
  return out;
}

PlyContent read_ply(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw DataError(path.string() + ": no such PLY file");
  note_input(path);
  PlyCollect keep;
  check_ply(path, &keep);
  PlyContent& c = keep.content;
  for (std::size_t v = 0; v < c.vertices.size(); ++v) {
    if (!c.vertices[v].allFinite())
      throw DataError(path.string() + ": vertex " + std::to_string(v) +
                      " has a non-finite coordinate");
    if (!c.normals.empty() && !c.normals[v].allFinite())
      throw DataError(path.string() + ": vertex " + std::to_string(v) + " has a non-finite normal");
  }
  return std::move(c);
}

std::string exact_ply_bytes(const PlyContent& c) {
  if (!c.normals.empty() && c.normals.size() != c.vertices.size())
    throw std::invalid_argument("exact_ply_bytes: " + std::to_string(c.normals.size()) +
                                " normals for " + std::to_string(c.vertices.size()) + " vertices");
  for (const Eigen::Vector3i& f : c.faces)
    for (int k = 0; k < 3; ++k)
      if (f[k] < 0 || static_cast<std::size_t>(f[k]) >= c.vertices.size())
        throw std::invalid_argument("exact_ply_bytes: a face index outside the vertices");
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by tabletop\n";
  out += "element vertex " + std::to_string(c.vertices.size()) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  if (!c.normals.empty()) out += "property double nx\nproperty double ny\nproperty double nz\n";
  if (!c.faces.empty()) {
    out += "element face " + std::to_string(c.faces.size()) + "\n";
    out += "property list uchar int vertex_indices\n";
  }
  out += "end_header\n";
  const auto put = [&](const auto& value) {
    char bytes[sizeof value];
    std::memcpy(bytes, &value, sizeof value);  // x86-64 and aarch64 are little-endian
    out.append(bytes, sizeof value);
  };
  for (std::size_t v = 0; v < c.vertices.size(); ++v) {
    for (int k = 0; k < 3; ++k) put(c.vertices[v][k]);
    if (!c.normals.empty())
      for (int k = 0; k < 3; ++k) put(c.normals[v][k]);
  }
  for (const Eigen::Vector3i& f : c.faces) {
    put(std::uint8_t{3});
    for (int k = 0; k < 3; ++k) put(static_cast<std::int32_t>(f[k]));
  }
  return out;
}

void write_ply(const std::filesystem::path& path, const TriangleMesh& mesh) {
  check_mesh(mesh, "write_ply");
  write_file_atomic(path, ply_bytes(mesh));
}

}  // namespace tabletop::io
