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

/// An exclusive lock (flock) on `lock_file`, held until destroyed or the process and the
/// children it forked end (a killed run's lock goes with it). Another holder alive: IoError
/// naming `what` and the holder's pid. The file holds the holder's pid; it is removed when the
/// lock is released.
class RunLock {
 public:
  RunLock(const std::filesystem::path& lock_file, const std::filesystem::path& what);
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

/// Removes the staging (".<name>.staging-<pid>") and set-aside (".<name>.old-<pid>")
/// directories under `dir` whose process is gone: what a killed run left. Returns how many.
std::size_t remove_stale_staging(const std::filesystem::path& dir);

class RunDirectory {
 public:
  /// IoError when `final_dir` exists and !force, or when the staging directory cannot be made.
  /// Stale staging directories beside it (remove_stale_staging) are removed first.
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
