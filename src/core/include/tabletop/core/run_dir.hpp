#pragma once
// The run directory contract: a run is assembled in a hidden staging directory beside its final
// place and renamed into place only when complete, so an interrupted or failed run leaves no
// partial results; an existing run is never replaced without `force`.
#include <filesystem>
#include <string>

namespace tabletop {

/// Writes `content` to a temporary file beside `path`, then renames it over `path`.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);
/// Whole file as a string; DataError naming the file when it cannot be read.
std::string read_file(const std::filesystem::path& path);

class RunDirectory {
 public:
  /// IoError when `final_dir` exists and !force, or when the staging directory cannot be made.
  RunDirectory(std::filesystem::path final_dir, bool force);
  ~RunDirectory();  // removes the staging directory unless committed
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& final_path() const { return final_; }
  /// Writes staging()/relative atomically, creating parent directories.
  void write(const std::string& relative, const std::string& content) const;
  /// Moves the staging directory to the final path (replacing an old run when forced).
  void commit();

 private:
  std::filesystem::path final_, staging_;
  bool force_, committed_ = false;
};

}  // namespace tabletop
