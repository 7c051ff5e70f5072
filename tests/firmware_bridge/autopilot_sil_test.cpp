// SIL of the whole link: AutopilotLink <-> emulated bus <-> EmulatedAutopilot <-> a
// kinematic vehicle double, in lockstep on a ManualClock (10 ms ticks, no sleeps).
// Fault tests: companion silent, autopilot silent, corrupted/truncated/duplicated/
// reordered frames, a bus flooded with foreign ids.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include "snbv/firmware_bridge/autopilot_link.hpp"
#include "snbv/firmware_bridge/dronecan.hpp"
#include "snbv/firmware_bridge/emulated_bus.hpp"
#include "snbv/sim_autopilot/emulated_autopilot.hpp"
#include "snbv/testing/allocation_counter.hpp"
#include "temp_dir.hpp"

namespace snbv {
namespace {

using std::chrono::milliseconds;
constexpr Duration kTick = milliseconds(10);

// Kinematic multirotor double: first-order tracking of the commanded position plus the
// velocity feed-forward, 5 m/s limit, ground at z = 0.
class FakeVehicle final : public sim::VehiclePort {
 public:
  void command(const Setpoint& sp) noexcept override {
    last = sp;
    ++commands;
    all_finite = all_finite && sp.p_W.allFinite() && sp.v_W.allFinite() && std::isfinite(sp.yaw_rad);
  }
  [[nodiscard]] VehicleState state() const noexcept override { return s; }
  bool setArmed(bool armed) noexcept override {
    s.armed = armed;
    return true;
  }
  void step(double dt) {
    if (!s.armed || commands == 0) {
      s.v_W.setZero();
      return;
    }
    Eigen::Vector3d v = last.v_W + 2.0 * (last.p_W - s.p_W_B);
    if (v.norm() > 5.0) v *= 5.0 / v.norm();
    s.v_W = v;
    s.p_W_B += v * dt;
    if (s.p_W_B.z() < 0.0) {
      s.p_W_B.z() = 0.0;
      s.v_W.z() = std::max(0.0, s.v_W.z());
    }
    s.q_W_B = Eigen::Quaterniond(Eigen::AngleAxisd(last.yaw_rad, Eigen::Vector3d::UnitZ()));
  }
  VehicleState s;
  Setpoint last;
  std::uint64_t commands = 0;
  bool all_finite = true;
};

struct Sil : ::testing::Test {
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
  void run(Duration d) {
    const TimePoint end = clock.now() + d;
    while (clock.now() < end) tick();
  }
  template <typename Pred>
  bool runUntil(Pred pred, Duration limit) {
    const TimePoint end = clock.now() + limit;
    while (clock.now() < end) {
      tick();
      if (pred()) return true;
    }
    return false;
  }
  bool acked(std::uint16_t command) {
    mavlink::CommandAck a;
    return link->lastAck(command, a) && a.result == mavlink::kResultAccepted;
  }
  void takeOff(double alt_m) {
    ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kUp; }, std::chrono::seconds(1)));
    ASSERT_TRUE(link->setGuidedMode().isOk());
    ASSERT_TRUE(runUntil([&] { return acked(mavlink::kCmdDoSetMode); }, std::chrono::seconds(1)));
    ASSERT_TRUE(link->arm(true).isOk());
    ASSERT_TRUE(runUntil([&] { return acked(mavlink::kCmdComponentArmDisarm); }, std::chrono::seconds(1)));
    ASSERT_TRUE(ap->armed());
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

TEST_F(Sil, SetpointsAreRejectedWhileDisarmed) {
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kUp; }, std::chrono::seconds(1)));
  Setpoint sp;
  sp.p_W = {1, 2, 3};
  ASSERT_TRUE(link->setSetpoint(sp).isOk());
  run(std::chrono::seconds(2));
  EXPECT_GT(link->stats().setpoints_sent, 30u);
  EXPECT_EQ(ap->stats().setpoints_rejected_disarmed, link->stats().setpoints_sent);
  EXPECT_EQ(vehicle.commands, 0u);
  const auto& text = link->autopilot().last_text.text;
  EXPECT_EQ(std::string(text.data(), strnlen(text.data(), text.size())), "Setpoint rejected: disarmed");
  // Arming outside GUIDED is refused too.
  ASSERT_TRUE(link->arm(true).isOk());
  run(milliseconds(100));
  mavlink::CommandAck a;
  ASSERT_TRUE(link->lastAck(mavlink::kCmdComponentArmDisarm, a));
  EXPECT_EQ(a.result, mavlink::kResultDenied);
}

TEST_F(Sil, CompanionSilentTriggersFailsafeWithinOneSecondThenLands) {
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
  ap_config.setpoint_failsafe = false;  // heartbeat failsafe only
  ap = std::make_unique<sim::EmulatedAutopilot>(ap_config, autopilot_port, clock, vehicle);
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
  ASSERT_TRUE(runUntil([&] { return link->state() == LinkState::kHolding; }, std::chrono::seconds(1)));
  run(milliseconds(500));
  EXPECT_GT(link->stats().hold_setpoints_sent, 0u);
  EXPECT_TRUE(vehicle.last.p_W.isApprox(at_recovery, 0.05)) << vehicle.last.p_W.transpose();
  EXPECT_TRUE(vehicle.last.v_W.isZero());
  EXPECT_EQ(ap->failsafe(), sim::Failsafe::kNone);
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

}  // namespace
}  // namespace snbv
