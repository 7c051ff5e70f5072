#pragma once
/// Logger that never allocates on the calling thread.
///
/// log() formats (printf-style, into a fixed-size record) straight into a slot of a
/// bounded multi-producer queue whose storage is allocated once at construction. A full
/// queue drops the message and counts it; an over-long message is truncated and counted.
/// drain() — from a low-priority thread, or at shutdown — hands the records to a sink
/// (a file descriptor by default), one line each:
///   `[    12.345678] W mapping: block pool full (4096 blocks)`
/// Any number of threads may log concurrently; one thread at a time may drain.

#include <atomic>
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>

#include "snbv/common/clock.hpp"

namespace snbv {

enum class LogLevel : std::uint8_t { kDebug = 0, kInfo = 1, kWarn = 2, kError = 3 };

[[nodiscard]] char levelLetter(LogLevel level) noexcept;

struct LogRecord {
  static constexpr std::size_t kComponentChars = 16;
  static constexpr std::size_t kTextChars = 224;
  TimePoint time{};
  LogLevel level = LogLevel::kInfo;
  char component[kComponentChars] = {};
  char text[kTextChars] = {};
};

/// Where drained records go. Called only from the draining thread.
class LogSink {
 public:
  virtual ~LogSink() = default;
  virtual void write(const LogRecord& record) noexcept = 0;
};

/// sd-daemon priority of a level, as journald reads it from a line's `<N>` prefix:
/// 3 error, 4 warning, 6 info, 7 debug (syslog(3) numbering).
[[nodiscard]] int journalPriority(LogLevel level) noexcept;

/// True when `fd` is connected to the systemd journal: JOURNAL_STREAM (set by systemd for
/// a service whose stdout/stderr go to the journal) holds "<device>:<inode>" in decimal,
/// and they match fstat(fd). False when the variable is absent or malformed, or `fd`
/// has been redirected elsewhere since (a child's stderr to a file, a pipe). No allocation.
[[nodiscard]] bool isJournalStream(int fd) noexcept;

/// Writes each record as one line with write(2) on a file descriptor (stderr by default).
/// When the descriptor is the journal's stream (isJournalStream, decided once here), every
/// line starts with its priority, `<4>[    12.345678] W mapping: ...`, so that
/// `journalctl -p warning` selects warnings and errors; otherwise lines carry no prefix.
class FdLogSink final : public LogSink {
 public:
  explicit FdLogSink(int fd = 2) noexcept : FdLogSink(fd, isJournalStream(fd)) {}
  FdLogSink(int fd, bool priority_prefix) noexcept : fd_(fd), priority_prefix_(priority_prefix) {}
  void write(const LogRecord& record) noexcept override;
  [[nodiscard]] bool priorityPrefix() const noexcept { return priority_prefix_; }

 private:
  int fd_;
  bool priority_prefix_;
};

struct LoggerStats {
  std::uint64_t logged = 0;     ///< records accepted
  std::uint64_t dropped = 0;    ///< records refused because the queue was full
  std::uint64_t truncated = 0;  ///< records whose text did not fit
  std::uint64_t filtered = 0;   ///< records below the level threshold
};

class Logger {
 public:
  /// Allocates `capacity` records (rounded up to a power of two) once.
  Logger(const Clock& clock, LogSink& sink, std::size_t capacity = 1024,
         LogLevel threshold = LogLevel::kInfo);
  Logger(const Logger&) = delete;
  Logger& operator=(const Logger&) = delete;
  ~Logger();

  /// Any thread. Never allocates, never blocks. Drops (and counts) when full.
  void log(LogLevel level, std::string_view component, const char* format, ...) noexcept
      __attribute__((format(printf, 4, 5)));
  void vlog(LogLevel level, std::string_view component, const char* format, std::va_list args) noexcept;

  /// Writes up to `max_records` queued records to the sink; returns how many.
  /// One draining thread at a time.
  std::size_t drain(std::size_t max_records = static_cast<std::size_t>(-1)) noexcept;

  void setThreshold(LogLevel level) noexcept { threshold_.store(level, std::memory_order_relaxed); }
  [[nodiscard]] LogLevel threshold() const noexcept { return threshold_.load(std::memory_order_relaxed); }
  [[nodiscard]] LoggerStats stats() const noexcept;

 private:
  struct Cell {
    std::atomic<std::size_t> sequence;
    LogRecord record;
  };

  const Clock& clock_;
  LogSink& sink_;
  const std::size_t capacity_;
  const std::size_t mask_;
  std::unique_ptr<Cell[]> cells_;
  std::atomic<LogLevel> threshold_;
  alignas(64) std::atomic<std::size_t> enqueue_pos_{0};
  alignas(64) std::size_t dequeue_pos_ = 0;
  std::atomic<std::uint64_t> logged_{0};
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<std::uint64_t> truncated_{0};
  std::atomic<std::uint64_t> filtered_{0};
};

}  // namespace snbv
