#pragma once
/// Decoder behind `snbv_candump`: reads can-utils `candump -L` lines
///   (1700000000.123456) can0 1401552A#D20400000000EFBEC3
///   (1700000000.223456) can0 123##1<hex data>        (CAN FD, flags nibble)
/// reassembles DroneCAN transfers (a passive monitor: every source and destination) and
/// writes each decoded transfer — and each MAVLink message carried in tunnel transfers —
/// as one JSON object per line. A bad line gives an error message (counted) and never
/// stops the decoder. A debugging tool: it allocates (std::string), it is not a hot path.

#include <array>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

#include "snbv/firmware_bridge/can_frame.hpp"
#include "snbv/firmware_bridge/dronecan.hpp"
#include "snbv/firmware_bridge/mavlink.hpp"

namespace snbv {

struct CandumpStats {
  std::uint64_t lines = 0;
  std::uint64_t bad_lines = 0;
  std::uint64_t frames = 0;
  std::uint64_t transfers = 0;
  std::uint64_t mavlink = 0;
  std::uint64_t unknown_types = 0;   ///< start frames of DroneCAN types we cannot decode
  std::uint64_t frames_dropped = 0;  ///< by the reassembler (see dronecan::RxStats)
  std::uint64_t long_lines = 0;      ///< lines above LineReader::kMaxLineBytes, skipped (also bad_lines)
};

/// Reads a stream line by line in one fixed buffer: a line longer than kMaxLineBytes
/// (a candump -L line of a CAN FD frame is below 170 bytes) is skipped to its end and
/// reported as such, so memory stays fixed whatever the input and the lines after it
/// are read as usual. Not thread-safe; one reader per stream.
class LineReader {
 public:
  static constexpr std::size_t kMaxLineBytes = 4096;
  enum class Next : std::uint8_t { kLine, kTooLong, kEnd };

  explicit LineReader(std::FILE* in) noexcept : in_(in) {}
  /// kLine: `line` holds the next line without its '\n' (valid until the next call);
  /// kTooLong: a line was skipped; kEnd: end of input (or a read error).
  Next next(std::string_view& line) noexcept;

 private:
  std::FILE* in_;
  char buf_[kMaxLineBytes + 2] = {};
};

/// Parses one candump -L line into a frame and its time stamp text; false with `error`
/// set for a malformed line.
[[nodiscard]] bool parseCandumpLine(std::string_view line, CanFrame& frame, std::string& stamp_text,
                                    std::string& iface, std::string& error);

class CandumpDecoder {
 public:
  CandumpDecoder();
  /// Decodes one line; appends zero or more JSON lines (each ending in '\n') to `out`.
  /// Returns false (and sets `error`) for a bad line; empty lines are ignored.
  bool feed(std::string_view line, std::string& out, std::string& error);
  [[nodiscard]] const CandumpStats& stats() const noexcept { return stats_; }
  [[nodiscard]] const dronecan::RxStats& rxStats() const noexcept { return rx_.stats(); }
  /// Counts a line the reader skipped as too long (a bad line).
  void skipLongLine() noexcept {
    ++stats_.lines;
    ++stats_.bad_lines;
    ++stats_.long_lines;
  }
  /// One JSON object summing up the counters.
  [[nodiscard]] std::string summary() const;

 private:
  struct Stream {
    bool used = false;
    std::uint8_t from = 0;
    std::uint8_t to = 0;
    mavlink::Parser parser;
  };
  mavlink::Parser& streamFor(std::uint8_t from, std::uint8_t to);

  dronecan::Reassembler rx_;
  std::unique_ptr<std::array<Stream, 32>> streams_;
  CandumpStats stats_{};
};

}  // namespace snbv
