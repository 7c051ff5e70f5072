// snbv_candump: the executable on a small log file, the decoder on generated traffic,
// and random/mutated lines (never fatal, never out of bounds).
#include "snbv/firmware_bridge/candump.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "snbv/firmware_bridge/dronecan_types.hpp"
#include "snbv/firmware_bridge/mavlink.hpp"
#include "temp_dir.hpp"

namespace snbv {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Structural JSON check for our one-line objects: balanced braces outside strings,
// properly closed strings, no NaN/inf tokens.
bool looksLikeJsonObject(const std::string& l) {
  if (l.empty() || l.front() != '{' || l.back() != '}') return false;
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < l.size(); ++i) {
    const char c = l[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"')
      in_string = true;
    else if (c == '{')
      ++depth;
    else if (c == '}')
      --depth;
    if (depth < 0) return false;
  }
  return depth == 0 && !in_string && l.find("nan") == std::string::npos && l.find("inf") == std::string::npos;
}

TEST(Candump, ExecutableDecodesTheSampleLogAndReportsBadLines) {
  testing::TempDir dir;
  const std::string err = dir.file("stderr.txt");
  const std::string cmd = std::string(SNBV_CANDUMP_EXE) + " < " + SNBV_SOURCE_DIR +
                          "/tests/firmware_bridge/data/candump_sample.log 2> " + err;
  FILE* p = ::popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int rc = ::pclose(p);
  EXPECT_EQ(rc, 0);  // bad lines are never fatal
  const auto got = lines(out);
  for (const auto& l : got) EXPECT_TRUE(looksLikeJsonObject(l)) << l;
  ASSERT_EQ(got.size(), 4u) << out;  // NodeStatus, Targetted, GetNodeInfo request, unknown type
  EXPECT_NE(got[0].find("\"type\":\"uavcan.protocol.NodeStatus\""), std::string::npos);
  EXPECT_NE(got[0].find("\"source\":42"), std::string::npos);
  EXPECT_NE(got[0].find("\"uptime_sec\":1234"), std::string::npos);
  EXPECT_NE(got[0].find("\"vendor_specific_status_code\":48879"), std::string::npos);
  EXPECT_NE(got[0].find("\"t\":1700000000.100000"), std::string::npos);
  // The Targetted vector of CAN.md, reassembled despite a bad line and a stray frame.
  EXPECT_NE(got[1].find("\"type\":\"uavcan.tunnel.Targetted\""), std::string::npos);
  EXPECT_NE(got[1].find("\"target_node\":10"), std::string::npos);
  EXPECT_NE(got[1].find("\"serial_id\":-1"), std::string::npos);
  EXPECT_NE(got[1].find("\"buffer_len\":12"), std::string::npos);
  EXPECT_NE(got[1].find("\"transfer_id\":7"), std::string::npos);
  EXPECT_NE(got[2].find("\"kind\":\"request\""), std::string::npos);
  EXPECT_NE(got[2].find("\"destination\":42"), std::string::npos);
  EXPECT_NE(got[3].find("\"type\":null"), std::string::npos);  // ESC command: unknown to us
  EXPECT_NE(got[3].find("\"type_id\":1030"), std::string::npos);
  const std::string e = readFile(err);
  EXPECT_NE(e.find("line 3:"), std::string::npos) << e;
  EXPECT_NE(e.find("line 4:"), std::string::npos) << e;
  EXPECT_NE(e.find("line 9:"), std::string::npos) << e;
  EXPECT_NE(e.find("line 10:"), std::string::npos) << e;
  EXPECT_NE(e.find("line 12:"), std::string::npos) << e;
  EXPECT_NE(e.find("\"bad_lines\":5"), std::string::npos) << e;  // the error frame (line 13) is no transfer
}

// Issue 16: one line of many megabytes used to be read whole (memory grew with it) and,
// at 1 GB, the tool exited with "lines": 0 and lost every good line after it.
TEST(Candump, OverlongLinesAreCountedSkippedAndTheRestIsDecoded) {
  testing::TempDir dir;
  const std::string log = dir.file("long.log");
  const std::string sample =
      readFile(std::string(SNBV_SOURCE_DIR) + "/tests/firmware_bridge/data/candump_sample.log");
  {
    std::ofstream f(log, std::ios::binary);
    f << std::string(64u << 20, 'A') << "\n";  // 64 MiB without an end
    f << sample;
    f << std::string(LineReader::kMaxLineBytes + 1, '0');  // the last line, too long, without '\n'
  }
  const std::string err = dir.file("stderr.txt");
  const std::string cmd = std::string(SNBV_CANDUMP_EXE) + " < " + log + " 2> " + err;
  FILE* p = ::popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  EXPECT_EQ(::pclose(p), 0);
  EXPECT_EQ(lines(out).size(), 4u) << out;  // every transfer of the sample, as without the long lines
  const std::string e = readFile(err);
  EXPECT_NE(e.find("line 1: longer than 4096 bytes, skipped"), std::string::npos) << e.substr(0, 500);
  EXPECT_NE(e.find("\"long_lines\":2"), std::string::npos) << e.substr(0, 500);
  EXPECT_NE(e.find("\"bad_lines\":7"), std::string::npos) << e.substr(0, 500);  // the sample's 5 + 2
}

TEST(Candump, LineReaderTakesLinesUpToTheLimit) {
  std::string text = std::string(LineReader::kMaxLineBytes, 'x') + "\n" +
                     std::string(LineReader::kMaxLineBytes + 1, 'y') + "\nlast";
  FILE* f = ::fmemopen(text.data(), text.size(), "r");
  ASSERT_NE(f, nullptr);
  LineReader reader(f);
  std::string_view line;
  ASSERT_EQ(reader.next(line), LineReader::Next::kLine);
  EXPECT_EQ(line.size(), LineReader::kMaxLineBytes);
  EXPECT_EQ(reader.next(line), LineReader::Next::kTooLong);
  ASSERT_EQ(reader.next(line), LineReader::Next::kLine);
  EXPECT_EQ(line, "last");
  EXPECT_EQ(reader.next(line), LineReader::Next::kEnd);
  std::fclose(f);
}

std::string toCandump(const CanFrame& f, double t) {
  char head[64];
  std::snprintf(head, sizeof head, "(%.6f) can0 %08X#", t, f.id);
  std::string s = head;
  for (std::size_t i = 0; i < f.len; ++i) {
    char b[3];
    std::snprintf(b, sizeof b, "%02X", f.data[i]);
    s += b;
  }
  return s;
}

TEST(Candump, MavlinkInsideTunnelsIsDecoded) {
  // A SET_POSITION_TARGET_LOCAL_NED from node 42 to node 10, split in two tunnel transfers
  // (the parser reassembles the stream across them).
  mavlink::Sender tx(1, 191);
  mavlink::SetPositionTargetLocalNed sp;
  sp.x = 12.5f;
  sp.z = -3.0f;
  sp.target_system = 1;
  sp.target_component = 1;
  std::uint8_t bytes[mavlink::kMaxFrame];
  const std::size_t n = tx.write(sp, bytes, sizeof bytes);
  std::vector<std::string> log;
  std::size_t pos = 0;
  std::uint8_t tid = 0;
  double t = 1.0;
  for (std::size_t chunk : {std::size_t{20}, n - 20}) {
    dronecan::Targetted tg;
    tg.target_node = 10;
    tg.buffer_len = static_cast<std::uint8_t>(chunk);
    std::copy(bytes + pos, bytes + pos + chunk, tg.buffer.begin());
    pos += chunk;
    std::uint8_t payload[dronecan::Targetted::kMaxSize];
    const std::size_t pn = encode(tg, payload, sizeof payload);
    CanFrame frames[32];
    const std::size_t k =
        dronecan::encodeTransfer({dronecan::TransferKind::kMessage, 24, 3001, 42, 0, tid++, 0},
                                 dronecan::Targetted::kSignature, payload, pn, frames, 32);
    for (std::size_t i = 0; i < k; ++i) log.push_back(toCandump(frames[i], t += 0.0001));
  }
  CandumpDecoder d;
  std::string out;
  std::string error;
  for (const auto& l : log) ASSERT_TRUE(d.feed(l, out, error)) << error;
  const auto got = lines(out);
  ASSERT_EQ(got.size(), 3u) << out;  // two transfers, one MAVLink message
  for (const auto& l : got) EXPECT_TRUE(looksLikeJsonObject(l)) << l;
  EXPECT_NE(got[2].find("\"mavlink\":\"SET_POSITION_TARGET_LOCAL_NED\""), std::string::npos) << got[2];
  EXPECT_NE(got[2].find("\"x\":12.5"), std::string::npos);
  EXPECT_NE(got[2].find("\"z\":-3"), std::string::npos);
  EXPECT_NE(got[2].find("\"compid\":191"), std::string::npos);
  EXPECT_NE(got[2].find("\"from_node\":42"), std::string::npos);
  EXPECT_EQ(d.stats().mavlink, 1u);
}

// Issue 15 point 7. ArduPilot's tunnel says protocol UNDEFINED (255) (AP_DroneCAN_serial.cpp);
// the decoder reads MAVLink from it as from protocol 1, prints every field of each message
// it knows (SYS_STATUS extensions included) and the buffer bytes of every transfer.
std::vector<std::string> tunnelLog(std::uint8_t protocol, const std::uint8_t* bytes, std::size_t n,
                                   std::uint8_t tid) {
  std::vector<std::string> log;
  dronecan::Targetted tg;
  tg.protocol = protocol;
  tg.target_node = 42;
  tg.serial_id = 0;
  tg.options = 1;
  tg.baudrate = 115200;
  tg.buffer_len = static_cast<std::uint8_t>(n);
  std::copy(bytes, bytes + n, tg.buffer.begin());
  std::uint8_t payload[dronecan::Targetted::kMaxSize];
  const std::size_t pn = encode(tg, payload, sizeof payload);
  CanFrame frames[32];
  const std::size_t k = dronecan::encodeTransfer({dronecan::TransferKind::kMessage, 24, 3001, 10, 0, tid, 0},
                                                 dronecan::Targetted::kSignature, payload, pn, frames, 32);
  double t = 2.0 + tid;
  for (std::size_t i = 0; i < k; ++i) log.push_back(toCandump(frames[i], t += 0.0001));
  return log;
}

TEST(Candump, Issue15TunnelProtocol255And1EveryFieldAndTheBufferBytes) {
  mavlink::Sender tx(1, 1);
  mavlink::SysStatus ss;
  ss.sensors_present = 7;
  ss.errors_count = {11, 12, 13, 14};
  ss.sensors_present_extended = 0x01020304u;
  ss.sensors_enabled_extended = 5;
  ss.sensors_health_extended = 6;
  std::uint8_t bytes[mavlink::kMaxFrame];
  const std::size_t n = tx.write(ss, bytes, sizeof bytes);
  mavlink::AttitudeQuaternion aq;
  aq.repr_offset_q = {0.5f, 0, 0, 0};
  std::uint8_t bytes2[mavlink::kMaxFrame];
  const std::size_t n2 = tx.write(aq, bytes2, sizeof bytes2);
  CandumpDecoder d;
  std::string out;
  std::string error;
  for (const auto& l : tunnelLog(255, bytes, n, 1)) ASSERT_TRUE(d.feed(l, out, error)) << error;
  for (const auto& l : tunnelLog(1, bytes2, n2, 2)) ASSERT_TRUE(d.feed(l, out, error)) << error;
  const std::uint8_t gps[] = {0xb5, 0x62, 0x01, 0x07};  // not MAVLink: bytes shown all the same
  for (const auto& l : tunnelLog(3, gps, sizeof gps, 3)) ASSERT_TRUE(d.feed(l, out, error)) << error;
  const auto got = lines(out);
  ASSERT_EQ(got.size(), 5u) << out;  // 3 transfers, 2 MAVLink messages
  for (const auto& l : got) EXPECT_TRUE(looksLikeJsonObject(l)) << l;
  EXPECT_NE(got[0].find("\"protocol\":255"), std::string::npos) << got[0];
  EXPECT_NE(got[0].find("\"serial_id\":0"), std::string::npos);
  EXPECT_NE(got[0].find("\"options\":1"), std::string::npos);
  EXPECT_NE(got[0].find("\"baudrate\":115200"), std::string::npos);
  std::string hex;
  for (std::size_t i = 0; i < n; ++i) {
    char b[3];
    std::snprintf(b, sizeof b, "%02x", bytes[i]);
    hex += b;
  }
  EXPECT_NE(got[0].find("\"buffer\":\"" + hex + "\""), std::string::npos) << got[0];
  EXPECT_NE(got[1].find("\"mavlink\":\"SYS_STATUS\""), std::string::npos) << got[1];
  for (const char* field : {"\"errors_count1\":11", "\"errors_count2\":12", "\"errors_count3\":13",
                            "\"errors_count4\":14", "\"sensors_present_extended\":16909060",
                            "\"sensors_enabled_extended\":5", "\"sensors_health_extended\":6"}) {
    EXPECT_NE(got[1].find(field), std::string::npos) << field << " in " << got[1];
  }
  EXPECT_NE(got[2].find("\"protocol\":1"), std::string::npos) << got[2];
  EXPECT_NE(got[3].find("\"mavlink\":\"ATTITUDE_QUATERNION\""), std::string::npos) << got[3];
  EXPECT_NE(got[3].find("\"repr_offset_q1\":0.5"), std::string::npos) << got[3];
  EXPECT_NE(got[4].find("\"protocol\":3"), std::string::npos) << got[4];
  EXPECT_NE(got[4].find("\"buffer\":\"b5620107\""), std::string::npos) << got[4];
  EXPECT_EQ(d.stats().mavlink, 2u);
}

TEST(CandumpFuzz, RandomAndMutatedLinesNeverCrash) {
  std::mt19937 rng(77);
  const std::string base[] = {"(1700000000.100000) can0 1401552A#D20400000000EFBEC3",
                              "(1700000000.110000) can0 180BB92A#18080115F0000087",
                              "(1700000000.110100) can0 180BB92A#0000010203040527",
                              "(1700000000.110200) can0 180BB92A#060708090A0B47",
                              "(1.5) vcan0 123##1" + std::string(128, 'A'),
                              "(2.0) can0 7FF#R"};
  const char alphabet[] = "0123456789ABCDEFabcdef#(). Rrxz-\t";
  CandumpDecoder d;
  std::string out;
  std::string error;
  std::uint64_t ok = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string l = base[rng() % std::size(base)];
    const int edits = static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !l.empty(); ++e) {
      const std::size_t at = rng() % l.size();
      switch (rng() % 3) {
        case 0: l[at] = alphabet[rng() % (sizeof alphabet - 1)]; break;
        case 1: l.erase(at, 1 + rng() % 5); break;
        default: l.insert(at, 1, static_cast<char>(rng() % 256)); break;
      }
    }
    out.clear();
    if (d.feed(l, out, error)) ++ok;
    for (const auto& j : lines(out)) ASSERT_TRUE(looksLikeJsonObject(j)) << j;
  }
  EXPECT_GT(ok, 0u);
  EXPECT_GT(d.stats().bad_lines, 0u);
}

}  // namespace
}  // namespace snbv
