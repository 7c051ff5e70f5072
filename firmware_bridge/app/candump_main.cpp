// snbv_candump: decode a can-utils `candump -L` log (stdin) into one JSON object per
// DroneCAN transfer and per MAVLink message inside tunnels (stdout). Bad lines are
// reported on stderr with their line number and counted; they never stop the tool. Lines
// are read into a fixed buffer: one longer than 4096 bytes is skipped and counted.
//   candump -L can0 | snbv_candump
//   snbv_candump < flight.log > flight.jsonl
#include <algorithm>
#include <cstdio>
#include <string>
#include <string_view>

#include "snbv/firmware_bridge/candump.hpp"
#include "snbv/version/cli.hpp"
#include "snbv/version/version.hpp"

namespace {

void printHelp() {
  std::printf(
      "usage: snbv_candump [--quiet] [--version] < candump-L.log\n"
      "Decodes DroneCAN transfers and tunnelled MAVLink 2 to JSON lines on stdout;\n"
      "bad lines go to stderr (--quiet: only the final summary).\n"
      "Exit status: 0 (bad lines are counted, not fatal), 64 bad command line.\n");
}

}  // namespace

int main(int argc, char** argv) {
  bool quiet = false;
  CLI::App app{"candump -L log to JSON lines", "snbv_candump"};
  app.add_flag("--quiet", quiet);
  if (const auto status = snbv::cli::parse(app, argc, argv, printHelp, "snbv_candump")) return *status;
  snbv::CandumpDecoder decoder;
  snbv::LineReader reader(stdin);
  std::string_view line;
  std::string out;
  std::string error;
  std::uint64_t number = 0;
  for (snbv::LineReader::Next r; (r = reader.next(line)) != snbv::LineReader::Next::kEnd;) {
    ++number;
    if (r == snbv::LineReader::Next::kTooLong) {
      decoder.skipLongLine();
      if (!quiet) {
        std::fprintf(stderr, "line %llu: longer than %zu bytes, skipped\n",
                     static_cast<unsigned long long>(number), snbv::LineReader::kMaxLineBytes);
      }
      continue;
    }
    out.clear();
    if (!decoder.feed(line, out, error) && !quiet) {
      std::fprintf(stderr, "line %llu: %s: %.*s\n", static_cast<unsigned long long>(number), error.c_str(),
                   static_cast<int>(std::min<std::size_t>(line.size(), 120)), line.data());
    }
    std::fwrite(out.data(), 1, out.size(), stdout);
  }
  std::fflush(stdout);
  std::fprintf(stderr, "snbv_candump: %s\n", decoder.summary().c_str());
  return 0;
}
