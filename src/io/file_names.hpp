#pragma once
// File-name helpers shared by the loaders (internal to tabletop::io).
#include <cctype>
#include <filesystem>
#include <string>

namespace tabletop::io::detail {

// The extension with its dot, lower-cased ("mesh.OFF" -> ".off"); empty when there is none.
inline std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace tabletop::io::detail
