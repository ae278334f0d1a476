#pragma once
// Reading the harness's own JSON manifests back (shard.json, bundle.json): internal.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tabletop/core/error.hpp"
#include "tabletop/core/run_dir.hpp"

namespace tabletop::harness::detail {

/// The JSON object in `file` whose "format" is `format`; DataError naming the file otherwise.
inline nlohmann::ordered_json read_manifest(const std::filesystem::path& file,
                                            const std::string& format) {
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(read_file(file));
  } catch (const nlohmann::ordered_json::exception& e) {
    throw DataError(file.string() + ": not JSON (" + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("format") || j["format"] != format)
    throw DataError(file.string() + ": not a " + format + " manifest (its 'format' field)");
  return j;
}

}  // namespace tabletop::harness::detail
