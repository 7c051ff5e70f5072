// MAVLink over byte streams end to end: AutopilotLink <-> UDP on 127.0.0.1 or a pty pair
// (a UART) <-> EmulatedAutopilot <-> a kinematic vehicle double, in lockstep on a
// ManualClock (10 ms ticks). The PX4 profile's rules, each checked against the PX4 fact it
// models (firmware_bridge/README.md "PX4 offboard" lists them with their sources), the
// link's PX4 behaviour (a setpoint stream before and during OFFBOARD), ArduPilot's gating
// over UDP, garbage on the line, and no heap allocation per cycle on either transport.
#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <memory>
#include <string>

#include "fake_vehicle.hpp"
#include "snbv/firmware_bridge/autopilot_link.hpp"
#include "snbv/firmware_bridge/px4_mode.hpp"
#include "snbv/sim_autopilot/emulated_autopilot.hpp"
#include "snbv/testing/allocation_counter.hpp"
#include "snbv/testing/tick_runner.hpp"
#include "stream_pair.hpp"

namespace snbv {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using testing::FakeVehicle;
constexpr Duration kTick = milliseconds(10);

enum class Wire { kUdp, kSerial };

// Lockstep over a real byte stream. Over the pty the kernel hands bytes to the other end
// in its own time: after a side has written, the tick waits (poll(2), at most 20 ms real
// time) until the other end is readable, so the lockstep does not outrun the kernel.
struct StreamSil : ::testing::Test, snbv::testing::TickRunner<StreamSil> {
  ManualClock clock{TimePoint{seconds(100)}};
  std::unique_ptr<testing::UdpPair> udp;
  std::unique_ptr<testing::SerialPair> serial;
  LinkTransport* companion_end = nullptr;
  LinkTransport* autopilot_end = nullptr;
  LinkConfig link_config;
  sim::AutopilotConfig ap_config;
  FakeVehicle vehicle;
  std::unique_ptr<AutopilotLink> link;
  std::unique_ptr<sim::EmulatedAutopilot> ap;
  bool companion_runs = true;

  void open(Wire wire, AutopilotKind kind) {
    if (wire == Wire::kUdp) {
      udp = std::make_unique<testing::UdpPair>();
      ASSERT_TRUE(udp->opened);
      companion_end = udp->companion.get();
      autopilot_end = udp->autopilot.get();
    } else {
      serial = std::make_unique<testing::SerialPair>(921600);
      ASSERT_TRUE(serial->opened);
      companion_end = serial->companion.get();
      autopilot_end = serial->autopilot.get();
    }
    link_config.transport = wire == Wire::kUdp ? LinkTransportKind::kUdp : LinkTransportKind::kSerial;
    link_config.autopilot = kind;
    ap_config.profile =
        kind == AutopilotKind::kPx4 ? sim::AutopilotProfile::kPx4 : sim::AutopilotProfile::kArduPilot;
    link = std::make_unique<AutopilotLink>(link_config, *companion_end, clock);
    ap = std::make_unique<sim::EmulatedAutopilot>(ap_config, *autopilot_end, clock, vehicle);
  }

  void waitDelivered(std::uint64_t before, const LinkTransport& from, int to_fd) {
    if (serial == nullptr || from.stats().tx_bytes == before) return;
    pollfd pfd{to_fd, POLLIN, 0};
    (void)::poll(&pfd, 1, 20);
  }
  void tick() {
    if (companion_runs) {
      const auto before = companion_end->stats().tx_bytes;
      link->spinOnce();
      waitDelivered(before, *companion_end, serial ? serial->pty.master : -1);
    }
    const auto before = autopilot_end->stats().tx_bytes;
    ap->spinOnce();
    waitDelivered(before, *autopilot_end, serial ? serial->companion->fd() : -1);
    vehicle.step(toSeconds(kTick));
    clock.advance(kTick);
  }
  bool ackIs(std::uint16_t command, std::uint8_t result) {
    mavlink::CommandAck a;
    return link->lastAck(command, a) && a.result == result;
  }
  // PX4, airborne in POSCTL: arm (allowed in POSCTL), then OFFBOARD once the link's stream
  // has run for a second.
  void intoOffboard() {
    ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kStandby; }, seconds(2)));
    vehicle.s.p_W_B = {0.0, 0.0, 3.0};
    ASSERT_TRUE(link->setGuidedMode().isOk());  // DO_SET_MODE OFFBOARD needs no arming, only the signal
    run(milliseconds(100));
    ASSERT_TRUE(link->arm(true).isOk());
    ASSERT_TRUE(runUntil([&] { return ackIs(mavlink::kCmdComponentArmDisarm, mavlink::kResultAccepted); },
                         seconds(1)));
    run(seconds(1));
    ASSERT_TRUE(link->setGuidedMode().isOk());
    ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kUp; }, seconds(2)));
  }
};

struct UdpSil : StreamSil {};
struct SerialSil : StreamSil {};

// PX4 docs, flight_modes/offboard.md: "The vehicle must be already be receiving a stream of
// target setpoints (>2Hz) before this mode can be engaged"; v1.14+: "PX4 enables offboard
// control only after receiving the signal for more than a second". PX4's commander.cpp
// (handle_command, VEHICLE_CMD_DO_SET_MODE) answers a denied transition with
// VEHICLE_CMD_RESULT_TEMPORARILY_REJECTED.
TEST_F(UdpSil, Px4RefusesOffboardUntilSetpointsCameAbove2HzForASecond) {
  open(Wire::kUdp, AutopilotKind::kPx4);
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kStandby; }, seconds(2)));
  // The link streams from contact on: start over with an autopilot that has seen no
  // setpoint and a link that was silent for 1.5 s, and ask for OFFBOARD as soon as the link
  // is back in contact (its hold stream has run for well under a second).
  ap = std::make_unique<sim::EmulatedAutopilot>(ap_config, *autopilot_end, clock, vehicle);
  companion_runs = false;
  run(milliseconds(1500));
  companion_runs = true;
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kStandby; }, seconds(2)));
  EXPECT_FALSE(ap->offboardSignal(clock.now()));
  ASSERT_TRUE(link->setGuidedMode().isOk());
  run(milliseconds(50));
  EXPECT_TRUE(ackIs(mavlink::kCmdDoSetMode, mavlink::kResultTemporarilyRejected));
  EXPECT_EQ(ap->stats().offboard_refused, 1u);
  EXPECT_NE(px4::mainMode(link->autopilot().custom_mode), px4::kMainOffboard);
  run(seconds(1));  // the link's hold stream has now run for over a second
  ASSERT_TRUE(link->setGuidedMode().isOk());
  run(milliseconds(50));
  EXPECT_TRUE(ackIs(mavlink::kCmdDoSetMode, mavlink::kResultAccepted));
  EXPECT_TRUE(runUntil([&] { return px4::mainMode(link->autopilot().custom_mode) == px4::kMainOffboard; },
                       seconds(2)));
}

// The same rule with the stream too slow: 1.5 Hz (gaps of 0.67 s) is never a signal.
TEST_F(UdpSil, Px4RefusesOffboardWithASetpointStreamBelow2Hz) {
  open(Wire::kUdp, AutopilotKind::kPx4);
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kStandby; }, seconds(2)));
  companion_runs = false;
  run(seconds(2));
  mavlink::Sender raw(1, 191);
  mavlink::SetPositionTargetLocalNed sp;
  sp.target_system = 1;
  sp.target_component = 1;
  sp.type_mask = mavlink::kIgnoreVelocity | mavlink::kIgnoreAccel | mavlink::kIgnoreYawRate;
  std::uint8_t buf[mavlink::kMaxFrame];
  for (int i = 0; i < 6; ++i) {
    ASSERT_TRUE(companion_end->sendFrame(buf, raw.write(sp, buf, sizeof buf)).isOk());
    run(milliseconds(670));
  }
  EXPECT_FALSE(ap->offboardSignal(clock.now()));
  mavlink::CommandLong c;
  c.command = mavlink::kCmdDoSetMode;
  c.param[0] = mavlink::kModeFlagCustomModeEnabled;
  c.param[1] = px4::kMainOffboard;
  c.target_system = 1;
  c.target_component = 1;
  ASSERT_TRUE(companion_end->sendFrame(buf, raw.write(sp, buf, sizeof buf)).isOk());
  ASSERT_TRUE(companion_end->sendFrame(buf, raw.write(c, buf, sizeof buf)).isOk());
  run(milliseconds(30));
  EXPECT_EQ(ap->stats().offboard_refused, 1u);
  EXPECT_NE(ap->mode(), sim::CopterMode::kGuided);
}

// PX4 mavlink_main.cpp, MAVLINK_MODE_ONBOARD (MAV_1_MODE = Onboard): LOCAL_POSITION_NED at
// 30 Hz, ATTITUDE_QUATERNION at 50 Hz unasked, HEARTBEAT at 1 Hz; HEARTBEAT.autopilot is
// MAV_AUTOPILOT_PX4 and custom_mode holds main/sub mode (px4_custom_mode.h).
TEST_F(UdpSil, Px4StreamsLikeItsOnboardMavlinkModeUnasked) {
  open(Wire::kUdp, AutopilotKind::kPx4);
  link_config.heartbeat_request_hz = 0.0;
  companion_runs = false;  // nobody asks for anything
  testing::ByteSink sink;
  for (int i = 0; i < 200; ++i) {
    ap->spinOnce();
    companion_end->poll(sink, clock.now());
    clock.advance(kTick);
  }
  mavlink::Parser p;
  int pos = 0, att = 0, hb = 0;
  mavlink::Heartbeat last{};
  mavlink::Frame f;
  for (std::size_t i = 0; i < sink.data.size(); i += 256) {
    p.push(reinterpret_cast<const std::uint8_t*>(sink.data.data()) + i,
           std::min<std::size_t>(256, sink.data.size() - i));
    while (p.poll(f)) {
      pos += f.header.msgid == mavlink::LocalPositionNed::kId;
      att += f.header.msgid == mavlink::AttitudeQuaternion::kId;
      if (unpack(f, last)) ++hb;
    }
  }
  EXPECT_NEAR(pos, 60, 2);  // 2 s
  EXPECT_NEAR(att, 100, 2);
  EXPECT_NEAR(hb, 2, 1);
  EXPECT_EQ(last.autopilot, px4::kMavAutopilotPx4);
  EXPECT_EQ(px4::mainMode(last.custom_mode), px4::kMainManual);
  EXPECT_EQ(last.custom_mode & 0xFFFFu, 0u);  // the reserved half
}

// PX4 docs offboard.md: the vehicle "will exit the mode if target setpoints are not received
// at a rate of > 2Hz", after COM_OF_LOSS_T (default 1 s), taking the COM_OBL_RC_ACT action
// (0: Position mode), which HEARTBEAT's custom_mode then shows.
TEST_F(UdpSil, Px4LeavesOffboardForPositionModeWhenTheStreamStops) {
  open(Wire::kUdp, AutopilotKind::kPx4);
  intoOffboard();
  const Eigen::Vector3d here = vehicle.s.p_W_B;
  companion_runs = false;
  run(milliseconds(900));
  EXPECT_EQ(ap->mode(), sim::CopterMode::kGuided);  // within COM_OF_LOSS_T
  run(milliseconds(300));
  EXPECT_EQ(ap->mode(), sim::CopterMode::kLoiter);
  EXPECT_EQ(px4::mainMode(ap->customMode()), px4::kMainPosctl);
  EXPECT_EQ(ap->stats().offboard_losses, 1u);
  run(seconds(2));
  EXPECT_LT((vehicle.s.p_W_B - here).norm(), 0.05);  // Position mode holds where it is
  companion_runs = true;
  EXPECT_TRUE(runUntil([&] { return link->state() == LinkState::kStandby; }, seconds(2)));
  EXPECT_EQ(px4::mainMode(link->autopilot().custom_mode), px4::kMainPosctl);
}

// The link's PX4 behaviour: a hold stream while in contact without a goal (so OFFBOARD can
// be entered and kept), goals only in OFFBOARD; the vehicle flies to the goal over UDP.
TEST_F(UdpSil, Px4LinkStreamsAHoldBeforeOffboardThenFliesItsGoals) {
  open(Wire::kUdp, AutopilotKind::kPx4);
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kStandby; }, seconds(2)));
  run(seconds(1));
  EXPECT_GE(link->stats().keepalive_setpoints_sent, 15u);  // 20 Hz
  EXPECT_EQ(link->stats().setpoints_sent, 0u);
  Setpoint sp;
  sp.p_W = {4.0, -2.0, 3.0};
  EXPECT_EQ(link->setSetpoint(sp).code(), StatusCode::kUnavailable);  // not in OFFBOARD: no goals
  intoOffboard();
  ASSERT_TRUE(link->setSetpoint(sp).isOk());
  run(seconds(6));
  EXPECT_TRUE(vehicle.s.p_W_B.isApprox(sp.p_W, 1e-3)) << vehicle.s.p_W_B.transpose();
  EXPECT_GE(link->stats().setpoints_sent, 100u);
  EXPECT_EQ(ap->stats().offboard_losses, 0u);
  EXPECT_LE(link->stats().setpoint_interval_max_s, 0.051);  // the stream never paused
  EXPECT_EQ(link->parserStats().bad_crc, 0u);
}

// Goal dropped in OFFBOARD: PX4 still gets its stream (no failsafe) and it is a hold where
// the vehicle is, not where control began.
TEST_F(UdpSil, Px4GoalClearedHoldsWhereTheVehicleIsAndStaysInOffboard) {
  open(Wire::kUdp, AutopilotKind::kPx4);
  intoOffboard();
  const Eigen::Vector3d start = vehicle.s.p_W_B;
  Setpoint sp;
  sp.p_W = start + Eigen::Vector3d(6.0, 0.0, 0.0);
  ASSERT_TRUE(link->setSetpoint(sp).isOk());
  run(seconds(5));
  const Eigen::Vector3d there = vehicle.s.p_W_B;
  ASSERT_GT((there - start).norm(), 5.0);
  link->clearSetpoint();
  run(seconds(3));
  EXPECT_EQ(ap->mode(), sim::CopterMode::kGuided);  // still OFFBOARD
  EXPECT_EQ(ap->stats().offboard_losses, 0u);
  EXPECT_LT((vehicle.s.p_W_B - there).norm(), 0.1);  // held, not flown back to the start
  EXPECT_GT(link->stats().keepalive_setpoints_sent, 50u);
}

// Pilot takes over (POSCTL) mid-trajectory and hands back OFFBOARD: no setpoint of the old
// trajectory goes out after the switch back; the link holds where the vehicle is.
TEST_F(UdpSil, Px4PilotLeavesOffboardAndComesBackNoOldSetpointAfter) {
  open(Wire::kUdp, AutopilotKind::kPx4);
  intoOffboard();
  Setpoint far;
  far.p_W = {20.0, 0.0, 3.0};
  ASSERT_TRUE(link->setSetpoint(far).isOk());
  run(seconds(1));
  ap->pilotSetMode(sim::CopterMode::kLoiter);
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kStandby; }, seconds(1)));
  run(seconds(1));
  ap->pilotSetMode(sim::CopterMode::kGuided);
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kHolding; }, seconds(1)));
  run(seconds(1));
  EXPECT_LT(vehicle.last.p_W.x(), 15.0);  // never the old goal
  EXPECT_LT((vehicle.last.p_W - vehicle.s.p_W_B).norm(), 0.5);
  EXPECT_EQ(link->stats().control_losses, 1u);
  link->resumeAfterRecovery();
  EXPECT_EQ(link->state(), LinkState::kUp);
}

// ArduPilot over UDP (a UART or mavlink-router): the same link rules as over DroneCAN —
// only HEARTBEAT until the streams are requested, nothing streamed outside GUIDED.
TEST_F(UdpSil, ArduPilotOverUdpGetsItsStreamsAndIsGatedOnGuided) {
  open(Wire::kUdp, AutopilotKind::kArduPilot);
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kStandby; }, seconds(3)))
      << link->stats().autopilot_heartbeats << " hb, " << link->stats().stream_requests_sent << " requests, "
      << link->stats().stream_requests_acked << " acked, " << link->stats().state_updates << " states, "
      << ap->stats().interval_requests << " at ap, " << link->stats().mavlink_foreign << " foreign";
  EXPECT_TRUE(runUntil([&] { return link->streamsAcked(); }, seconds(1)));  // HEARTBEAT re-timed too
  run(seconds(1));
  EXPECT_EQ(link->stats().keepalive_setpoints_sent + link->stats().setpoints_sent, 0u);
  EXPECT_EQ(ap->stats().setpoints_rejected_disarmed + ap->stats().setpoints_rejected_mode, 0u);
  ASSERT_TRUE(link->setGuidedMode().isOk());
  ASSERT_TRUE(runUntil([&] { return ackIs(mavlink::kCmdDoSetMode, mavlink::kResultAccepted); }, seconds(1)));
  ASSERT_TRUE(link->arm(true).isOk());
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kUp; }, seconds(2)));
  ASSERT_TRUE(link->takeoff(2.0).isOk());
  ASSERT_TRUE(runUntil([&] { return vehicle.s.p_W_B.z() > 1.95; }, seconds(10)));
}

TEST_F(SerialSil, Px4OverAUartFliesItsGoals) {
  open(Wire::kSerial, AutopilotKind::kPx4);
  intoOffboard();
  Setpoint sp;
  sp.p_W = {-3.0, 2.0, 4.0};
  ASSERT_TRUE(link->setSetpoint(sp).isOk());
  run(seconds(6));
  EXPECT_TRUE(vehicle.s.p_W_B.isApprox(sp.p_W, 1e-3)) << vehicle.s.p_W_B.transpose();
  EXPECT_EQ(ap->stats().offboard_losses, 0u);
  EXPECT_EQ(link->parserStats().bad_crc, 0u);
  EXPECT_EQ(ap->parserStats().bad_crc, 0u);
}

// Line noise between frames (a UART at the wrong baud for a moment, a stray sender): the
// stream parser skips it, counts it, and the link stays up.
TEST_F(SerialSil, GarbageOnTheLineIsSkippedCountedAndTheLinkStaysUp) {
  open(Wire::kSerial, AutopilotKind::kPx4);
  intoOffboard();
  const auto garbage_before = link->parserStats().garbage_bytes;
  const std::uint8_t noise[] = {0x00, 0xFD, 0x09, 0x13, 0x37, 0xFE, 0xFD, 0xFF, 0x55, 0xAA, 0x01, 0x02};
  for (int i = 0; i < 50; ++i) {
    ASSERT_EQ(::write(serial->pty.master, noise, sizeof noise), static_cast<ssize_t>(sizeof noise));
    tick();
  }
  run(seconds(1));
  EXPECT_GT(link->parserStats().garbage_bytes + link->parserStats().bad_crc, garbage_before);
  EXPECT_EQ(link->state(), LinkState::kUp);
  EXPECT_EQ(link->stats().link_losses, 0u);
}

TEST_F(UdpSil, GarbageDatagramsAreSkippedCountedAndTheLinkStaysUp) {
  open(Wire::kUdp, AutopilotKind::kPx4);
  intoOffboard();
  const std::uint8_t noise[] = {0xFD, 0x20, 0x00, 0x00, 0x01, 0x01, 0x01, 0x00, 0x00, 0x00, 0xDE, 0xAD};
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(autopilot_end->sendFrame(noise, sizeof noise).isOk());  // from the peer's own address
    tick();
  }
  run(seconds(1));
  const auto& ps = link->parserStats();
  EXPECT_GT(ps.garbage_bytes + ps.bad_crc, 0u);
  EXPECT_EQ(link->state(), LinkState::kUp);
  EXPECT_EQ(link->stats().link_losses, 0u);
}

// Zero heap allocations per control cycle on the byte-stream transports, both ends.
void expectNoAllocationPerCycle(StreamSil& t) {
  t.intoOffboard();
  Setpoint sp;
  sp.p_W = {2.0, 2.0, 3.0};
  ASSERT_TRUE(t.link->setSetpoint(sp).isOk());
  t.run(seconds(2));  // warm-up
  testing::AllocationCounter heap;
  for (int i = 0; i < 300; ++i) t.tick();
  const auto allocations = heap.count();
  EXPECT_EQ(allocations, 0u);
  EXPECT_GE(t.ap->stats().setpoints_accepted, 100u);
}
TEST_F(UdpSil, NoAllocationPerCycleOnEitherEnd) {
  open(Wire::kUdp, AutopilotKind::kPx4);
  expectNoAllocationPerCycle(*this);
}
TEST_F(SerialSil, NoAllocationPerCycleOnEitherEnd) {
  open(Wire::kSerial, AutopilotKind::kPx4);
  expectNoAllocationPerCycle(*this);
}

}  // namespace
}  // namespace snbv
