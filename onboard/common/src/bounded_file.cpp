#include "snbv/common/bounded_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace snbv {

namespace {

const char* kindOf(mode_t mode) noexcept {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

Result<std::string, FileError> readBoundedFile(const std::string& path, std::size_t max_bytes) {
  Fd f;
  f.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (f.fd < 0) return Err{FileError{true, errno, std::string("cannot open (") + std::strerror(errno) + ")"}};
  struct stat st {};
  if (::fstat(f.fd, &st) != 0)
    return Err{FileError{true, errno, std::string("cannot stat (") + std::strerror(errno) + ")"}};
  if (!S_ISREG(st.st_mode))
    return Err{FileError{false, 0, std::string("is not a regular file (") + kindOf(st.st_mode) + ")"}};
  const auto size = static_cast<std::size_t>(st.st_size);
  if (size > max_bytes) {
    return Err{FileError{
        false, 0, "is " + std::to_string(size) + " bytes, above the limit of " + std::to_string(max_bytes)}};
  }
  std::string text(size, '\0');
  std::size_t got = 0;
  while (got < size) {
    const ssize_t n = ::read(f.fd, text.data() + got, size - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return Err{FileError{true, errno, std::string("cannot read (") + std::strerror(errno) + ")"}};
    if (n == 0) break;  // shrank while read: take what is there
    got += static_cast<std::size_t>(n);
  }
  text.resize(got);
  // Grown since fstat: the size checked is no longer the size read.
  char extra = 0;
  if (::read(f.fd, &extra, 1) > 0) return Err{FileError{false, 0, "changed while it was read"}};
  return text;
}

}  // namespace snbv
