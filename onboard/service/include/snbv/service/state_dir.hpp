#pragma once
/// The service's state directory (service.state_dir), owned by one instance: opened at
/// start, before the bus or any thread, made if missing (mode 0700, parents too), locked
/// with flock(LOCK_EX | LOCK_NB) for the life of the object (the kernel drops the lock
/// when the process dies, so a crash leaves no stale lock), and swept of the temporary
/// files a killed save left behind (`<snapshot_file>.tmp.<pid>`: with the lock held no
/// other instance can be writing one). A second instance on the same directory is
/// refused before it touches the bus, the snapshot or anything the first one owns.
/// Start-up only; allocates.

#include <cstddef>
#include <string>

#include "snbv/common/status.hpp"
#include "snbv/service/config.hpp"

namespace snbv {

struct StateDirError {
  bool held_by_other = false;  ///< another process holds the lock (else: cannot make or open it)
  std::string message;         ///< names the directory and why
};

class StateDir {
 public:
  [[nodiscard]] static Result<StateDir, StateDirError> open(const ServiceConfig& config);
  StateDir(StateDir&& other) noexcept : fd_(other.fd_), stale_removed_(other.stale_removed_) {
    other.fd_ = -1;
  }
  StateDir& operator=(StateDir&&) = delete;
  StateDir(const StateDir&) = delete;
  ~StateDir();

  /// Temporary files of a killed save removed at open().
  [[nodiscard]] std::size_t staleRemoved() const noexcept { return stale_removed_; }

 private:
  StateDir(int fd, std::size_t stale) noexcept : fd_(fd), stale_removed_(stale) {}
  int fd_ = -1;
  std::size_t stale_removed_ = 0;
};

/// Renames a refused snapshot at `path` to `<path>.rejected-<UTC time>` (e.g.
/// map.snbvmap.rejected-20261217T154501Z, "-2", "-3" … appended when taken), so that the
/// next save never overwrites a map someone may still want. Returns the new path, or an
/// empty string when the rename failed (errno kept).
[[nodiscard]] std::string moveAside(const std::string& path);

}  // namespace snbv
