#include "snbv/service/state_dir.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <system_error>

namespace snbv {

namespace {

std::string why(int e) {
  return std::string(" (") + std::strerror(e) + ")";
}

/// Removes `<snapshot_file>.tmp.*` in the directory open as `dir_fd`; returns how many.
std::size_t sweepTemporaries(int dir_fd, const std::string& snapshot_file) {
  const int fd = ::dup(dir_fd);
  if (fd < 0) return 0;
  DIR* d = ::fdopendir(fd);
  if (d == nullptr) {
    ::close(fd);
    return 0;
  }
  const std::string prefix = snapshot_file + ".tmp.";
  std::size_t removed = 0;
  while (const dirent* e = ::readdir(d)) {
    if (std::strncmp(e->d_name, prefix.c_str(), prefix.size()) == 0 &&
        ::unlinkat(dir_fd, e->d_name, 0) == 0) {
      ++removed;
    }
  }
  ::closedir(d);
  return removed;
}

}  // namespace

Result<StateDir, StateDirError> StateDir::open(const ServiceConfig& config) {
  const std::string& dir = config.state_dir;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    return Err{StateDirError{false, "state directory " + dir + " cannot be made (" + ec.message() + ")"}};
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return Err{StateDirError{false, "state directory " + dir + " cannot be opened" + why(errno)}};
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    ::close(fd);
    if (e == EWOULDBLOCK) {
      return Err{StateDirError{
          true, "state directory " + dir + " is locked by another snbv_onboard (one instance per vehicle)"}};
    }
    return Err{StateDirError{false, "state directory " + dir + " cannot be locked" + why(e)}};
  }
  return StateDir(fd, sweepTemporaries(fd, config.snapshot_file));
}

std::string moveAside(const std::string& path) {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  const std::string base = path + ".rejected-" + stamp;
  for (int i = 1; i < 100; ++i) {
    const std::string to = i == 1 ? base : base + "-" + std::to_string(i);
    // Never over an earlier rejected file: RENAME_NOREPLACE (or link(2) where the file
    // system has no such rename) fails if `to` exists.
    if (::renameat2(AT_FDCWD, path.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return to;
    if (errno == EINVAL && ::link(path.c_str(), to.c_str()) == 0) {
      ::unlink(path.c_str());
      return to;
    }
    if (errno != EEXIST) return {};
  }
  return {};
}

StateDir::~StateDir() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace snbv
