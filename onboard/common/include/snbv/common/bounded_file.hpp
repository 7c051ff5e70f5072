#pragma once
/// Reading a whole input file (config, mission, scene, OBJ mesh) with a size limit,
/// refusing anything that is not a regular file before a byte is read: a FIFO (which
/// would block), a character device such as /dev/zero (endless), a directory. Start-up
/// only: allocates the file's size once.

#include <cstddef>
#include <string>

#include "snbv/common/status.hpp"

namespace snbv {

/// Largest config, mission or scene file read (a shipped one is below 16 KiB).
inline constexpr std::size_t kMaxConfigFileBytes = std::size_t{1} << 20;
/// Largest OBJ mesh a scene may reference.
inline constexpr std::size_t kMaxMeshFileBytes = std::size_t{64} << 20;

struct FileError {
  bool cannot_open = false;  ///< missing or unreadable (the rest: there, but refused)
  int error_number = 0;      ///< errno when cannot_open
  /// One phrase for a message that names the file, e.g. "is not a regular file (a FIFO)",
  /// "is 52428800 bytes, above the limit of 1048576", "cannot open (No such file or directory)".
  std::string problem;
};

/// The contents of the regular file `path`, at most `max_bytes` long. Opens
/// non-blocking, so a FIFO without a writer never hangs the caller.
[[nodiscard]] Result<std::string, FileError> readBoundedFile(const std::string& path, std::size_t max_bytes);

}  // namespace snbv
