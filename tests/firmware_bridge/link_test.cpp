// Link supervision against a scripted autopilot on the emulated bus, in lockstep on a
// ManualClock (deterministic, no sleeps).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "snbv/config/loader.hpp"
#include "snbv/firmware_bridge/autopilot_link.hpp"
#include "snbv/firmware_bridge/config_schema.hpp"
#include "snbv/firmware_bridge/dronecan_node.hpp"
#include "snbv/firmware_bridge/emulated_bus.hpp"
#include "snbv/firmware_bridge/ned.hpp"
#include "snbv/testing/allocation_counter.hpp"
#include "snbv/testing/tick_runner.hpp"
#include "temp_dir.hpp"

namespace snbv {
namespace {

using std::chrono::milliseconds;

struct Recorder : LinkListener {
  std::vector<LinkState> seen;
  void onLinkState(LinkState s) noexcept override { seen.push_back(s); }
};

// The autopilot's side, scripted like ArduPilot's DroneCAN serial port (CAN.md "What
// ArduPilot really does"): a DroneCAN node 10 speaking MAVLink as system 1/1, tunnel
// protocol UNDEFINED (255) on serial_id 0, HEARTBEAT at 1 Hz unasked, LOCAL_POSITION_NED
// and ATTITUDE_QUATERNION only once requested with SET_MESSAGE_INTERVAL.
struct ScriptedAutopilot {
  dronecan::DroneCanNode node;
  mavlink::Sender tx{1, 1};
  mavlink::Parser rx;
  std::vector<mavlink::SetPositionTargetLocalNed> setpoints;
  std::vector<TimePoint> setpoint_times;
  std::vector<dronecan::NodeStatus> companion_status;
  std::vector<dronecan::Targetted> tunnels;  ///< every tunnel transfer from the companion
  std::vector<mavlink::CommandLong> interval_requests;
  std::vector<std::string> texts;
  int heartbeats = 0;
  bool node_info = false;
  std::string node_name;
  std::int8_t serial_id = 0;
  // What it answers to SET_MESSAGE_INTERVAL: ignore the first `ignore` requests, refuse the
  // next `refuse`, accept the rest.
  int ignore = 0;
  int refuse = 0;
  bool stream_pos = false;
  bool stream_att = false;
  bool armed = true;
  std::uint32_t custom_mode = 4;  // GUIDED

  explicit ScriptedAutopilot(CanBus& bus) : node(bus, 10) {
    dronecan::TunnelTx t;
    t.protocol = dronecan::Targetted::kProtocolUndefined;
    t.options = dronecan::Targetted::kOptionLockPort;
    t.baudrate = 115200;
    node.setTunnelTx(t);
  }

  template <typename M>
  void send(const M& m) {
    std::uint8_t buf[mavlink::kMaxFrame];
    const std::size_t n = tx.write(m, buf, sizeof buf);
    ASSERT_TRUE(node.sendTunnel(42, serial_id, buf, n).isOk());
  }
  void sendHeartbeat() {
    mavlink::Heartbeat hb;
    hb.type = 2;
    hb.autopilot = 3;
    hb.custom_mode = custom_mode;
    hb.base_mode = static_cast<std::uint8_t>(mavlink::kModeFlagCustomModeEnabled |
                                             (armed ? mavlink::kModeFlagSafetyArmed : 0));
    send(hb);
  }
  void sendPosition(const Eigen::Vector3d& p_W, std::uint32_t boot_ms) {
    VehicleState s;
    s.p_W_B = p_W;
    if (stream_att) {
      auto att = ned::attitudeFromState(s);
      att.time_boot_ms = boot_ms;
      send(att);
    }
    if (stream_pos) {
      auto pos = ned::localPositionFromState(s);
      pos.time_boot_ms = boot_ms;
      send(pos);
    }
  }
  void answer(const mavlink::CommandLong& c) {
    interval_requests.push_back(c);
    if (ignore > 0) {
      --ignore;
      return;
    }
    mavlink::CommandAck a;
    a.command = c.command;
    if (refuse > 0) {
      --refuse;
      a.result = mavlink::kResultFailed;
    } else {
      a.result = mavlink::kResultAccepted;
      if (static_cast<std::uint32_t>(c.param[0]) == mavlink::LocalPositionNed::kId) stream_pos = true;
      if (static_cast<std::uint32_t>(c.param[0]) == mavlink::AttitudeQuaternion::kId) stream_att = true;
    }
    send(a);
  }
  void drain(TimePoint now) {
    dronecan::Transfer t;
    while (node.poll(t)) {
      if (t.meta.type_id == dronecan::NodeStatus::kTypeId &&
          t.meta.kind == dronecan::TransferKind::kMessage) {
        dronecan::NodeStatus ns;
        if (decode(t.payload, t.size, ns)) companion_status.push_back(ns);
      } else if (t.meta.kind == dronecan::TransferKind::kResponse) {
        dronecan::GetNodeInfoResponse r;
        if (decode(t.payload, t.size, r)) {
          node_info = true;
          node_name.assign(r.name.data(), r.name_len);
        }
      } else {
        dronecan::Targetted tg;
        dronecan::TunnelMatch match;
        match.serial_id = serial_id;
        match.require_target = false;
        if (!node.tunnelFor(t, tg, match)) continue;
        if (tunnels.size() < 4096) tunnels.push_back(tg);
        rx.push(tg.buffer.data(), tg.buffer_len);
        mavlink::Frame f;
        while (rx.poll(f)) {
          mavlink::SetPositionTargetLocalNed sp;
          mavlink::Heartbeat hb;
          mavlink::CommandLong cl;
          mavlink::StatusText st;
          if (unpack(f, sp)) {
            setpoints.push_back(sp);
            setpoint_times.push_back(now);
          } else if (unpack(f, hb)) {
            ++heartbeats;
          } else if (unpack(f, cl) && cl.command == mavlink::kCmdSetMessageInterval) {
            answer(cl);
          } else if (unpack(f, st)) {
            texts.emplace_back(st.text.data(), strnlen(st.text.data(), st.text.size()));
          }
        }
      }
    }
  }
};

struct LinkFixture : ::testing::Test, snbv::testing::TickRunner<LinkFixture> {
  testing::TempDir dir;
  ManualClock clock{TimePoint{std::chrono::seconds(10)}};
  EmulatedBusHub hub{dir.file("hub")};
  EmulatedBusPort companion_port{clock, dir.file("hub"), dir.file("companion")};
  EmulatedBusPort autopilot_port{clock, dir.file("hub"), dir.file("autopilot")};
  LinkConfig config = [] {
    LinkConfig c;
    c.transport = LinkTransportKind::kEmulated;
    return c;
  }();
  std::unique_ptr<AutopilotLink> link;
  std::unique_ptr<ScriptedAutopilot> ap;
  Recorder recorder;
  bool autopilot_talks = true;
  Eigen::Vector3d reported_p_W{0, 0, 0};
  TimePoint next_report{};
  TimePoint next_heartbeat{};
  TimePoint boot{};

  void SetUp() override {
    ASSERT_TRUE(hub.open().isOk());
    ASSERT_TRUE(companion_port.open().isOk());
    ASSERT_TRUE(autopilot_port.open().isOk());
    companion_port.setLockstepHub(&hub);
    autopilot_port.setLockstepHub(&hub);
    hub.pump();
    link = std::make_unique<AutopilotLink>(config, companion_port, clock);
    link->setListener(&recorder);
    ap = std::make_unique<ScriptedAutopilot>(autopilot_port);
    next_report = next_heartbeat = boot = clock.now();
  }

  std::uint32_t bootMs() const {
    return static_cast<std::uint32_t>(std::chrono::duration_cast<milliseconds>(clock.now() - boot).count());
  }
  // One 10 ms lockstep tick: the autopilot sends its 1 Hz HEARTBEAT and the requested
  // streams at 20 Hz, the link spins.
  void tick() {
    if (autopilot_talks && clock.now() >= next_heartbeat) {
      ap->sendHeartbeat();
      next_heartbeat += std::chrono::seconds(1);
    }
    if (autopilot_talks && clock.now() >= next_report) {
      ap->sendPosition(reported_p_W, bootMs());
      next_report += milliseconds(50);
    }
    link->spinOnce();
    ap->drain(clock.now());
    clock.advance(milliseconds(10));
  }
  void comeUp() {
    ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kUp; }, milliseconds(600)));
  }
};

TEST_F(LinkFixture, ComesUpAnswersNodeInfoAndSendsNodeStatus) {
  EXPECT_EQ(link->state(), LinkState::kDown);
  comeUp();
  ASSERT_EQ(recorder.seen.size(), 1u);
  ASSERT_TRUE(ap->node.requestNodeInfo(42).isOk());
  run(milliseconds(3000));
  EXPECT_TRUE(ap->node_info);
  EXPECT_EQ(ap->node_name, "org.snbv.companion");
  EXPECT_GE(ap->companion_status.size(), 3u);  // >= 1 Hz over 3.1 s
  EXPECT_EQ(ap->companion_status.back().health, dronecan::NodeStatus::kOk);
  EXPECT_GE(ap->heartbeats, 6);  // MAVLink HEARTBEAT at 2 Hz
  VehicleState s;
  EXPECT_TRUE(link->vehicleState(s));
  link->setServiceHealth(dronecan::NodeStatus::kError);
  run(milliseconds(1100));
  EXPECT_EQ(ap->companion_status.back().health, dronecan::NodeStatus::kError);
}

TEST_F(LinkFixture, StreamsSetpointsAtTheConfiguredRateInNed) {
  comeUp();
  Setpoint sp;
  sp.p_W = {3.0, 4.0, 5.0};  // east, north, up
  sp.yaw_rad = 0.0;          // facing east
  ASSERT_TRUE(link->setSetpoint(sp).isOk());
  const std::size_t before = ap->setpoints.size();
  run(milliseconds(2000));
  const std::size_t n = ap->setpoints.size() - before;
  EXPECT_NEAR(static_cast<double>(n), 40.0, 1.0);  // 20 Hz
  EXPECT_NEAR(link->stats().setpoint_interval_min_s, 0.05, 1e-9);
  EXPECT_NEAR(link->stats().setpoint_interval_max_s, 0.05, 1e-9);
  const auto& m = ap->setpoints.back();
  EXPECT_FLOAT_EQ(m.x, 4.0f);   // north
  EXPECT_FLOAT_EQ(m.y, 3.0f);   // east
  EXPECT_FLOAT_EQ(m.z, -5.0f);  // down
  EXPECT_NEAR(m.yaw, M_PI / 2, 1e-6);
  EXPECT_EQ(m.coordinate_frame, mavlink::kFrameLocalNed);
  EXPECT_EQ(m.target_system, 1);
}

TEST_F(LinkFixture, SilentAutopilotTakesTheLinkDownWithinTimeoutThenHoldsOnRecovery) {
  comeUp();
  Setpoint sp;
  sp.p_W = {10.0, 0.0, 5.0};
  ASSERT_TRUE(link->setSetpoint(sp).isOk());
  run(milliseconds(500));
  // The autopilot goes silent; its last report was at most 50 ms before.
  autopilot_talks = false;
  const TimePoint silent_from = next_report - milliseconds(50);
  while (link->state() != LinkState::kDown) tick();
  const double detected_after_s = toSeconds(clock.now() - silent_from);
  EXPECT_LE(detected_after_s, config.autopilot_timeout_s + 0.011);  // one 10 ms tick
  EXPECT_GE(detected_after_s, config.autopilot_timeout_s - 0.011);
  EXPECT_EQ(recorder.seen.back(), LinkState::kDown);
  EXPECT_EQ(link->setSetpoint(sp).code(), StatusCode::kUnavailable);
  EXPECT_FALSE(link->goalsAllowed());
  const std::size_t streamed = ap->setpoints.size();
  run(milliseconds(1000));
  EXPECT_EQ(ap->setpoints.size(), streamed);  // nothing streamed while down
  run(milliseconds(1000));
  ASSERT_FALSE(ap->companion_status.empty());
  EXPECT_EQ(ap->companion_status.back().health, dronecan::NodeStatus::kOk);  // issue 15 point 4

  // Recovery: the vehicle drifted to (2, 1, 4); the link holds there, refusing goals.
  reported_p_W = {2.0, 1.0, 4.0};
  autopilot_talks = true;
  next_report = next_heartbeat = clock.now();
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kHolding; }, milliseconds(1500)));
  run(milliseconds(300));
  EXPECT_EQ(link->state(), LinkState::kHolding);
  EXPECT_EQ(recorder.seen.back(), LinkState::kHolding);
  EXPECT_EQ(link->setSetpoint(sp).code(), StatusCode::kUnavailable);
  ASSERT_GT(ap->setpoints.size(), streamed);
  const Setpoint held = ned::fromMavlink(ap->setpoints.back());
  EXPECT_TRUE(held.p_W.isApprox(reported_p_W, 1e-6));
  EXPECT_TRUE(held.v_W.isZero());
  EXPECT_GT(link->stats().hold_setpoints_sent, 0u);
  link->resumeAfterRecovery();
  EXPECT_TRUE(link->goalsAllowed());
  EXPECT_TRUE(link->setSetpoint(sp).isOk());
  EXPECT_EQ(link->stats().link_losses, 1u);
  EXPECT_EQ(link->stats().recoveries, 1u);
}

TEST_F(LinkFixture, NonFiniteSetpointsNeverLeave) {
  comeUp();
  Setpoint bad;
  bad.p_W.x() = std::nan("");
  EXPECT_EQ(link->setSetpoint(bad).code(), StatusCode::kInvalidArgument);
  run(milliseconds(200));
  EXPECT_TRUE(ap->setpoints.empty());
}

TEST_F(LinkFixture, NoAllocationPerCycle) {
  run(milliseconds(1500));
  Setpoint sp;
  sp.p_W = {1, 2, 3};
  ASSERT_TRUE(link->setSetpoint(sp).isOk());
  run(milliseconds(500));
  ap->setpoints.reserve(1000);
  ap->setpoint_times.reserve(1000);
  ap->companion_status.reserve(100);
  ap->tunnels.reserve(4096);
  ap->texts.reserve(100);
  ap->interval_requests.reserve(100);
  const std::size_t tunnels_before = ap->tunnels.size();
  testing::AllocationCounter heap;
  for (int i = 0; i < 300; ++i) {
    if (clock.now() >= next_report) {
      VehicleState s;
      std::uint8_t buf[mavlink::kMaxFrame];
      auto pos = ned::localPositionFromState(s);
      auto att = ned::attitudeFromState(s);
      pos.time_boot_ms = att.time_boot_ms = bootMs();
      std::size_t n = ap->tx.write(pos, buf, sizeof buf);
      (void)ap->node.sendTunnel(42, 0, buf, n);
      n = ap->tx.write(att, buf, sizeof buf);
      (void)ap->node.sendTunnel(42, 0, buf, n);
      next_report += milliseconds(50);
    }
    if (clock.now() >= next_heartbeat) {
      mavlink::Heartbeat hb;
      hb.custom_mode = 4;
      hb.base_mode = mavlink::kModeFlagSafetyArmed;
      std::uint8_t buf[mavlink::kMaxFrame];
      const std::size_t n = ap->tx.write(hb, buf, sizeof buf);
      (void)ap->node.sendTunnel(42, 0, buf, n);
      next_heartbeat += std::chrono::seconds(1);
    }
    link->spinOnce();
    ap->drain(clock.now());
    clock.advance(milliseconds(10));
  }
  const auto allocations = heap.count();
  EXPECT_EQ(allocations, 0u) << "tunnels " << tunnels_before << " -> " << ap->tunnels.size() << ", texts "
                             << ap->texts.size() << " " << (ap->texts.empty() ? "" : ap->texts.back());
  EXPECT_GT(link->stats().setpoints_sent, 50u);
}

// ---- Issue 15: ArduPilot over DroneCAN as it really behaves (CAN.md "What ArduPilot
// really does"); each test below failed on the code before the fix.

// Point 1 + 2. ArduPilot's AP_DroneCAN_serial.cpp update() sends protocol UNDEFINED (255),
// serial_id = CAN_D1_UC_S1_IDX, options LOCK_PORT; handle_tunnel_targetted() accepts a
// transfer only when serial_id equals its CAN_D1_UC_S1_IDX and the source is CAN_D1_UC_S1_NOD.
TEST_F(LinkFixture, Issue15AcceptsProtocolUndefinedAndSendsAndMatchesTheSerialId) {
  comeUp();  // every frame from the autopilot said protocol 255
  EXPECT_GT(link->stats().state_updates, 0u);
  ASSERT_FALSE(ap->tunnels.empty());
  for (const auto& tg : ap->tunnels) EXPECT_EQ(tg.serial_id, 0);  // the configured id, never -1
  // The same bytes on another serial_id are another port's: dropped and counted.
  const auto before = link->stats().state_updates;
  ap->serial_id = 3;
  autopilot_talks = true;
  run(milliseconds(600));
  EXPECT_EQ(link->stats().state_updates, before);
  EXPECT_GT(link->stats().transport_rejected, 0u);
  EXPECT_EQ(link->state(), LinkState::kDown);  // its streams no longer reach us
  // An out-of-range serial id can never leave.
  EXPECT_EQ(link->stats().send_failures, 0u);
  LinkConfig defaults;
  EXPECT_EQ(defaults.serial_id, 0);
}

// Point 3. Copter's SRn_* stream rates are 0 on this port: only HEARTBEAT comes unasked;
// the companion asks with MAV_CMD_SET_MESSAGE_INTERVAL (GCS_Common.cpp
// handle_command_set_message_interval) and reads the COMMAND_ACK.
TEST_F(LinkFixture, Issue15RequestsStreamsChecksEachAckAndRetries) {
  ap->ignore = 1;  // the first request is lost
  ap->refuse = 1;  // the second is refused
  run(milliseconds(400));
  EXPECT_EQ(link->state(), LinkState::kDown);  // HEARTBEAT alone is not contact
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kUp; }, milliseconds(2500)));
  ASSERT_GE(ap->interval_requests.size(), 4u);
  EXPECT_EQ(static_cast<std::uint32_t>(ap->interval_requests[0].param[0]), mavlink::AttitudeQuaternion::kId);
  EXPECT_FLOAT_EQ(ap->interval_requests[0].param[1], 50000.0f);  // 20 Hz [us]
  EXPECT_EQ(ap->interval_requests[0].target_system, 1);
  auto asked = [&](std::uint32_t msgid) {
    int n = 0;
    for (const auto& c : ap->interval_requests) n += static_cast<std::uint32_t>(c.param[0]) == msgid ? 1 : 0;
    return n;
  };
  EXPECT_EQ(asked(mavlink::AttitudeQuaternion::kId), 3);  // lost, refused, accepted
  EXPECT_EQ(asked(mavlink::LocalPositionNed::kId), 1);
  run(milliseconds(100));
  EXPECT_EQ(asked(mavlink::Heartbeat::kId), 1);  // 5 Hz: the mode is seen within 0.2 s
  EXPECT_FLOAT_EQ(ap->interval_requests.back().param[1], 200000.0f);
  EXPECT_EQ(link->stats().stream_requests_unanswered, 1u);
  EXPECT_EQ(link->stats().stream_requests_refused, 1u);
  EXPECT_EQ(link->stats().stream_requests_acked, 3u);
  EXPECT_TRUE(link->streamsAcked());
  // A stream stops (a GCS changed the rate): the link goes down after 0.5 s and asks again.
  ap->stream_att = false;
  const std::size_t requests = ap->interval_requests.size();
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kDown; }, milliseconds(700)));
  ASSERT_TRUE(runUntil([&] { return ap->interval_requests.size() > requests; }, milliseconds(200)));
  EXPECT_EQ(static_cast<std::uint32_t>(ap->interval_requests.back().param[0]),
            mavlink::AttitudeQuaternion::kId);
  EXPECT_EQ(link->stats().streams_stopped, 1u);
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kHolding; }, milliseconds(500)));
}

// Point 2 (supervision): the heartbeat (1 Hz) is supervised at heartbeat_timeout_s (3 s),
// the requested streams at autopilot_timeout_s (0.5 s).
TEST_F(LinkFixture, Issue15SupervisionKeyedOnStreamsAndHeartbeat) {
  comeUp();
  // Streams on, heartbeat gone: down after 3 s, not after 0.5 s.
  const TimePoint last_hb = next_heartbeat - std::chrono::seconds(1);
  next_heartbeat = clock.now() + std::chrono::hours(1);
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kDown; }, std::chrono::seconds(4)));
  EXPECT_NEAR(toSeconds(clock.now() - last_hb), config.heartbeat_timeout_s, 0.02);
}

// Point 4. AP_DroneCAN_DNA_Server::prearm_check refuses to arm ("Node N unhealthy!") while
// a node's NodeStatus health is not OK: our health is the service's, not the link's.
TEST_F(LinkFixture, Issue15NodeStatusHealthOkWhileTheLinkIsDownAndGetNodeInfoAnswered) {
  autopilot_talks = false;  // bench: the autopilot is not there (yet)
  run(milliseconds(3100));
  EXPECT_EQ(link->state(), LinkState::kDown);
  ASSERT_GE(ap->companion_status.size(), 3u);
  for (const auto& ns : ap->companion_status) EXPECT_EQ(ns.health, dronecan::NodeStatus::kOk);
  ASSERT_TRUE(ap->node.requestNodeInfo(42).isOk());
  run(milliseconds(100));
  EXPECT_TRUE(ap->node_info);
  link->setServiceHealth(dronecan::NodeStatus::kError);  // a real fault of the companion
  run(milliseconds(1100));
  EXPECT_EQ(ap->companion_status.back().health, dronecan::NodeStatus::kError);
}

// Point 6. ArduCopter acts on SET_POSITION_TARGET_LOCAL_NED only armed in GUIDED
// (custom_mode 4, mode_guided.cpp); the companion reads the mode from HEARTBEAT, sends
// nothing outside it, and after a return to GUIDED holds where the vehicle is (the old
// goal never goes out again) until the planner resumes from there.
TEST_F(LinkFixture, Issue15SetpointsOnlyArmedInGuidedAndNoOldGoalAfterComingBack) {
  ap->custom_mode = 0;  // STABILIZE, armed: the pilot flies
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kStandby; }, milliseconds(600)));
  Setpoint old_goal;
  old_goal.p_W = {10.0, 0.0, 5.0};
  EXPECT_EQ(link->setSetpoint(old_goal).code(), StatusCode::kUnavailable);
  run(milliseconds(500));
  EXPECT_TRUE(ap->setpoints.empty());
  ap->custom_mode = 4;  // GUIDED: the companion flies
  ap->sendHeartbeat();
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kUp; }, milliseconds(100)));
  ASSERT_TRUE(link->setSetpoint(old_goal).isOk());
  run(milliseconds(300));
  ASSERT_FALSE(ap->setpoints.empty());
  ap->custom_mode = 5;  // LOITER: the pilot takes over
  ap->sendHeartbeat();
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kStandby; }, milliseconds(100)));
  const std::size_t before = ap->setpoints.size();
  run(milliseconds(500));
  EXPECT_LE(ap->setpoints.size(), before + 1);  // at most one already on the bus
  EXPECT_EQ(link->stats().control_losses, 1u);
  reported_p_W = {1.0, 2.0, 3.0};  // where the pilot left it
  run(milliseconds(100));
  ap->custom_mode = 4;  // back to GUIDED
  ap->sendHeartbeat();
  const std::size_t at_return = ap->setpoints.size();
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kHolding; }, milliseconds(100)));
  EXPECT_EQ(link->setSetpoint(old_goal).code(), StatusCode::kUnavailable);
  run(milliseconds(500));
  ASSERT_GT(ap->setpoints.size(), at_return);
  for (std::size_t i = at_return; i < ap->setpoints.size(); ++i) {
    const Setpoint sent = ned::fromMavlink(ap->setpoints[i]);
    EXPECT_TRUE(sent.p_W.isApprox(reported_p_W, 1e-5)) << sent.p_W.transpose();  // a hold, not the old goal
  }
  link->resumeAfterRecovery();
  EXPECT_TRUE(link->goalsAllowed());
  // Every mode change was told to the ground station.
  run(std::chrono::seconds(2));
  bool paused = false;
  for (const auto& t : ap->texts) paused = paused || t.find("paused") != std::string::npos;
  EXPECT_TRUE(paused);
}

// Point 6 (onboard failure): the first thing sent is a hold at the current position.
TEST_F(LinkFixture, Issue15HoldNowSendsAHoldAtOnce) {
  comeUp();
  Setpoint sp;
  sp.p_W = {10.0, 0.0, 5.0};
  ASSERT_TRUE(link->setSetpoint(sp).isOk());
  run(milliseconds(205));
  reported_p_W = {0.5, 0.5, 2.0};
  run(milliseconds(100));
  const std::size_t before = ap->setpoints.size();
  ASSERT_TRUE(link->holdNow().isOk());
  ap->drain(clock.now());
  ASSERT_EQ(ap->setpoints.size(), before + 1);  // at once, not at the stream's next slot
  EXPECT_TRUE(ned::fromMavlink(ap->setpoints.back()).p_W.isApprox(reported_p_W, 1e-5));
}

// Streams come one by one: a position before any attitude must not give a state with a
// made-up (identity) attitude, which the planner would fly from (a yaw jump at start-up).
TEST_F(LinkFixture, Issue15NoVehicleStateBeforeTheAttitudeStream) {
  ap->ignore = 1000;  // nothing acknowledged: the test streams by hand
  ap->stream_pos = true;
  run(milliseconds(500));
  VehicleState s;
  EXPECT_FALSE(link->vehicleState(s));
  ap->stream_att = true;
  run(milliseconds(200));
  EXPECT_TRUE(link->vehicleState(s));
}

// STATUSTEXT to the ground station: rate-limited, never a flood.
TEST_F(LinkFixture, Issue15StatusTextIsRateLimited) {
  comeUp();
  run(std::chrono::seconds(2));
  const std::size_t before = ap->texts.size();
  for (int i = 0; i < 100; ++i) {
    link->statusText(mavlink::kSevInfo, "snbv: target found");
    tick();
  }
  run(milliseconds(100));
  EXPECT_LE(ap->texts.size() - before, 2u);  // 1.1 s at one per second
  EXPECT_GE(link->stats().statustexts_dropped, 90u);
  run(std::chrono::seconds(5));
  EXPECT_LE(ap->texts.size() - before, 5u);  // the queue of 4 drained at one per second
}

TEST(LinkConfigSchema, NewKeysAreDescribed) {
  const auto& schema = linkSchema();
  for (const char* key :
       {"heartbeat_rate_hz", "mavlink_sysid", "mavlink_compid", "autopilot_sysid", "autopilot_compid",
        "can_fd", "tx_retry_timeout_s", "tx_ring_frames", "rx_ring_frames"}) {
    const config::Entry* e = schema.find(key);
    ASSERT_NE(e, nullptr) << key;
    EXPECT_FALSE(e->help.empty()) << key;
  }
}

// The link section is strict: every bad value is refused with a message naming the key.
TEST(LinkConfigSchema, BadValuesAreRefusedWithTheKeyNamed) {
  const auto& schema = linkSchema();
  auto good =
      config::loadText("transport: emulated\nemulated_bus: /tmp/bus\nnode_id: 42\nautopilot_node_id: 10\n",
                       "link.yaml", schema);
  ASSERT_TRUE(good) << good.error().message();
  EXPECT_EQ(good->transport, LinkTransportKind::kEmulated);
  struct Bad {
    const char* yaml;
    const char* key;
  };
  for (const Bad& b : std::initializer_list<Bad>{
           {"node_id: 0\n", "node_id"},
           {"node_id: 128\n", "node_id"},
           {"autopilot_node_id: 42\n", "autopilot_node_id"},  // the same as ours
           {"setpoint_rate_hz: 2\n", "setpoint_rate_hz"},
           {"setpoint_rate_hz: 500\n", "setpoint_rate_hz"},
           {"autopilot_timeout_s: 0.01\n", "autopilot_timeout_s"},
           {"node_status_rate_hz: 0.5\n", "node_status_rate_hz"},
           {"transport: can\n", "transport"},
           {"interface: a_much_too_long_name\n", "interface"},
           {"serial_id: -1\n", "serial_id"},  // ArduPilot matches CAN_D1_UC_S1_IDX >= 0
           {"serial_id: 16\n", "serial_id"},  // the field is int5
           {"heartbeat_timeout_s: 0.2\n", "heartbeat_timeout_s"},
           {"tx_ring_frames: 8\n", "tx_ring_frames"},
           {"mavlink_sysid: 0\n", "mavlink_sysid"},
           {"setpoint_rate: 20\n", "setpoint_rate"},  // unknown key
       }) {
    auto r = config::loadText(b.yaml, "link.yaml", schema);
    ASSERT_FALSE(r) << b.yaml;
    EXPECT_NE(r.error().message().find(b.key), std::string::npos) << b.yaml << " -> " << r.error().message();
  }
}

}  // namespace
}  // namespace snbv
