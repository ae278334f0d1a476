#include "tabletop/core/run_dir.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>
#include <system_error>

#include "tabletop/core/error.hpp"

namespace fs = std::filesystem;

namespace tabletop {

void write_file_atomic(const fs::path& path, const std::string& content) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  // Unique per process and call, so concurrent writers never share a temporary file.
  static std::atomic<unsigned long> counter{0};
  const fs::path tmp = path.string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                       std::to_string(counter.fetch_add(1));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(path.string() + ": cannot write (" + tmp.string() + ")");
    out << content;
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp, ec);
      throw IoError(path.string() + ": write failed");
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw IoError(path.string() + ": cannot rename the temporary file into place");
  }
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path.string() + ": cannot read the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

RunDirectory::RunDirectory(fs::path final_dir, bool force)
    : final_(std::move(final_dir)), force_(force) {
  std::error_code ec;
  if (fs::exists(final_) && !force_)
    throw IoError(final_.string() +
                  ": the run directory exists; choose another --name or pass --force");
  fs::create_directories(final_.parent_path(), ec);
  staging_ = final_.parent_path() /
             ("." + final_.filename().string() + ".staging-" + std::to_string(::getpid()));
  fs::remove_all(staging_, ec);
  if (!fs::create_directories(staging_, ec) || ec)
    throw IoError(staging_.string() + ": cannot create the staging directory");
}

RunDirectory::~RunDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void RunDirectory::write(const std::string& relative, const std::string& content) const {
  write_file_atomic(staging_ / relative, content);
}

void RunDirectory::commit() {
  std::error_code ec;
  fs::path old;
  if (fs::exists(final_)) {
    if (!force_) throw IoError(final_.string() + ": appeared during the run; not replaced");
    old = final_.parent_path() /
          ("." + final_.filename().string() + ".old-" + std::to_string(::getpid()));
    fs::remove_all(old, ec);
    fs::rename(final_, old, ec);
    if (ec) throw IoError(final_.string() + ": cannot move the old run aside");
  }
  fs::rename(staging_, final_, ec);
  if (ec) {
    if (!old.empty()) fs::rename(old, final_, ec);
    throw IoError(final_.string() + ": cannot move the finished run into place");
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace tabletop
