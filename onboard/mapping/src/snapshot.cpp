#include "snbv/mapping/snapshot.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace snbv::mapping {

namespace {

constexpr char kMagic[8] = {'S', 'N', 'B', 'V', 'M', 'A', 'P', '\0'};
constexpr std::uint32_t kHeaderBytes = 64;
constexpr std::size_t kBlockHeaderBytes = 32;

struct Header {
  char magic[8];
  std::uint32_t version;
  std::uint32_t header_bytes;
  double voxel_size_m;
  std::uint32_t block_voxels;
  std::uint32_t tsdf_bytes;
  std::uint32_t label_bytes;
  std::uint32_t reserved0;
  std::uint64_t block_count;
  double truncation_m;
  std::uint64_t reserved1;
};
static_assert(sizeof(Header) == kHeaderBytes);

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void add(const void* data, std::size_t n) noexcept {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  }
};

// Buffered writer over a file descriptor; tracks the checksum of what it wrote.
class Writer {
 public:
  explicit Writer(int fd) noexcept : fd_(fd) {}
  bool write(const void* data, std::size_t n) noexcept {
    sum_.add(data, n);
    const auto* p = static_cast<const unsigned char*>(data);
    while (n > 0) {
      const std::size_t room = sizeof buf_ - used_;
      const std::size_t k = n < room ? n : room;
      std::memcpy(buf_ + used_, p, k);
      used_ += k;
      p += k;
      n -= k;
      if (used_ == sizeof buf_ && !flush()) return false;
    }
    return true;
  }
  bool flush() noexcept {
    std::size_t off = 0;
    while (off < used_) {
      const ssize_t w = ::write(fd_, buf_ + off, used_ - off);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) return false;
      off += static_cast<std::size_t>(w);
    }
    used_ = 0;
    return true;
  }
  [[nodiscard]] std::uint64_t checksum() const noexcept { return sum_.h; }

 private:
  int fd_;
  unsigned char buf_[1 << 16];
  std::size_t used_ = 0;
  Fnv sum_;
};

bool readFully(int fd, void* data, std::size_t n) noexcept {
  auto* p = static_cast<unsigned char*>(data);
  while (n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

class Fd {
 public:
  explicit Fd(int fd) noexcept : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  [[nodiscard]] int get() const noexcept { return fd_; }
  int release() noexcept {
    const int f = fd_;
    fd_ = -1;
    return f;
  }

 private:
  int fd_;
};

/// What a block must hold to be flown on: finite TSDF values within the truncation band,
/// non-negative finite weights, known classes in the labels and in the class masks.
struct BlockCheck {
  explicit BlockCheck(float tau) noexcept : tau_m(tau * 1.001f + 1e-6f) {}

  bool header(const unsigned char* head) noexcept {
    std::uint64_t classes[2];
    std::memcpy(classes, head + 16, sizeof classes);
    static_assert(kClassCount > 64 && kClassCount <= 128);
    if ((classes[1] >> (kClassCount - 64)) != 0)
      return fail("snapshot: a block's class mask names unknown classes");
    return true;
  }
  bool tsdf(const unsigned char* data, std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i) {
      TsdfVoxel v;
      std::memcpy(&v, data + i * sizeof v, sizeof v);
      if (!std::isfinite(v.distance_m) || !std::isfinite(v.weight) || v.weight < 0.0f)
        return fail("snapshot: a TSDF voxel holds a non-finite value or a negative weight");
      if (std::fabs(v.distance_m) > tau_m)
        return fail("snapshot: a TSDF distance lies outside the truncation band");
    }
    return true;
  }
  bool labels(const unsigned char* data, std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i) {
      LabelVoxel v;
      std::memcpy(&v, data + i * sizeof v, sizeof v);
      if (v.class_id >= kClassCount) return fail("snapshot: a label voxel names an unknown class");
    }
    return true;
  }
  bool fail(const char* what) noexcept {
    problem = what;
    return false;
  }

  float tau_m;
  const char* problem = nullptr;
};

}  // namespace

Status saveSnapshot(const SemanticTsdfMap& map, const char* path) noexcept {
  char tmp[4096];
  if (std::snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, static_cast<long>(::getpid())) >=
      static_cast<int>(sizeof tmp))
    return {StatusCode::kInvalidArgument, "snapshot: path too long"};
  Fd fd(::open(tmp, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
  if (fd.get() < 0) return {StatusCode::kIoError, "snapshot: cannot create the temporary file"};

  const std::size_t nv = static_cast<std::size_t>(map.voxelsPerBlock());
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.version = kSnapshotVersion;
  h.header_bytes = kHeaderBytes;
  h.voxel_size_m = map.config().voxel_size_m;
  h.block_voxels = static_cast<std::uint32_t>(map.blockVoxels());
  h.tsdf_bytes = sizeof(TsdfVoxel);
  h.label_bytes = sizeof(LabelVoxel);
  h.block_count = map.stats().blocks_in_use;
  h.truncation_m = static_cast<double>(map.truncation());

  // The writer's 64 KiB buffer lives on this stack frame, not the heap.
  Writer writer(fd.get());
  Writer* w = &writer;
  bool ok = w->write(&h, sizeof h);
  map.forEachBlock([&](std::uint32_t slot) {
    if (!ok) return;
    const BlockHeader& bh = map.header(slot);
    const std::int32_t idx[4] = {bh.index.x, bh.index.y, bh.index.z, 0};
    ok = w->write(idx, sizeof idx) && w->write(bh.classes.data(), sizeof(std::uint64_t) * 2) &&
         w->write(map.tsdfBlock(slot), nv * sizeof(TsdfVoxel)) &&
         w->write(map.labelBlock(slot), nv * sizeof(LabelVoxel));
  });
  const std::uint64_t sum = w->checksum();
  ok = ok && w->write(&sum, sizeof sum) && w->flush();
  ok = ok && ::fsync(fd.get()) == 0;
  ok = (::close(fd.release()) == 0) && ok;
  if (!ok) {
    ::unlink(tmp);
    return {StatusCode::kIoError, "snapshot: writing the temporary file failed"};
  }
  if (::rename(tmp, path) != 0) {
    ::unlink(tmp);
    return {StatusCode::kIoError, "snapshot: rename into place failed"};
  }
  // Make the rename itself durable.
  char dir[4096];
  std::snprintf(dir, sizeof dir, "%s", path);
  char* slash = std::strrchr(dir, '/');
  if (slash == nullptr)
    std::snprintf(dir, sizeof dir, ".");
  else if (slash == dir)
    dir[1] = '\0';
  else
    *slash = '\0';
  Fd dfd(::open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (dfd.get() >= 0) (void)::fsync(dfd.get());
  return Status::ok();
}

Status loadSnapshot(const char* path, SemanticTsdfMap& map) noexcept {
  Fd fd(::open(path, O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) {
    return errno == ENOENT ? Status(StatusCode::kNotFound, "snapshot: file not found")
                           : Status(StatusCode::kIoError, "snapshot: cannot open the file");
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) return {StatusCode::kIoError, "snapshot: cannot stat the file"};
  const auto file_size = static_cast<std::uint64_t>(st.st_size);
  Header h{};
  if (file_size < sizeof h + sizeof(std::uint64_t) || !readFully(fd.get(), &h, sizeof h))
    return {StatusCode::kCorrupt, "snapshot: truncated header"};
  if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0)
    return {StatusCode::kCorrupt, "snapshot: not a snbv map snapshot"};
  if (h.version != kSnapshotVersion) return {StatusCode::kInvalidArgument, "snapshot: unsupported version"};
  if (h.header_bytes != kHeaderBytes || h.tsdf_bytes != sizeof(TsdfVoxel) ||
      h.label_bytes != sizeof(LabelVoxel))
    return {StatusCode::kCorrupt, "snapshot: header sizes do not match this build"};
  if (h.voxel_size_m != map.config().voxel_size_m ||
      h.block_voxels != static_cast<std::uint32_t>(map.blockVoxels()))
    return {StatusCode::kInvalidArgument, "snapshot: voxel size or block size differs from the map's config"};
  const std::size_t nv = static_cast<std::size_t>(map.voxelsPerBlock());
  const std::uint64_t block_bytes = kBlockHeaderBytes + nv * (sizeof(TsdfVoxel) + sizeof(LabelVoxel));
  if (h.block_count > (file_size - sizeof h) / block_bytes ||
      file_size != sizeof h + h.block_count * block_bytes + sizeof(std::uint64_t))
    return {StatusCode::kCorrupt, "snapshot: file size does not match its block count (truncated?)"};
  if (h.block_count > map.slotCapacity())
    return {StatusCode::kResourceExhausted, "snapshot: more blocks than the map's pool holds"};

  if (std::fabs(h.truncation_m - static_cast<double>(map.truncation())) >
      1e-6 * static_cast<double>(map.truncation()))
    return {StatusCode::kInvalidArgument, "snapshot: truncation distance differs from the map's config"};

  // Pass 1: checksum and meaning of every block before anything in the map changes.
  unsigned char buf[1 << 16];
  {
    Fnv sum;
    sum.add(&h, sizeof h);
    BlockCheck check(map.truncation());
    for (std::uint64_t b = 0; b < h.block_count; ++b) {
      unsigned char head[kBlockHeaderBytes];
      if (!readFully(fd.get(), head, sizeof head)) return {StatusCode::kIoError, "snapshot: read failed"};
      sum.add(head, sizeof head);
      if (!check.header(head)) return {StatusCode::kCorrupt, check.problem};
      for (int layer = 0; layer < 2; ++layer) {
        const std::size_t voxel_bytes = layer == 0 ? sizeof(TsdfVoxel) : sizeof(LabelVoxel);
        std::size_t left = nv * voxel_bytes;
        while (left > 0) {
          const std::size_t k =
              left < sizeof buf ? left : sizeof buf;  // whole voxels: buf is a multiple of 8
          if (!readFully(fd.get(), buf, k)) return {StatusCode::kIoError, "snapshot: read failed"};
          sum.add(buf, k);
          if (!(layer == 0 ? check.tsdf(buf, k / voxel_bytes) : check.labels(buf, k / voxel_bytes)))
            return {StatusCode::kCorrupt, check.problem};
          left -= k;
        }
      }
    }
    std::uint64_t stored = 0;
    if (!readFully(fd.get(), &stored, sizeof stored)) return {StatusCode::kIoError, "snapshot: read failed"};
    if (stored != sum.h) return {StatusCode::kCorrupt, "snapshot: checksum mismatch"};
  }
  // Pass 2: load. Blocks must be distinct and on the grid (checked before clearing).
  if (::lseek(fd.get(), static_cast<off_t>(sizeof h), SEEK_SET) < 0)
    return {StatusCode::kIoError, "snapshot: seek failed"};
  map.clear();
  const Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  for (std::uint64_t b = 0; b < h.block_count; ++b) {
    std::int32_t idx[4];
    std::uint64_t classes[2];
    if (!readFully(fd.get(), idx, sizeof idx) || !readFully(fd.get(), classes, sizeof classes)) {
      map.clear();
      return {StatusCode::kIoError, "snapshot: read failed"};
    }
    const GridIndex g{idx[0], idx[1], idx[2]};
    bool created = false;
    const std::uint32_t slot = map.allocateBlock(g, origin, &created);
    if (slot == kNoSlot || !created) {
      map.clear();
      return {StatusCode::kCorrupt, "snapshot: duplicate or off-grid block (map cleared)"};
    }
    BlockHeader& bh = map.header(slot);
    bh.classes = {classes[0], classes[1]};
    if (!readFully(fd.get(), map.tsdfBlock(slot), nv * sizeof(TsdfVoxel)) ||
        !readFully(fd.get(), map.labelBlock(slot), nv * sizeof(LabelVoxel))) {
      map.clear();
      return {StatusCode::kIoError, "snapshot: read failed (map cleared)"};
    }
  }
  return Status::ok();
}

}  // namespace snbv::mapping
