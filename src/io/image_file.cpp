#include "image_file.hpp"

#include "file_names.hpp"

#include <fstream>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "tabletop/core/error.hpp"
#include "tabletop/core/inputs.hpp"

namespace tabletop::io::detail {

cv::Mat read_image_file(const std::filesystem::path& path, int flags, const char* what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw DataError(path.string() + ": no such " + what);
  const std::string ext = lower_extension(path);
  std::string signature;
  if (ext == ".png") {
    signature = "\x89PNG\r\n\x1a\n";
  } else if (ext == ".jpg" || ext == ".jpeg") {
    signature = "\xFF\xD8\xFF";
  } else {
    throw DataError(path.string() + ": images are read as PNG or JPEG (.png, .jpg, .jpeg), not '" +
                    ext + "'");
  }
  std::ifstream in(path, std::ios::binary);
  std::string head(signature.size(), '\0');
  if (!in.read(head.data(), static_cast<std::streamsize>(head.size())) || head != signature)
    throw DataError(path.string() + ": not a " + (ext == ".png" ? "PNG" : "JPEG") +
                    " file (its first bytes are not the format's signature)");
  cv::Mat m = cv::imread(path.string(), flags);
  if (m.empty())
    throw DataError(path.string() + ": cannot read the image (not an image OpenCV can decode)");
  note_input(path);
  return m;
}

}  // namespace tabletop::io::detail
