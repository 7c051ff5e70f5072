// SIL of the whole link: AutopilotLink <-> emulated bus <-> EmulatedAutopilot <-> a
// kinematic vehicle double, in lockstep on a ManualClock (10 ms ticks, no sleeps).
// Fault tests: companion silent, autopilot silent, corrupted/truncated/duplicated/
// reordered frames, a bus flooded with foreign ids.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include "fake_vehicle.hpp"
#include "snbv/firmware_bridge/autopilot_link.hpp"
#include "snbv/firmware_bridge/dronecan.hpp"
#include "snbv/firmware_bridge/dronecan_node.hpp"
#include "snbv/firmware_bridge/emulated_bus.hpp"
#include "snbv/sim_autopilot/emulated_autopilot.hpp"
#include "snbv/testing/allocation_counter.hpp"
#include "snbv/testing/tick_runner.hpp"
#include "temp_dir.hpp"

namespace snbv {
namespace {

using std::chrono::milliseconds;
constexpr Duration kTick = milliseconds(10);

using testing::FakeVehicle;

struct Sil : ::testing::Test, snbv::testing::TickRunner<Sil> {
  testing::TempDir dir;
  ManualClock clock{TimePoint{std::chrono::seconds(100)}};
  EmulatedBusHub hub{dir.file("hub")};
  EmulatedBusPort companion_port{clock, dir.file("hub"), dir.file("companion")};
  EmulatedBusPort autopilot_port{clock, dir.file("hub"), dir.file("autopilot")};
  LinkConfig link_config;
  sim::AutopilotConfig ap_config;
  FakeVehicle vehicle;
  std::unique_ptr<AutopilotLink> link;
  std::unique_ptr<sim::EmulatedAutopilot> ap;
  bool companion_runs = true;
  bool autopilot_runs = true;
  TimePoint last_companion_tx{};
  TimePoint last_autopilot_tx{};

  void SetUp() override {
    ASSERT_TRUE(dir.ok());
    ASSERT_TRUE(hub.open().isOk());
    for (auto* p : {&companion_port, &autopilot_port}) {
      ASSERT_TRUE(p->open().isOk());
      p->setLockstepHub(&hub);
    }
    hub.pump();
    link = std::make_unique<AutopilotLink>(link_config, companion_port, clock);
    ap = std::make_unique<sim::EmulatedAutopilot>(ap_config, autopilot_port, clock, vehicle);
  }

  virtual void betweenSpins() {}
  // Lockstep tick; remembers when each end last put a frame on the bus.
  void tick() {
    if (companion_runs) {
      const auto before = companion_port.stats().tx_frames;
      link->spinOnce();
      if (companion_port.stats().tx_frames != before) last_companion_tx = clock.now();
    }
    betweenSpins();
    if (autopilot_runs) {
      const auto before = autopilot_port.stats().tx_frames;
      ap->spinOnce();
      if (autopilot_port.stats().tx_frames != before) last_autopilot_tx = clock.now();
    }
    vehicle.step(toSeconds(kTick));
    clock.advance(kTick);
  }
  bool acked(std::uint16_t command) {
    mavlink::CommandAck a;
    return link->lastAck(command, a) && a.result == mavlink::kResultAccepted;
  }
  void takeOff(double alt_m) {
    // In contact (HEARTBEAT, streams requested and flowing), not yet armed in GUIDED.
    ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kStandby; }, std::chrono::seconds(2)));
    ASSERT_TRUE(link->setGuidedMode().isOk());
    ASSERT_TRUE(runUntil([&] { return acked(mavlink::kCmdDoSetMode); }, std::chrono::seconds(1)));
    ASSERT_TRUE(link->arm(true).isOk());
    ASSERT_TRUE(runUntil([&] { return acked(mavlink::kCmdComponentArmDisarm); }, std::chrono::seconds(1)));
    ASSERT_TRUE(ap->armed());
    ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kUp; }, std::chrono::seconds(2)));
    ASSERT_TRUE(link->takeoff(alt_m).isOk());
    ASSERT_TRUE(runUntil([&] { return vehicle.s.p_W_B.z() > alt_m - 0.05; }, std::chrono::seconds(10)));
  }
};

TEST_F(Sil, ArmTakeoffAndFlyToASetpoint) {
  takeOff(5.0);
  Setpoint sp;
  sp.p_W = {10.0, 5.0, 6.0};
  sp.yaw_rad = 0.5;
  ASSERT_TRUE(link->setSetpoint(sp).isOk());
  run(std::chrono::seconds(8));
  EXPECT_TRUE(vehicle.s.p_W_B.isApprox(sp.p_W, 1e-3)) << vehicle.s.p_W_B.transpose();
  EXPECT_TRUE(vehicle.last.p_W.isApprox(sp.p_W, 1e-6));  // through NED and back, float precision
  EXPECT_NEAR(vehicle.last.yaw_rad, 0.5, 1e-6);
  VehicleState seen;
  ASSERT_TRUE(link->vehicleState(seen));
  EXPECT_TRUE(seen.p_W_B.isApprox(vehicle.s.p_W_B, 1e-3));
  EXPECT_NEAR(seen.q_W_B.angularDistance(vehicle.s.q_W_B), 0.0, 1e-5);
  EXPECT_TRUE(ap->companionIdentified());  // it asked for GetNodeInfo and got our answer
  EXPECT_TRUE(link->autopilot().armed);
  EXPECT_EQ(link->autopilot().custom_mode, 4u);
  EXPECT_EQ(ap->stats().setpoints_invalid, 0u);
  EXPECT_EQ(ap->node().rxStats().crc_mismatch, 0u);
  EXPECT_TRUE(vehicle.all_finite);
}

TEST_F(Sil, NoAllocationPerCycleOnEitherEnd) {
  takeOff(3.0);
  Setpoint sp;
  sp.p_W = {2.0, 2.0, 3.0};
  ASSERT_TRUE(link->setSetpoint(sp).isOk());
  run(std::chrono::seconds(2));  // warm-up: every session, stream and ack slot in use
  testing::AllocationCounter heap;
  for (int i = 0; i < 300; ++i) tick();
  const auto allocations = heap.count();
  EXPECT_EQ(allocations, 0u);
  EXPECT_GE(ap->stats().setpoints_accepted, 100u);  // 20 Hz over 5 s
}

// The companion side never streams outside GUIDED-and-armed (LinkFixture tests that); the
// autopilot's own gating is tested with a raw peer below (ArduPilotProfile).
TEST_F(Sil, ArmingOutsideGuidedIsRefusedAndTheLinkStaysInStandby) {
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kStandby; }, std::chrono::seconds(2)));
  Setpoint sp;
  sp.p_W = {1, 2, 3};
  EXPECT_EQ(link->setSetpoint(sp).code(), StatusCode::kUnavailable);
  run(std::chrono::seconds(1));
  EXPECT_EQ(link->stats().setpoints_sent, 0u);
  EXPECT_EQ(vehicle.commands, 0u);
  ASSERT_TRUE(link->arm(true).isOk());
  run(milliseconds(100));
  mavlink::CommandAck a;
  ASSERT_TRUE(link->lastAck(mavlink::kCmdComponentArmDisarm, a));
  EXPECT_EQ(a.result, mavlink::kResultDenied);
}

// ArduPilot has no companion-loss failsafe; this models a user's Lua script that adds one
// (companion_failsafe), which a test may switch on.
TEST_F(Sil, WithAScriptedFailsafeCompanionSilentTriggersItWithinOneSecondThenLands) {
  ap_config.companion_failsafe = true;
  ap = std::make_unique<sim::EmulatedAutopilot>(ap_config, autopilot_port, clock, vehicle);
  takeOff(5.0);
  Setpoint sp;
  sp.p_W = {3.0, 0.0, 5.0};
  ASSERT_TRUE(link->setSetpoint(sp).isOk());
  run(std::chrono::seconds(2));
  companion_runs = false;
  const TimePoint silent_from = last_companion_tx;  // its last frames left then
  ASSERT_TRUE(runUntil([&] { return ap->failsafe() != sim::Failsafe::kNone; }, std::chrono::seconds(2)));
  const double after_s = toSeconds(ap->failsafeSince() - silent_from);
  EXPECT_GE(after_s, ap_config.companion_timeout_s - toSeconds(kTick));
  EXPECT_LE(after_s, ap_config.companion_timeout_s + toSeconds(kTick));
  EXPECT_EQ(ap->mode(), sim::CopterMode::kBrake);
  const Eigen::Vector3d held = vehicle.s.p_W_B;
  run(std::chrono::seconds(2));
  EXPECT_LT((vehicle.s.p_W_B - held).norm(), 0.3);  // holding, not flying on
  ASSERT_TRUE(runUntil([&] { return ap->mode() == sim::CopterMode::kLand; }, std::chrono::seconds(2)));
  ASSERT_TRUE(runUntil([&] { return !ap->armed(); }, std::chrono::seconds(30)));
  EXPECT_LT(vehicle.s.p_W_B.z(), 0.11);
  EXPECT_EQ(ap->stats().failsafes, 1u);
  // The companion comes back and reads what the autopilot reported meanwhile.
  companion_runs = true;
  run(std::chrono::seconds(2));
  EXPECT_GE(link->stats().status_texts, 3u);  // holding, landing, landed
  EXPECT_EQ(link->autopilot().custom_mode, static_cast<std::uint32_t>(sim::CopterMode::kLand));
  EXPECT_FALSE(link->autopilot().armed);
}

TEST_F(Sil, VelocityTargetsTimeOutAfterThreeSeconds) {
  // GUIDED_POSVEL_TIMEOUT_MS 3000 in ArduCopter mode_guided.cpp (GUID_TIMEOUT): an old
  // velocity target stops driving the vehicle after 3 s; no failsafe follows.
  takeOff(5.0);
  Setpoint sp;
  sp.p_W = vehicle.s.p_W_B;
  sp.v_W = {1.0, 0.0, 0.0};
  ASSERT_TRUE(link->setSetpoint(sp).isOk());
  run(milliseconds(100));
  ASSERT_GT(ap->stats().setpoints_accepted, 0u);
  link->clearSetpoint();  // the stream stops, the heartbeat goes on
  const TimePoint stopped = clock.now();
  const bool timed_out = runUntil([&] { return ap->stats().velocity_timeouts > 0; }, std::chrono::seconds(5));
  EXPECT_NEAR(toSeconds(clock.now() - stopped), ap_config.guided_timeout_s, 0.05);
  EXPECT_EQ(ap->failsafe(), sim::Failsafe::kNone);
  ASSERT_TRUE(timed_out);
  EXPECT_TRUE(vehicle.last.v_W.isZero());
  const Eigen::Vector3d at_timeout = vehicle.s.p_W_B;
  run(std::chrono::seconds(1));
  EXPECT_LT((vehicle.s.p_W_B - at_timeout).norm(), 0.5);  // holds instead of drifting on
}

TEST_F(Sil, AutopilotSilentTakesLinkDownWithinHalfASecondAndHoldsOnRecovery) {
  takeOff(4.0);
  Setpoint sp;
  sp.p_W = {0.0, 8.0, 4.0};
  ASSERT_TRUE(link->setSetpoint(sp).isOk());
  run(milliseconds(700));
  autopilot_runs = false;
  const TimePoint silent_from = last_autopilot_tx;  // its last frames left then
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kDown; }, std::chrono::seconds(2)));
  const double after_s = toSeconds(clock.now() - kTick - silent_from);  // the spin that saw it
  EXPECT_LE(after_s, link_config.autopilot_timeout_s + toSeconds(kTick));
  EXPECT_GE(after_s, link_config.autopilot_timeout_s - toSeconds(kTick));
  EXPECT_EQ(link->setSetpoint(sp).code(), StatusCode::kUnavailable);
  run(milliseconds(200));
  autopilot_runs = true;
  const Eigen::Vector3d at_recovery = vehicle.s.p_W_B;
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kHolding; }, std::chrono::seconds(2)));
  run(milliseconds(500));
  EXPECT_GT(link->stats().hold_setpoints_sent, 0u);
  EXPECT_TRUE(vehicle.last.p_W.isApprox(at_recovery, 0.05)) << vehicle.last.p_W.transpose();
  EXPECT_TRUE(vehicle.last.v_W.isZero());
  EXPECT_EQ(ap->failsafe(), sim::Failsafe::kNone);
}

// ---- Issue 15: the emulator's ArduPilot profile, checked against facts from ArduPilot's
// source (each test names its file), with a raw DroneCAN peer standing in for the
// companion where the real link would never send what is being tested.
struct RawPeer {
  EmulatedBusPort port;
  dronecan::DroneCanNode node;
  mavlink::Sender tx{1, 191};
  mavlink::Parser rx;
  std::vector<dronecan::Targetted> tunnels;
  std::vector<mavlink::Frame> frames;
  std::vector<TimePoint> frame_times;
  RawPeer(ManualClock& clock, const std::string& hub, const std::string& path, std::uint8_t node_id)
      : port(clock, hub, path), node(port, node_id) {}
  template <typename M>
  void send(const M& m, std::int8_t serial_id = 0) {
    std::uint8_t buf[mavlink::kMaxFrame];
    const std::size_t n = tx.write(m, buf, sizeof buf);
    ASSERT_TRUE(node.sendTunnel(10, serial_id, buf, n).isOk());
  }
  void sendStatus(std::uint8_t health) {
    dronecan::NodeStatus ns;
    ns.health = health;
    ASSERT_TRUE(node.sendNodeStatus(ns).isOk());
  }
  void drain(TimePoint now) {
    dronecan::Transfer t;
    while (node.poll(t)) {
      if (t.meta.kind != dronecan::TransferKind::kMessage || t.meta.type_id != dronecan::Targetted::kTypeId)
        continue;
      dronecan::Targetted tg;
      dronecan::TunnelMatch match;
      match.serial_id = 0;
      if (!node.tunnelFor(t, tg, match)) continue;
      tunnels.push_back(tg);
      rx.push(tg.buffer.data(), tg.buffer_len);
      mavlink::Frame f;
      while (rx.poll(f)) {
        frames.push_back(f);
        frame_times.push_back(now);
      }
    }
  }
  [[nodiscard]] std::size_t count(std::uint32_t msgid) const {
    std::size_t n = 0;
    for (const auto& f : frames) n += f.header.msgid == msgid ? 1 : 0;
    return n;
  }
  [[nodiscard]] bool lastAck(std::uint16_t command, mavlink::CommandAck& out) const {
    bool found = false;
    for (const auto& f : frames) {
      mavlink::CommandAck a;
      if (unpack(f, a) && a.command == command) {
        out = a;
        found = true;
      }
    }
    return found;
  }
};

struct ArduPilotProfile : Sil {
  std::unique_ptr<RawPeer> peer;
  void SetUp() override {
    Sil::SetUp();
    companion_runs = false;  // the raw peer is the companion (node 42)
    peer = std::make_unique<RawPeer>(clock, dir.file("hub"), dir.file("peer"), 42);
    ASSERT_TRUE(peer->port.open().isOk());
    peer->port.setLockstepHub(&hub);
    hub.pump();
  }
  void betweenSpins() override { peer->drain(clock.now()); }
  void command(std::uint16_t cmd, std::array<float, 7> params) {
    mavlink::CommandLong c;
    c.command = cmd;
    c.param = params;
    c.target_system = 1;
    c.target_component = 1;
    peer->send(c);
  }
};

// Point 7 (tunnel). AP_DroneCAN_serial.cpp update(): protocol UAVCAN_TUNNEL_PROTOCOL_UNDEFINED,
// serial_id = CAN_D1_UC_S1_IDX, options LOCK_PORT, baudrate = the port's, a transfer at least
// every 500 ms (send_keepalive); handle_tunnel_targetted(): accepted only when serial_id
// equals CAN_D1_UC_S1_IDX and the source node is CAN_D1_UC_S1_NOD.
TEST_F(ArduPilotProfile, TunnelIsProtocol255OnItsSerialIdWithKeepAliveAndChecksSerialAndNode) {
  run(std::chrono::seconds(3));
  ASSERT_FALSE(peer->tunnels.empty());
  for (const auto& tg : peer->tunnels) {
    EXPECT_EQ(tg.protocol, dronecan::Targetted::kProtocolUndefined);
    EXPECT_EQ(tg.serial_id, 0);
    EXPECT_EQ(tg.options, dronecan::Targetted::kOptionLockPort);
    EXPECT_EQ(tg.baudrate, 115200u);
    EXPECT_EQ(tg.target_node, 42);
  }
  // Only the 1 Hz HEARTBEAT is due, so keep-alives fill the gaps: never 500 ms without one.
  EXPECT_GT(ap->stats().keepalives, 0u);
  // A command on another serial_id, or from another node, is not heard.
  command(mavlink::kCmdSetMessageInterval, {32, 50000, 0, 0, 0, 0, 0});
  mavlink::CommandLong c;
  c.command = mavlink::kCmdSetMessageInterval;
  c.param = {31, 50000, 0, 0, 0, 0, 0};
  c.target_system = 1;
  c.target_component = 1;
  peer->send(c, 5);  // wrong serial_id
  run(milliseconds(100));
  EXPECT_EQ(ap->stats().interval_requests, 1u);
  EXPECT_GT(ap->node().stats().tunnel_wrong_serial, 0u);
  RawPeer stranger(clock, dir.file("hub"), dir.file("stranger"), 77);
  ASSERT_TRUE(stranger.port.open().isOk());
  stranger.port.setLockstepHub(&hub);
  hub.pump();
  stranger.send(c);  // right serial_id, wrong node
  run(milliseconds(100));
  EXPECT_EQ(ap->stats().interval_requests, 1u);
}

// Point 3 (streams). Copter's SRn_* defaults are 0 on this port: only HEARTBEAT comes
// unasked. GCS_Common.cpp set_message_interval(): param2 > 0 interval [us], 0 "reset to
// default" (0 here), -1 "stop sending"; ACCEPTED, or FAILED for a message it cannot send.
TEST_F(ArduPilotProfile, OnlyHeartbeatUntilStreamsAreRequestedWithSetMessageInterval) {
  run(std::chrono::seconds(3));
  EXPECT_GE(peer->count(mavlink::Heartbeat::kId), 3u);
  EXPECT_EQ(peer->count(mavlink::LocalPositionNed::kId), 0u);
  EXPECT_EQ(peer->count(mavlink::AttitudeQuaternion::kId), 0u);
  EXPECT_EQ(peer->count(mavlink::SysStatus::kId), 0u);
  command(mavlink::kCmdSetMessageInterval, {32, 50000, 0, 0, 0, 0, 0});
  run(milliseconds(50));
  mavlink::CommandAck a;
  ASSERT_TRUE(peer->lastAck(mavlink::kCmdSetMessageInterval, a));
  EXPECT_EQ(a.result, mavlink::kResultAccepted);
  const std::size_t before = peer->count(mavlink::LocalPositionNed::kId);
  run(std::chrono::seconds(2));
  EXPECT_NEAR(static_cast<double>(peer->count(mavlink::LocalPositionNed::kId) - before), 40.0, 1.0);
  EXPECT_EQ(peer->count(mavlink::AttitudeQuaternion::kId), 0u);  // only what was asked for
  command(mavlink::kCmdSetMessageInterval, {12345, 50000, 0, 0, 0, 0, 0});
  run(milliseconds(50));
  ASSERT_TRUE(peer->lastAck(mavlink::kCmdSetMessageInterval, a));
  EXPECT_EQ(a.result, mavlink::kResultFailed);
  command(mavlink::kCmdSetMessageInterval, {32, -1, 0, 0, 0, 0, 0});
  run(milliseconds(50));
  const std::size_t stopped = peer->count(mavlink::LocalPositionNed::kId);
  run(std::chrono::seconds(1));
  EXPECT_EQ(peer->count(mavlink::LocalPositionNed::kId), stopped);
  // HEARTBEAT is one of GCS_MAVLINK's deferred messages: its interval can be set too.
  command(mavlink::kCmdSetMessageInterval, {0, 200000, 0, 0, 0, 0, 0});
  run(milliseconds(50));
  const std::size_t beats = peer->count(mavlink::Heartbeat::kId);
  run(std::chrono::seconds(2));
  EXPECT_NEAR(static_cast<double>(peer->count(mavlink::Heartbeat::kId) - beats), 10.0, 1.0);
}

// Point 4 (pre-arm). AP_DroneCAN_DNA_Server.cpp: a NodeStatus health other than OK puts
// the server in NODE_STATUS_UNHEALTHY and prearm_check fails with "Node %d unhealthy!";
// GCS_Common.cpp answers the failed arming MAV_RESULT_FAILED.
TEST_F(ArduPilotProfile, ArmingIsRefusedWhileTheCompanionReportsItselfUnhealthy) {
  command(mavlink::kCmdDoSetMode, {1, 4, 0, 0, 0, 0, 0});
  peer->sendStatus(dronecan::NodeStatus::kWarning);
  run(milliseconds(100));
  command(mavlink::kCmdComponentArmDisarm, {1, 0, 0, 0, 0, 0, 0});
  run(milliseconds(100));
  mavlink::CommandAck a;
  ASSERT_TRUE(peer->lastAck(mavlink::kCmdComponentArmDisarm, a));
  EXPECT_EQ(a.result, mavlink::kResultFailed);
  EXPECT_FALSE(ap->armed());
  EXPECT_EQ(ap->stats().arming_refused_unhealthy, 1u);
  bool said = false;
  for (const auto& f : peer->frames) {
    mavlink::StatusText st;
    if (unpack(f, st))
      said = said || std::string(st.text.data(), strnlen(st.text.data(), 50)) == "PreArm: Node 42 unhealthy!";
  }
  EXPECT_TRUE(said);
  peer->sendStatus(dronecan::NodeStatus::kOk);
  run(milliseconds(100));
  command(mavlink::kCmdComponentArmDisarm, {1, 0, 0, 0, 0, 0, 0});
  run(milliseconds(100));
  ASSERT_TRUE(peer->lastAck(mavlink::kCmdComponentArmDisarm, a));
  EXPECT_EQ(a.result, mavlink::kResultAccepted);
  EXPECT_TRUE(ap->armed());
}

// Point 6 (gating). ArduCopter GCS_Mavlink.cpp handles SET_POSITION_TARGET_LOCAL_NED only
// in GUIDED (mode_guided.cpp) and not while disarmed: nothing reaches the vehicle otherwise.
TEST_F(ArduPilotProfile, SetpointsAreActedOnOnlyArmedInGuided) {
  mavlink::SetPositionTargetLocalNed sp;
  sp.target_system = 1;
  sp.target_component = 1;
  sp.x = 1;
  sp.type_mask = mavlink::kIgnoreVelocity | mavlink::kIgnoreAccel | mavlink::kIgnoreYawRate;
  peer->send(sp);  // disarmed, STABILIZE
  run(milliseconds(50));
  EXPECT_EQ(ap->stats().setpoints_rejected_disarmed, 1u);
  command(mavlink::kCmdDoSetMode, {1, 0, 0, 0, 0, 0, 0});
  ap_config.airborne_start = true;  // armed in STABILIZE: a pilot flying
  ap = std::make_unique<sim::EmulatedAutopilot>(ap_config, autopilot_port, clock, vehicle);
  run(milliseconds(50));
  ap->pilotSetMode(sim::CopterMode::kStabilize);
  peer->send(sp);
  run(milliseconds(50));
  EXPECT_EQ(ap->stats().setpoints_rejected_mode, 1u);
  EXPECT_EQ(ap->stats().setpoints_accepted, 0u);
  ap->pilotSetMode(sim::CopterMode::kGuided);
  peer->send(sp);
  run(milliseconds(50));
  EXPECT_EQ(ap->stats().setpoints_accepted, 1u);
}

// Point 7 (no companion failsafe). ArduCopter's GCS failsafe (events.cpp, FS_GCS_ENABLE)
// watches the heartbeat of SYSID_MYGCS, not the companion; a position target is held
// until the next one (mode_guided.cpp). The emulator must not land for us.
TEST_F(Sil, ArduPilotHasNoCompanionLossFailsafeAndHoldsTheLastPositionTarget) {
  takeOff(4.0);
  Setpoint sp;
  sp.p_W = {3.0, 1.0, 4.0};
  ASSERT_TRUE(link->setSetpoint(sp).isOk());
  run(std::chrono::seconds(5));
  companion_runs = false;  // the companion dies
  run(std::chrono::seconds(20));
  EXPECT_EQ(ap->failsafe(), sim::Failsafe::kNone);
  EXPECT_EQ(ap->mode(), sim::CopterMode::kGuided);
  EXPECT_TRUE(ap->armed());
  EXPECT_TRUE(vehicle.s.p_W_B.isApprox(sp.p_W, 1e-2)) << vehicle.s.p_W_B.transpose();  // still there
}

// Fault: the pilot switches out of GUIDED mid-trajectory and back. The link stops the
// trajectory at once, and after the switch back sends only holds at where the vehicle is
// until the planner (here the test) replans from there: no point of the old trajectory
// ever reaches the autopilot again.
TEST_F(Sil, FaultPilotLeavesGuidedMidTrajectoryAndComesBack) {
  takeOff(4.0);
  // The "trajectory": a straight line east at 0.5 m/s, sampled every tick.
  const Eigen::Vector3d start = vehicle.s.p_W_B;
  const TimePoint t0 = clock.now();
  auto sample = [&](TimePoint t) {
    Setpoint sp;
    sp.p_W = start + Eigen::Vector3d(0.5 * toSeconds(t - t0), 0, 0);
    sp.v_W = {0.5, 0, 0};
    return sp;
  };
  auto fly = [&](Duration d) {
    const TimePoint end = clock.now() + d;
    while (clock.now() < end) {
      (void)link->setSetpoint(sample(clock.now()));  // a planner that keeps flying its plan
      tick();
    }
  };
  fly(std::chrono::seconds(3));
  ASSERT_GT(vehicle.s.p_W_B.x() - start.x(), 0.8);
  ap->pilotSetMode(sim::CopterMode::kLoiter);  // the pilot takes over
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kStandby; }, std::chrono::seconds(2)));
  const std::uint64_t accepted_out = ap->stats().setpoints_accepted;
  fly(std::chrono::seconds(4));
  EXPECT_EQ(ap->stats().setpoints_accepted, accepted_out);  // nothing while the pilot flies
  // The link learns the mode from the HEARTBEAT it asked for at 5 Hz: until then (<= 0.2 s)
  // the autopilot drops them.
  EXPECT_LE(ap->stats().setpoints_rejected_mode, 5u);
  const Eigen::Vector3d left_at = vehicle.s.p_W_B;
  ap->pilotSetMode(sim::CopterMode::kGuided);  // handed back
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kHolding; }, std::chrono::seconds(2)));
  const std::uint64_t accepted_back = ap->stats().setpoints_accepted;
  fly(std::chrono::seconds(2));                              // the old plan keeps coming: refused by the link
  EXPECT_GT(ap->stats().setpoints_accepted, accepted_back);  // holds went out
  EXPECT_TRUE(vehicle.last.p_W.isApprox(left_at, 0.05)) << vehicle.last.p_W.transpose();
  EXPECT_LT((vehicle.s.p_W_B - left_at).norm(), 0.1);
  EXPECT_TRUE(vehicle.last.v_W.isZero());
  // The planner replans from where the vehicle is, and flies on from there.
  VehicleState here;
  ASSERT_TRUE(link->vehicleState(here));
  EXPECT_LT((here.p_W_B - left_at).norm(), 0.1);
  link->resumeAfterRecovery();
  Setpoint replanned;
  replanned.p_W = here.p_W_B + Eigen::Vector3d(0, 1.0, 0);
  ASSERT_TRUE(link->setSetpoint(replanned).isOk());
  run(std::chrono::seconds(4));
  EXPECT_TRUE(vehicle.s.p_W_B.isApprox(replanned.p_W, 1e-2));
  EXPECT_EQ(link->stats().control_losses, 1u);
}

// Fault: the autopilot reboots mid-run (a watchdog reset in flight keeps it armed in its
// mode: AP_HAL Util.h was_watchdog_armed()); its streams are off again (SRn_* 0), its
// uptime restarts. The link sees the reboot, requests the streams again and flies on.
TEST_F(Sil, FaultAutopilotRebootsMidRunAndStreamsAreRequestedAgain) {
  takeOff(4.0);
  Setpoint sp;
  sp.p_W = {2.0, 0.0, 4.0};
  ASSERT_TRUE(link->setSetpoint(sp).isOk());
  run(std::chrono::seconds(3));
  const std::uint64_t requests = link->stats().stream_requests_sent;
  ap->reboot(true);
  EXPECT_EQ(ap->streamInterval(mavlink::LocalPositionNed::kId), Duration::zero());
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kDown; }, std::chrono::seconds(2)));
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kHolding; }, std::chrono::seconds(3)));
  EXPECT_GE(link->stats().stream_requests_sent, requests + 2);
  EXPECT_GE(link->stats().autopilot_reboots + link->stats().streams_stopped, 1u);
  EXPECT_EQ(ap->streamInterval(mavlink::LocalPositionNed::kId), std::chrono::milliseconds(50));
  EXPECT_EQ(ap->streamInterval(mavlink::AttitudeQuaternion::kId), std::chrono::milliseconds(50));
  link->resumeAfterRecovery();
  Setpoint next;
  next.p_W = {2.0, 2.0, 4.0};
  ASSERT_TRUE(link->setSetpoint(next).isOk());
  run(std::chrono::seconds(5));
  EXPECT_TRUE(vehicle.s.p_W_B.isApprox(next.p_W, 1e-2)) << vehicle.s.p_W_B.transpose();
  run(std::chrono::seconds(2));  // its NodeStatus uptime went back: counted as a reboot
  EXPECT_EQ(link->stats().autopilot_reboots, 1u);
}

// A peer on the bus that re-sends the companion's frames corrupted, truncated,
// duplicated and late (reordered), as a faulty bus or node would.
struct FaultySil : Sil {
  EmulatedBusPort evil{clock, dir.file("hub"), dir.file("evil")};
  std::mt19937 rng{2024};
  std::deque<CanFrame> late;
  std::uint64_t injected = 0;
  int flood_per_tick = 0;
  bool mutate = false;
  std::uint32_t flood_seq = 0;

  void SetUp() override {
    Sil::SetUp();
    ASSERT_TRUE(evil.open().isOk());
    evil.setLockstepHub(&hub);
    hub.pump();
  }
  void betweenSpins() override {
    CanFrame f;
    while (evil.receive(f)) {
      if (!mutate || (f.id & 0x7F) != 42) continue;
      CanFrame m = f;
      switch (rng() % 5) {
        case 0:
          m.data[rng() % std::max<std::uint8_t>(m.len, 1)] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
          break;
        case 1: m.len = static_cast<std::uint8_t>(rng() % std::max<std::uint8_t>(m.len, 1)); break;
        case 2: break;                              // exact duplicate
        case 3: late.push_back(m); continue;        // sent later, out of order
        default: m.data[m.len - 1] ^= 0x20; break;  // toggle bit
      }
      (void)evil.send(m);
      ++injected;
    }
    while (late.size() > 7) {
      (void)evil.send(late.front());
      late.pop_front();
      ++injected;
    }
    for (int i = 0; i < flood_per_tick; ++i) {
      CanFrame junk;
      junk.id = dronecan::messageFrameId(31, static_cast<std::uint16_t>(1030 + flood_seq % 7), 55);
      junk.len = 8;
      junk.data[7] = dronecan::tailByte(true, true, false, static_cast<std::uint8_t>(flood_seq));
      ++flood_seq;
      (void)evil.send(junk);
    }
  }
};

TEST_F(FaultySil, CorruptedTruncatedDuplicatedReorderedFramesAreCountedAndHarmless) {
  takeOff(5.0);
  Setpoint sp;
  sp.p_W = {-4.0, 3.0, 6.0};
  sp.yaw_rad = -1.0;
  ASSERT_TRUE(link->setSetpoint(sp).isOk());
  run(milliseconds(200));
  mutate = true;
  std::uint64_t bad_commands = 0;
  const TimePoint end = clock.now() + std::chrono::seconds(10);
  while (clock.now() < end) {
    tick();
    if (!vehicle.last.p_W.isApprox(sp.p_W, 1e-6) || std::abs(vehicle.last.yaw_rad - sp.yaw_rad) > 1e-6) {
      ++bad_commands;
    }
  }
  EXPECT_GT(injected, 1000u);
  EXPECT_EQ(bad_commands, 0u);
  EXPECT_TRUE(vehicle.all_finite);
  EXPECT_EQ(ap->failsafe(), sim::Failsafe::kNone);
  const auto& rx = ap->node().rxStats();
  EXPECT_GT(rx.duplicate + rx.wrong_toggle + rx.crc_mismatch + rx.malformed + rx.wrong_transfer_id +
                rx.missed_start + rx.empty + rx.out_of_order,
            0u);
  EXPECT_GT(rx.duplicate, 0u);
  EXPECT_GT(rx.crc_mismatch + rx.malformed, 0u);
  std::printf(
      "autopilot rx: frames %llu transfers %llu dup %llu toggle %llu crc %llu malformed %llu tid %llu "
      "missed_start %llu empty %llu ooo %llu; mavlink bad_crc %llu\n",
      static_cast<unsigned long long>(rx.frames), static_cast<unsigned long long>(rx.transfers),
      static_cast<unsigned long long>(rx.duplicate), static_cast<unsigned long long>(rx.wrong_toggle),
      static_cast<unsigned long long>(rx.crc_mismatch), static_cast<unsigned long long>(rx.malformed),
      static_cast<unsigned long long>(rx.wrong_transfer_id), static_cast<unsigned long long>(rx.missed_start),
      static_cast<unsigned long long>(rx.empty), static_cast<unsigned long long>(rx.out_of_order),
      static_cast<unsigned long long>(ap->parserStats().bad_crc));
  EXPECT_TRUE(vehicle.s.p_W_B.isApprox(sp.p_W, 1e-2));
}

TEST_F(FaultySil, FloodOfForeignIdsLeavesSetpointJitterUnchanged) {
  auto measure = [&](int flood) {
    flood_per_tick = flood;
    std::vector<TimePoint> arrivals;
    std::uint64_t last = ap->stats().setpoints_accepted;
    const TimePoint end = clock.now() + std::chrono::seconds(3);
    while (clock.now() < end) {
      const TimePoint t = clock.now();
      tick();
      if (ap->stats().setpoints_accepted != last) arrivals.push_back(t);
      last = ap->stats().setpoints_accepted;
    }
    double lo = 1e9, hi = 0;
    for (std::size_t i = 1; i < arrivals.size(); ++i) {
      const double dt = toSeconds(arrivals[i] - arrivals[i - 1]);
      lo = std::min(lo, dt);
      hi = std::max(hi, dt);
    }
    return std::pair{lo, hi};
  };
  takeOff(3.0);
  Setpoint sp;
  sp.p_W = {1.0, 1.0, 3.0};
  ASSERT_TRUE(link->setSetpoint(sp).isOk());
  run(milliseconds(200));
  const auto quiet = measure(0);
  const auto flooded = measure(50);  // 5000 foreign frames/s, ~70 % of a 1 Mbit/s bus
  std::printf(
      "setpoint interval quiet [%.4f, %.4f] s, flooded [%.4f, %.4f] s; foreign frames filtered %llu\n",
      quiet.first, quiet.second, flooded.first, flooded.second,
      static_cast<unsigned long long>(autopilot_port.stats().rx_filtered));
  EXPECT_DOUBLE_EQ(flooded.first, quiet.first);
  EXPECT_DOUBLE_EQ(flooded.second, quiet.second);
  EXPECT_NEAR(quiet.first, 0.05, 1e-9);
  EXPECT_NEAR(quiet.second, 0.05, 1e-9);
  EXPECT_GT(autopilot_port.stats().rx_filtered, 10000u);
  EXPECT_GT(companion_port.stats().rx_filtered, 10000u);
}

// The autopilot's time_boot_ms wraps (uint32 ms: after 49.7 days of uptime) during the
// run: not a reboot, and the pose samples before and after it are stamped at the times they
// were taken (through TIMESYNC, whose 64-bit tc1 does not wrap).
struct WrappingSil : Sil {
  static constexpr double kWrapS = 4294967.296;  // 2^32 ms
  struct Samples final : PoseSampleSink {
    const Clock* clock = nullptr;
    std::vector<double> lag_s;  // our clock at arrival − the sample's stamp
    void onPosition(TimePoint t, const Eigen::Vector3d&) noexcept override {
      lag_s.push_back(toSeconds(clock->now() - t));
    }
    void onAttitude(TimePoint t, const Eigen::Quaterniond&) noexcept override {
      lag_s.push_back(toSeconds(clock->now() - t));
    }
  } samples;
  void SetUp() override {
    ap_config.boot_clock_offset_s = kWrapS - 10.0;  // its time_boot_ms wraps 10 s into the run
    Sil::SetUp();
    samples.clock = &clock;
    link->setPoseSampleSink(&samples);
  }
};

TEST_F(WrappingSil, TimeBootMsWrapIsNotARebootAndPoseSamplesKeepTheirTimes) {
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kStandby; }, std::chrono::seconds(2)));
  run(std::chrono::seconds(6));
  const std::size_t before_wrap = samples.lag_s.size();
  ASSERT_GT(before_wrap, 100u) << "pose samples flow once TIMESYNC has synced";
  run(std::chrono::seconds(10));  // through the wrap
  EXPECT_EQ(link->stats().autopilot_reboots, 0u);
  EXPECT_EQ(link->timeSync().stats(clock.now()).resets, 0u);
  EXPECT_EQ(link->state(), LinkState::kStandby);
  ASSERT_GT(samples.lag_s.size(), before_wrap + 300u) << "20 Hz of each stream after the wrap";
  double worst = 0.0;
  for (const double lag : samples.lag_s) worst = std::max(worst, std::fabs(lag));
  EXPECT_LT(worst, 0.05) << "a sample stamped " << worst << " s away from when it arrived";
}

}  // namespace
}  // namespace snbv
