#pragma once
// Image files as the loaders read them (internal to tabletop::io).
#include <filesystem>

#include <opencv2/core.hpp>

namespace tabletop::io::detail {

// The image at `path` through cv::imread with `flags`, after checking that its first bytes are
// the signature of the format its extension names (.png, or .jpg / .jpeg). OpenCV picks a decoder
// by content, not by name, and some of Debian's decoders abort the process on a malformed file
// (GDCM's DICOM reader asserts: a ".png" with "DICM" at byte 128 ended the program; found by
// tests/fuzz), so only the decoder the name promises is reached. Throws DataError naming the
// file: no such file, another extension, a signature that does not match, or an image OpenCV
// cannot decode. `what` names the file kind in the messages ("image file", "file").
cv::Mat read_image_file(const std::filesystem::path& path, int flags, const char* what);

}  // namespace tabletop::io::detail
