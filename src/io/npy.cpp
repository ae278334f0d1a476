#include "tabletop/io/npy.hpp"

#include <cstring>
#include <stdexcept>

namespace tabletop::io {
namespace {

// The magic, version 1.0, the header's length and the header: a Python dict literal padded with
// spaces to a newline that ends at a multiple of 64 bytes (numpy's own alignment).
std::string npy_header(const char* descr, std::size_t rows, std::size_t cols, std::size_t values,
                       std::size_t item_bytes) {
  if (values != rows * cols)
    throw std::invalid_argument("npy_bytes: " + std::to_string(values) + " values for a " +
                                std::to_string(rows) + " x " + std::to_string(cols) + " array");
  std::string dict = std::string("{'descr': '") + descr + "', 'fortran_order': False, 'shape': (" +
                     std::to_string(rows) + ", " + std::to_string(cols) + "), }";
  const std::size_t prefix = 10;  // magic (6), version (2), header length (2)
  while ((prefix + dict.size() + 1) % 64 != 0) dict += ' ';
  dict += '\n';
  std::string out = "\x93NUMPY";
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(dict.size() & 0xff);
  out += static_cast<char>((dict.size() >> 8) & 0xff);
  out += dict;
  out.reserve(out.size() + values * item_bytes);
  return out;
}

}  // namespace

std::string npy_bytes(const std::vector<float>& values, std::size_t rows, std::size_t cols) {
  std::string out = npy_header("<f4", rows, cols, values.size(), sizeof(float));
  const std::size_t at = out.size();
  out.resize(at + values.size() * sizeof(float));
  if (!values.empty())  // x86-64 and aarch64 are little-endian
    std::memcpy(out.data() + at, values.data(), values.size() * sizeof(float));
  return out;
}

std::string npy_bytes(const std::vector<std::uint8_t>& values, std::size_t rows, std::size_t cols) {
  std::string out = npy_header("|u1", rows, cols, values.size(), 1);
  out.append(values.begin(), values.end());
  return out;
}

}  // namespace tabletop::io
