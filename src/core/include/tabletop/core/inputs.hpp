#pragma once
// Provenance of the data a run read: every reader of a recorded or user file (io/) notes its
// path here, and the run's manifest lists each with its size and SHA-256 (FIPS 180-4).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace tabletop {

/// SHA-256 of bytes, as 64 lower-case hex digits.
std::string sha256_hex(std::string_view bytes);
/// SHA-256 of a file's content, read in blocks; throws IoError naming the file when it cannot
/// be read.
std::string sha256_file(const std::filesystem::path& file);

/// Notes that `file` was read (thread-safe; its absolute, lexically normal path).
void note_input(const std::filesystem::path& file);
/// The files noted since the last clear, sorted, each once.
std::vector<std::filesystem::path> noted_inputs();
void clear_noted_inputs();

struct InputFile {
  std::string path;
  std::uintmax_t bytes = 0;
  std::string sha256;
};
/// Size and SHA-256 of each noted file (those that can no longer be read are left out).
std::vector<InputFile> describe_noted_inputs();

}  // namespace tabletop
