// MAVLink 2 codec: known answers derived independently of the codec, round trips, the
// stream parser under garbage/splits/corruption, ENU<->NED, and a fuzz loop (ASan).
#include "snbv/firmware_bridge/mavlink.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <vector>

#include "fuzz/decode_any.hpp"
#include "snbv/firmware_bridge/crc.hpp"
#include "snbv/firmware_bridge/ned.hpp"
#include "snbv/testing/allocation_counter.hpp"

namespace snbv::mavlink {
namespace {

// Reference CRC written from the X.25 / MCRF4XX definition (reflected poly 0x8408,
// init 0xFFFF), bit by bit, independent of the codec's mavlink-style byte update.
std::uint16_t referenceX25(const std::vector<std::uint8_t>& bytes) {
  std::uint16_t crc = 0xFFFF;
  for (std::uint8_t b : bytes) {
    crc ^= b;
    for (int i = 0; i < 8; ++i)
      crc = (crc & 1u) != 0 ? static_cast<std::uint16_t>((crc >> 1) ^ 0x8408u)
                            : static_cast<std::uint16_t>(crc >> 1);
  }
  return crc;
}

void putLe(std::vector<std::uint8_t>& v, std::uint32_t x, int n) {
  for (int i = 0; i < n; ++i) v.push_back(static_cast<std::uint8_t>(x >> (8 * i)));
}
void putFloat(std::vector<std::uint8_t>& v, float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  putLe(v, u, 4);
}

TEST(Mavlink, PublishedMavlink1HeartbeatChecksum) {
  // A HEARTBEAT frame published as a worked example (brucebotstudio.com, "Mavlink"):
  //   FE 09 4E 01 01 00 | 00 00 00 00 02 03 51 04 03 | 1C 7F
  // Its payload and checksum validate our field order, CRC_EXTRA (50) and CRC.
  const std::vector<std::uint8_t> published = {0xFE, 0x09, 0x4E, 0x01, 0x01, 0x00, 0x00, 0x00, 0x00,
                                               0x00, 0x02, 0x03, 0x51, 0x04, 0x03, 0x1C, 0x7F};
  Heartbeat hb;
  hb.type = 2;
  hb.autopilot = 3;
  hb.base_mode = 0x51;
  hb.system_status = 4;
  hb.mavlink_version = 3;
  std::uint8_t payload[kMaxPayload];
  ASSERT_EQ(pack(hb, payload), 9u);
  EXPECT_EQ(std::vector<std::uint8_t>(payload, payload + 9),
            std::vector<std::uint8_t>(published.begin() + 6, published.begin() + 15));
  std::uint16_t crc = crc16Mcrf4xx(published.data() + 1, 14);
  crc = crc16Mcrf4xxByte(messageInfo(Heartbeat::kId)->crc_extra, crc);
  EXPECT_EQ(crc, 0x7F1C);
}

TEST(Mavlink, SetPositionTargetFrameByHand) {
  // Expected bytes built here from the MAVLink 2 frame definition and common.xml's field
  // order (uint32 time_boot_ms, 11 floats, uint16 type_mask, then the uint8 fields),
  // with the bitwise reference CRC above: independent of pack()/encodeFrame().
  SetPositionTargetLocalNed m;
  m.time_boot_ms = 123456;
  m.x = 1.5f;
  m.y = -2.0f;
  m.z = -10.0f;
  m.vx = 0.5f;
  m.yaw = 1.0f;
  m.yaw_rate = 0.0f;  // trailing floats are not zero: the uint8 fields follow
  m.type_mask = kIgnoreAccel;
  m.target_system = 1;
  m.target_component = 1;
  m.coordinate_frame = kFrameLocalNed;

  std::vector<std::uint8_t> payload;
  putLe(payload, 123456, 4);
  for (float v : {1.5f, -2.0f, -10.0f, 0.5f, 0.f, 0.f, 0.f, 0.f, 0.f, 1.0f, 0.f}) putFloat(payload, v);
  putLe(payload, 0x01C0, 2);
  payload.push_back(1);
  payload.push_back(1);
  payload.push_back(1);
  ASSERT_EQ(payload.size(), 53u);
  std::vector<std::uint8_t> expect = {0xFD, 53, 0, 0, 7, 42, 191, 84, 0, 0};
  expect.insert(expect.end(), payload.begin(), payload.end());
  std::vector<std::uint8_t> crc_input(expect.begin() + 1, expect.end());
  crc_input.push_back(143);  // CRC_EXTRA of SET_POSITION_TARGET_LOCAL_NED
  putLe(expect, referenceX25(crc_input), 2);

  std::uint8_t buf[kMaxFrame];
  std::uint8_t pl[kMaxPayload];
  const std::size_t n = pack(m, pl);
  Header h;
  h.seq = 7;
  h.sysid = 42;
  h.compid = 191;
  h.msgid = SetPositionTargetLocalNed::kId;
  const std::size_t size = encodeFrame(h, pl, n, buf, sizeof buf);
  EXPECT_EQ(std::vector<std::uint8_t>(buf, buf + size), expect);
}

TEST(Mavlink, TrailingZerosAreTruncatedAndRestored) {
  // COMMAND_ACK accepted for arming, no extensions: 00 -> bytes 90 01 00 ... truncated to 2.
  CommandAck ack;
  ack.command = kCmdComponentArmDisarm;
  ack.result = kResultAccepted;
  Sender tx(1, 1);
  std::uint8_t buf[kMaxFrame];
  const std::size_t size = tx.write(ack, buf, sizeof buf);
  ASSERT_EQ(size, kHeaderSize + 2 + kChecksumSize);
  EXPECT_EQ(buf[1], 2);
  EXPECT_EQ(buf[10], 0x90);
  EXPECT_EQ(buf[11], 0x01);
  std::vector<std::uint8_t> crc_input(buf + 1, buf + 12);
  crc_input.push_back(143);  // CRC_EXTRA of COMMAND_ACK
  EXPECT_EQ(buf[12] | (buf[13] << 8), referenceX25(crc_input));

  Heartbeat zero;
  zero.mavlink_version = 0;
  EXPECT_EQ(tx.write(zero, buf, sizeof buf), kHeaderSize + 1 + kChecksumSize);  // one byte kept
  EXPECT_EQ(tx.nextSeq(), 2);

  Parser rx;
  std::uint8_t f1[kMaxFrame];
  ack.result_param2 = 0;
  const std::size_t n1 = Sender(1, 1).write(ack, f1, sizeof f1);
  rx.push(f1, n1);
  Frame fr;
  ASSERT_TRUE(rx.poll(fr));
  CommandAck back;
  back.progress = 99;
  back.target_system = 99;
  ASSERT_TRUE(unpack(fr, back));
  EXPECT_EQ(back.command, kCmdComponentArmDisarm);
  EXPECT_EQ(back.progress, 0);  // restored from the truncation
  EXPECT_EQ(back.target_system, 0);
}

template <typename M>
M roundTrip(const M& m) {
  Sender tx(3, 4);
  std::uint8_t buf[kMaxFrame];
  const std::size_t n = tx.write(m, buf, sizeof buf);
  EXPECT_GT(n, 0u);
  Parser rx;
  rx.push(buf, n);
  Frame f;
  M out{};
  EXPECT_TRUE(rx.poll(f));
  EXPECT_EQ(f.header.sysid, 3);
  EXPECT_EQ(f.header.compid, 4);
  EXPECT_TRUE(unpack(f, out));
  return out;
}

TEST(Mavlink, AllMessagesRoundTrip) {
  Heartbeat hb;
  hb.custom_mode = 4;
  hb.type = 2;
  hb.base_mode = kModeFlagSafetyArmed | kModeFlagCustomModeEnabled;
  EXPECT_EQ(roundTrip(hb).custom_mode, 4u);
  EXPECT_EQ(roundTrip(hb).base_mode, hb.base_mode);
  SysStatus ss;
  ss.voltage_battery_mv = 15800;
  ss.battery_remaining = 77;
  ss.errors_count[3] = 9;
  EXPECT_EQ(roundTrip(ss).voltage_battery_mv, 15800);
  EXPECT_EQ(roundTrip(ss).battery_remaining, 77);
  EXPECT_EQ(roundTrip(ss).errors_count[3], 9);
  CommandLong cl;
  cl.command = kCmdNavTakeoff;
  cl.param[6] = 5.0f;
  cl.target_system = 1;
  EXPECT_EQ(roundTrip(cl).param[6], 5.0f);
  EXPECT_EQ(roundTrip(cl).command, kCmdNavTakeoff);
  LocalPositionNed lp;
  lp.z = -3.25f;
  lp.vy = 1.0f;
  EXPECT_EQ(roundTrip(lp).z, -3.25f);
  EXPECT_EQ(roundTrip(lp).vy, 1.0f);
  AttitudeQuaternion aq;
  aq.q1 = 0.5f;
  aq.q4 = 0.5f;
  aq.yawspeed = 0.1f;
  EXPECT_EQ(roundTrip(aq).q4, 0.5f);
  EXPECT_EQ(roundTrip(aq).yawspeed, 0.1f);
  PositionTargetLocalNed pt;
  pt.yaw = 0.3f;
  pt.type_mask = kIgnoreAccel;
  EXPECT_EQ(roundTrip(pt).yaw, 0.3f);
  EXPECT_EQ(roundTrip(pt).coordinate_frame, kFrameLocalNed);
  StatusText st;
  st.severity = kSevCritical;
  std::strncpy(st.text.data(), "Failsafe: companion lost", st.text.size());
  EXPECT_STREQ(roundTrip(st).text.data(), "Failsafe: companion lost");
  EXPECT_EQ(roundTrip(st).severity, kSevCritical);
}

// n LOCAL_POSITION_NED frames (time_boot_ms = index), one vector each.
std::vector<std::vector<std::uint8_t>> frames(int n) {
  Sender tx(1, 1);
  std::vector<std::vector<std::uint8_t>> out;
  std::uint8_t buf[kMaxFrame];
  for (int i = 0; i < n; ++i) {
    LocalPositionNed lp;
    lp.time_boot_ms = static_cast<std::uint32_t>(i);
    lp.x = static_cast<float>(i) * 0.5f;
    lp.vz = -1.0f;
    const std::size_t k = tx.write(lp, buf, sizeof buf);
    out.emplace_back(buf, buf + k);
  }
  return out;
}
std::vector<std::uint8_t> stream(int n) {
  std::vector<std::uint8_t> out;
  for (const auto& f : frames(n)) out.insert(out.end(), f.begin(), f.end());
  return out;
}

TEST(MavlinkParser, ArbitraryChunkingAndGarbage) {
  std::mt19937 rng(3);
  // Garbage (including fake STX bytes) between frames.
  std::vector<std::uint8_t> noisy;
  for (const auto& f : frames(50)) {
    for (int g = 0; g < 7; ++g) noisy.push_back(g == 3 ? kStx : static_cast<std::uint8_t>(rng()));
    noisy.insert(noisy.end(), f.begin(), f.end());
  }
  Parser rx;
  std::vector<std::uint32_t> got;
  std::size_t pos = 0;
  while (pos < noisy.size()) {
    const std::size_t chunk = std::min<std::size_t>(1 + rng() % 120, noisy.size() - pos);
    rx.push(noisy.data() + pos, chunk);
    pos += chunk;
    Frame f;
    while (rx.poll(f)) {
      LocalPositionNed lp;
      ASSERT_TRUE(unpack(f, lp));
      got.push_back(lp.time_boot_ms);
    }
  }
  ASSERT_EQ(got.size(), 50u);
  for (std::uint32_t i = 0; i < 50; ++i) EXPECT_EQ(got[i], i);
  EXPECT_GT(rx.stats().garbage_bytes, 0u);
  EXPECT_EQ(rx.stats().seq_lost, 0u);
}

TEST(MavlinkParser, BadCrcAndLostFramesAreCounted) {
  auto fr = frames(10);
  fr[3][12] ^= 0x01;         // corrupt frame 3
  fr.erase(fr.begin() + 6);  // lose frame 6
  std::vector<std::uint8_t> bytes;
  for (const auto& x : fr) bytes.insert(bytes.end(), x.begin(), x.end());
  Parser rx;
  rx.push(bytes.data(), bytes.size());
  Frame f;
  int n = 0;
  while (rx.poll(f)) ++n;
  EXPECT_EQ(n, 8);
  EXPECT_EQ(rx.stats().bad_crc, 1u);
  EXPECT_EQ(rx.stats().seq_lost, 2u);  // frames 3 and 6 never delivered
}

TEST(MavlinkParser, NoAllocationPerFrame) {
  auto bytes = stream(100);
  Parser rx;
  Sender tx(1, 1);
  std::uint8_t buf[kMaxFrame];
  testing::AllocationCounter heap;
  int n = 0;
  for (std::size_t pos = 0; pos < bytes.size(); pos += 100) {
    rx.push(bytes.data() + pos, std::min<std::size_t>(100, bytes.size() - pos));
    Frame f;
    while (rx.poll(f)) ++n;
  }
  const std::size_t k = tx.write(SetPositionTargetLocalNed{}, buf, sizeof buf);
  const auto allocations = heap.count();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(n, 100);
  EXPECT_GT(k, 0u);
}

TEST(MavlinkFuzz, RandomAndMutatedStreamsNeverCrash) {
  std::mt19937 rng(99);
  auto valid = stream(40);
  Parser rx;
  std::uint64_t frames = 0;
  for (int iter = 0; iter < 5000; ++iter) {
    std::vector<std::uint8_t> chunk;
    const int mode = static_cast<int>(rng() % 3);
    const std::size_t len = 1 + rng() % 300;
    for (std::size_t i = 0; i < len; ++i) {
      std::uint8_t b = static_cast<std::uint8_t>(rng());
      if (mode == 1) b = valid[(static_cast<std::size_t>(iter) * 31 + i) % valid.size()];
      if (mode == 2 && rng() % 16 == 0) b = kStx;
      chunk.push_back(b);
    }
    if (mode == 1 && !chunk.empty())
      chunk[rng() % chunk.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    rx.push(chunk.data(), chunk.size());
    Frame f;
    while (rx.poll(f)) {
      ++frames;
      ASSERT_LE(f.len, kMaxPayload);
      (void)test_support::unpackAny(f);
    }
    ASSERT_LE(rx.buffered(), 1024u);
  }
  EXPECT_GT(frames, 0u);
  EXPECT_GT(rx.stats().bad_crc + rx.stats().garbage_bytes, 0u);
}

}  // namespace
}  // namespace snbv::mavlink

namespace snbv::ned {
namespace {

TEST(EnuNed, PositionsVelocitiesAndYaw) {
  const Eigen::Vector3d east_north_up(1.0, 2.0, 3.0);
  EXPECT_TRUE(fromEnu(east_north_up).isApprox(Eigen::Vector3d(2.0, 1.0, -3.0)));
  EXPECT_TRUE(toEnu(fromEnu(east_north_up)).isApprox(east_north_up));
  // Facing east in ENU (yaw 0) is heading 90 deg in NED; facing north (pi/2) is heading 0.
  EXPECT_NEAR(yawFromEnu(0.0), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(yawFromEnu(std::numbers::pi / 2), 0.0, 1e-12);
  EXPECT_NEAR(yawFromEnu(std::numbers::pi), -std::numbers::pi / 2, 1e-12);
  for (double y = -3.0; y < 3.0; y += 0.1) EXPECT_NEAR(wrapAngle(yawToEnu(yawFromEnu(y)) - y), 0.0, 1e-12);
  EXPECT_EQ(yawRateFromEnu(0.5), -0.5);  // CCW seen from above is negative about down
}

TEST(EnuNed, QuaternionsAgreeWithYawAndVectors) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Quaterniond q_W_B = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    const Eigen::Quaterniond q_N_F = attitudeFromEnu(q_W_B);
    // A body vector (FLU) mapped to the world must agree in both conventions.
    const Eigen::Vector3d b_flu(u(rng), u(rng), u(rng));
    const Eigen::Vector3d b_frd(b_flu.x(), -b_flu.y(), -b_flu.z());
    EXPECT_TRUE(fromEnu(q_W_B * b_flu).isApprox(q_N_F * b_frd, 1e-9));
    EXPECT_TRUE(attitudeToEnu(q_N_F).isApprox(q_W_B, 1e-9) ||
                attitudeToEnu(q_N_F).coeffs().isApprox(-q_W_B.coeffs(), 1e-9));
  }
  // Pure yaw: the quaternion's heading matches yawFromEnu.
  for (double yaw = -3.0; yaw < 3.0; yaw += 0.25) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    const Eigen::Vector3d fwd_ned = attitudeFromEnu(q) * Eigen::Vector3d::UnitX();
    EXPECT_NEAR(wrapAngle(std::atan2(fwd_ned.y(), fwd_ned.x()) - yawFromEnu(yaw)), 0.0, 1e-9);
  }
  EXPECT_TRUE(bodyRatesToFlu(bodyRatesFromFlu({1, 2, 3})).isApprox(Eigen::Vector3d(1, 2, 3)));
}

TEST(EnuNed, SetpointAndStateMessages) {
  Setpoint sp;
  sp.p_W = {10.0, 20.0, 5.0};
  sp.v_W = {1.0, 0.0, -0.5};
  sp.yaw_rad = 0.0;
  const auto m = toMavlink(sp, 1, 1);
  EXPECT_FLOAT_EQ(m.x, 20.0f);
  EXPECT_FLOAT_EQ(m.y, 10.0f);
  EXPECT_FLOAT_EQ(m.z, -5.0f);
  EXPECT_FLOAT_EQ(m.vx, 0.0f);
  EXPECT_FLOAT_EQ(m.vy, 1.0f);
  EXPECT_FLOAT_EQ(m.vz, 0.5f);
  EXPECT_NEAR(m.yaw, std::numbers::pi / 2, 1e-6);
  const Setpoint back = fromMavlink(m);
  EXPECT_TRUE(back.p_W.isApprox(sp.p_W, 1e-6));
  EXPECT_TRUE(back.v_W.isApprox(sp.v_W, 1e-6));
  EXPECT_NEAR(back.yaw_rad, 0.0, 1e-6);

  VehicleState s;
  s.p_W_B = {1, 2, 3};
  s.v_W = {0.1, 0.2, 0.3};
  s.q_W_B = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  s.omega_B = {0.01, 0.02, 0.03};
  const VehicleState r = fromMavlink(localPositionFromState(s), attitudeFromState(s));
  EXPECT_TRUE(r.p_W_B.isApprox(s.p_W_B, 1e-6));
  EXPECT_TRUE(r.v_W.isApprox(s.v_W, 1e-6));
  EXPECT_NEAR(r.q_W_B.angularDistance(s.q_W_B), 0.0, 1e-6);
  EXPECT_TRUE(r.omega_B.isApprox(s.omega_B, 1e-6));
}

}  // namespace
}  // namespace snbv::ned
