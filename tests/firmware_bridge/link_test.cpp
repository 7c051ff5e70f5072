// Link supervision against a scripted autopilot on the emulated bus, in lockstep on a
// ManualClock (deterministic, no sleeps).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "snbv/config/loader.hpp"
#include "snbv/firmware_bridge/autopilot_link.hpp"
#include "snbv/firmware_bridge/config_schema.hpp"
#include "snbv/firmware_bridge/emulated_bus.hpp"
#include "snbv/firmware_bridge/ned.hpp"
#include "snbv/testing/allocation_counter.hpp"
#include "temp_dir.hpp"

namespace snbv {
namespace {

using std::chrono::milliseconds;

struct Recorder : LinkListener {
  std::vector<LinkState> seen;
  void onLinkState(LinkState s) noexcept override { seen.push_back(s); }
};

// The autopilot's side, scripted: a DroneCAN node 10 speaking MAVLink as system 1/1.
struct ScriptedAutopilot {
  dronecan::DroneCanNode node;
  mavlink::Sender tx{1, 1};
  mavlink::Parser rx;
  std::vector<mavlink::SetPositionTargetLocalNed> setpoints;
  std::vector<TimePoint> setpoint_times;
  std::vector<dronecan::NodeStatus> companion_status;
  int heartbeats = 0;
  bool node_info = false;
  std::string node_name;

  explicit ScriptedAutopilot(CanBus& bus) : node(bus, 10) {}

  template <typename M>
  void send(const M& m) {
    std::uint8_t buf[mavlink::kMaxFrame];
    const std::size_t n = tx.write(m, buf, sizeof buf);
    ASSERT_TRUE(node.sendTunnel(42, -1, buf, n).isOk());
  }
  void sendPosition(const Eigen::Vector3d& p_W) {
    VehicleState s;
    s.p_W_B = p_W;
    send(ned::localPositionFromState(s));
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
        if (!node.tunnelFor(t, tg)) continue;
        rx.push(tg.buffer.data(), tg.buffer_len);
        mavlink::Frame f;
        while (rx.poll(f)) {
          mavlink::SetPositionTargetLocalNed sp;
          mavlink::Heartbeat hb;
          if (unpack(f, sp)) {
            setpoints.push_back(sp);
            setpoint_times.push_back(now);
          } else if (unpack(f, hb)) {
            ++heartbeats;
          }
        }
      }
    }
  }
};

struct LinkFixture : ::testing::Test {
  testing::TempDir dir;
  ManualClock clock{TimePoint{std::chrono::seconds(10)}};
  EmulatedBusHub hub{dir.file("hub")};
  EmulatedBusPort companion_port{clock, dir.file("hub"), dir.file("companion")};
  EmulatedBusPort autopilot_port{clock, dir.file("hub"), dir.file("autopilot")};
  LinkConfig config = [] {
    LinkConfig c;
    c.transport = CanTransport::kEmulated;
    return c;
  }();
  std::unique_ptr<AutopilotLink> link;
  std::unique_ptr<ScriptedAutopilot> ap;
  Recorder recorder;
  bool autopilot_talks = true;
  Eigen::Vector3d reported_p_W{0, 0, 0};
  TimePoint next_report{};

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
    next_report = clock.now();
  }

  // One 10 ms lockstep tick: the autopilot reports its position at 20 Hz, the link spins.
  void tick() {
    if (autopilot_talks && clock.now() >= next_report) {
      ap->sendPosition(reported_p_W);
      next_report += milliseconds(50);
    }
    link->spinOnce();
    ap->drain(clock.now());
    clock.advance(milliseconds(10));
  }
  void run(Duration d) {
    const TimePoint end = clock.now() + d;
    while (clock.now() < end) tick();
  }
};

TEST_F(LinkFixture, ComesUpAnswersNodeInfoAndSendsNodeStatus) {
  EXPECT_EQ(link->state(), LinkState::kDown);
  run(milliseconds(100));
  EXPECT_EQ(link->state(), LinkState::kUp);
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
  run(milliseconds(100));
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
  run(milliseconds(100));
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
  EXPECT_EQ(ap->companion_status.back().health, dronecan::NodeStatus::kWarning);

  // Recovery: the vehicle drifted to (2, 1, 4); the link holds there, refusing goals.
  reported_p_W = {2.0, 1.0, 4.0};
  autopilot_talks = true;
  next_report = clock.now();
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
  run(milliseconds(100));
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
  testing::AllocationCounter heap;
  for (int i = 0; i < 300; ++i) {
    if (clock.now() >= next_report) {
      VehicleState s;
      std::uint8_t buf[mavlink::kMaxFrame];
      const std::size_t n = ap->tx.write(ned::localPositionFromState(s), buf, sizeof buf);
      (void)ap->node.sendTunnel(42, -1, buf, n);
      next_report += milliseconds(50);
    }
    link->spinOnce();
    ap->drain(clock.now());
    clock.advance(milliseconds(10));
  }
  const auto allocations = heap.count();
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(link->stats().setpoints_sent, 50u);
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
  auto good = config::loadText("transport: emulated\nemulated_bus: /tmp/bus\nnode_id: 42\nautopilot_node_id: 10\n",
                               "link.yaml", schema);
  ASSERT_TRUE(good) << good.error().message();
  EXPECT_EQ(good->transport, CanTransport::kEmulated);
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
           {"serial_id: -2\n", "serial_id"},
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
