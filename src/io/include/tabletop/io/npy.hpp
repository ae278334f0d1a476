#pragma once
// NumPy's .npy format (version 1.0) for the 2-D arrays an exported bundle holds (a depth image,
// a mask): numpy.load reads them as they are, without a parser of ours on the other side.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tabletop::io {

/// A rows x cols C-order array of little-endian float32 ('<f4'). Throws std::invalid_argument
/// when values.size() != rows * cols.
std::string npy_bytes(const std::vector<float>& values, std::size_t rows, std::size_t cols);
/// A rows x cols C-order array of uint8 ('|u1'), as above.
std::string npy_bytes(const std::vector<std::uint8_t>& values, std::size_t rows, std::size_t cols);

}  // namespace tabletop::io
