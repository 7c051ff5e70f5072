#include "snbv/common/logger.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace snbv {

char levelLetter(LogLevel level) noexcept {
  switch (level) {
    case LogLevel::kDebug: return 'D';
    case LogLevel::kInfo: return 'I';
    case LogLevel::kWarn: return 'W';
    case LogLevel::kError: return 'E';
  }
  return '?';
}

int journalPriority(LogLevel level) noexcept {
  switch (level) {
    case LogLevel::kDebug: return 7;
    case LogLevel::kInfo: return 6;
    case LogLevel::kWarn: return 4;
    case LogLevel::kError: return 3;
  }
  return 6;
}

namespace {
// Parses a decimal unsigned integer ending at `end` (exclusive); false on anything else.
bool parseDecimal(const char* begin, const char* end, unsigned long long& out) noexcept {
  if (begin == end) return false;
  unsigned long long v = 0;
  for (const char* p = begin; p != end; ++p) {
    if (*p < '0' || *p > '9') return false;
    const auto digit = static_cast<unsigned long long>(*p - '0');
    if (v > (~0ULL - digit) / 10) return false;  // overflow
    v = v * 10 + digit;
  }
  out = v;
  return true;
}
}  // namespace

bool isJournalStream(int fd) noexcept {
  const char* env = std::getenv("JOURNAL_STREAM");
  if (env == nullptr) return false;
  const char* colon = std::strchr(env, ':');
  if (colon == nullptr) return false;
  unsigned long long dev = 0;
  unsigned long long ino = 0;
  if (!parseDecimal(env, colon, dev) || !parseDecimal(colon + 1, colon + std::strlen(colon), ino))
    return false;
  struct stat st {};
  if (::fstat(fd, &st) != 0) return false;
  return static_cast<unsigned long long>(st.st_dev) == dev &&
         static_cast<unsigned long long>(st.st_ino) == ino;
}

void FdLogSink::write(const LogRecord& record) noexcept {
  char line[LogRecord::kTextChars + LogRecord::kComponentChars + 52];
  char prefix[4] = {};
  if (priority_prefix_) {
    prefix[0] = '<';
    prefix[1] = static_cast<char>('0' + journalPriority(record.level));
    prefix[2] = '>';
  }
  const int n = std::snprintf(line, sizeof line, "%s[%13.6f] %c %s: %s\n", prefix, toSeconds(record.time),
                              levelLetter(record.level), record.component, record.text);
  if (n <= 0) return;
  std::size_t len = std::min(static_cast<std::size_t>(n), sizeof line - 1);
  const char* p = line;
  while (len > 0) {
    const ssize_t w = ::write(fd_, p, len);
    if (w <= 0) return;  // nowhere to report a failing log sink; give up on this line
    p += w;
    len -= static_cast<std::size_t>(w);
  }
}

namespace {
std::size_t roundUpPow2(std::size_t n) {
  std::size_t c = 2;
  while (c < n) c <<= 1;
  return c;
}
}  // namespace

Logger::Logger(const Clock& clock, LogSink& sink, std::size_t capacity, LogLevel threshold)
    : clock_(clock),
      sink_(sink),
      capacity_(roundUpPow2(capacity)),
      mask_(capacity_ - 1),
      cells_(std::make_unique<Cell[]>(capacity_)),
      threshold_(threshold) {
  for (std::size_t i = 0; i < capacity_; ++i) cells_[i].sequence.store(i, std::memory_order_relaxed);
}

Logger::~Logger() {
  drain();
}

void Logger::log(LogLevel level, std::string_view component, const char* format, ...) noexcept {
  std::va_list args;
  va_start(args, format);
  vlog(level, component, format, args);
  va_end(args);
}

void Logger::vlog(LogLevel level, std::string_view component, const char* format,
                  std::va_list args) noexcept {
  if (level < threshold_.load(std::memory_order_relaxed)) {
    filtered_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  // Bounded MPMC queue (D. Vyukov): claim a cell by CAS on the enqueue position, fill it
  // in place, publish it by bumping its sequence.
  Cell* cell = nullptr;
  std::size_t pos = enqueue_pos_.load(std::memory_order_relaxed);
  for (;;) {
    cell = &cells_[pos & mask_];
    const std::size_t seq = cell->sequence.load(std::memory_order_acquire);
    const auto diff = static_cast<std::ptrdiff_t>(seq) - static_cast<std::ptrdiff_t>(pos);
    if (diff == 0) {
      if (enqueue_pos_.compare_exchange_weak(pos, pos + 1, std::memory_order_relaxed)) break;
    } else if (diff < 0) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return;
    } else {
      pos = enqueue_pos_.load(std::memory_order_relaxed);
    }
  }
  LogRecord& r = cell->record;
  r.time = clock_.now();
  r.level = level;
  const std::size_t clen = std::min(component.size(), LogRecord::kComponentChars - 1);
  std::memcpy(r.component, component.data(), clen);
  r.component[clen] = '\0';
  const int n = std::vsnprintf(r.text, sizeof r.text, format, args);
  if (n < 0) {
    std::memcpy(r.text, "(format error)", sizeof "(format error)");
  } else if (static_cast<std::size_t>(n) >= sizeof r.text) {
    truncated_.fetch_add(1, std::memory_order_relaxed);
  }
  logged_.fetch_add(1, std::memory_order_relaxed);
  cell->sequence.store(pos + 1, std::memory_order_release);
}

std::size_t Logger::drain(std::size_t max_records) noexcept {
  std::size_t written = 0;
  while (written < max_records) {
    Cell& cell = cells_[dequeue_pos_ & mask_];
    const std::size_t seq = cell.sequence.load(std::memory_order_acquire);
    if (seq != dequeue_pos_ + 1) break;  // empty, or the producer is still filling it
    sink_.write(cell.record);
    cell.sequence.store(dequeue_pos_ + capacity_, std::memory_order_release);
    ++dequeue_pos_;
    ++written;
  }
  return written;
}

LoggerStats Logger::stats() const noexcept {
  return {logged_.load(std::memory_order_relaxed), dropped_.load(std::memory_order_relaxed),
          truncated_.load(std::memory_order_relaxed), filtered_.load(std::memory_order_relaxed)};
}

}  // namespace snbv
