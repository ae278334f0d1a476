#include "tabletop/core/run_dir.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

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

namespace {

// The pid a staging or set-aside name ends with, or 0.
pid_t pid_suffix(const std::string& name) {
  for (const char* tag : {".staging-", ".old-"}) {
    const auto at = name.rfind(tag);
    if (at == std::string::npos || name.empty() || name[0] != '.') continue;
    const std::string digits = name.substr(at + std::strlen(tag));
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return 0;
    return static_cast<pid_t>(std::stol(digits));
  }
  return 0;
}

bool process_gone(pid_t pid) { return ::kill(pid, 0) != 0 && errno == ESRCH; }

}  // namespace

std::size_t remove_stale_staging(const fs::path& dir) {
  std::size_t removed = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const pid_t pid = pid_suffix(e.path().filename().string());
    if (pid <= 0 || pid == ::getpid() || !process_gone(pid) || !e.is_directory(ec)) continue;
    fs::remove_all(e.path(), ec);
    removed += !ec;
  }
  return removed;
}

RunLock::RunLock(const fs::path& lock_file, const fs::path& what) : file_(lock_file) {
  std::error_code ec;
  fs::create_directories(file_.parent_path(), ec);
  for (int attempt = 0; attempt < 10; ++attempt) {
    fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw IoError(file_.string() + ": cannot open the run lock: " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      char buf[32] = {};
      const ssize_t got = ::pread(fd_, buf, sizeof buf - 1, 0);
      ::close(fd_);
      fd_ = -1;
      std::string holder = got > 0 ? std::string(buf, static_cast<std::size_t>(got)) : "";
      while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
      throw IoError(what.string() + ": another run of this name is in progress (pid " +
                    (holder.empty() ? std::string("unknown") : holder) +
                    "); wait for it to end or choose another --name");
    }
    // The holder before us may have removed the file after we opened it: lock the file that is
    // there now.
    struct stat held {
    }, now{};
    if (::fstat(fd_, &held) == 0 && ::stat(file_.c_str(), &now) == 0 && held.st_ino == now.st_ino &&
        held.st_dev == now.st_dev) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
        // The pid is only for the message of a second run; the lock holds without it.
      }
      return;
    }
    ::close(fd_);
    fd_ = -1;
  }
  throw IoError(file_.string() + ": cannot take the run lock (the file keeps changing)");
}

RunLock::~RunLock() {
  if (fd_ < 0) return;
  ::unlink(file_.c_str());  // under the lock: a waiting run re-checks the inode
  ::close(fd_);
}

RunDirectory::RunDirectory(fs::path final_dir, bool force)
    : final_(std::move(final_dir)), force_(force) {
  std::error_code ec;
  if (fs::exists(final_) && !force_)
    throw IoError(final_.string() +
                  ": the run directory exists; choose another --name or pass --force");
  fs::create_directories(final_.parent_path(), ec);
  remove_stale_staging(final_.parent_path());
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
