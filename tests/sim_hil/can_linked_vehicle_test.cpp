// The SIL vehicle dynamics flown by the emulated autopilot through the real link
// (AutopilotLink <-> emulated CAN bus <-> EmulatedAutopilot <-> DynamicsPort), in lockstep
// on a ManualClock: take-off, a position setpoint stream, the setpoint-loss failsafe, and a
// LockstepLoop run (deterministic, allocation-free per cycle).
#include "snbv/sim_autopilot/can_linked_vehicle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "snbv/sim_hil/scene.hpp"
#include "snbv/testing/allocation_counter.hpp"
#include "snbv/testing/tick_runner.hpp"

namespace snbv::sim {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
constexpr Duration kTick = milliseconds(10);

double yawOf(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

struct Linked : ::testing::Test, snbv::testing::TickRunner<Linked> {
  ManualClock clock;
  VehicleDynamics dynamics{DynamicsConfig{}, Eigen::Vector3d(0.0, 0.0, 0.0), 0.0};
  // ArduPilot has no companion-loss failsafe; these tests switch on the one a user's Lua
  // script would add (the emulator's companion_failsafe), to fly its hold-then-land.
  CanLinkedVehicleConfig config = [] {
    CanLinkedVehicleConfig c;
    c.autopilot.companion_failsafe = true;
    return c;
  }();
  std::unique_ptr<CanLinkedVehicle> vehicle;
  bool stream = false;  // send `goal` every tick
  Setpoint goal;

  void SetUp() override {
    vehicle = std::make_unique<CanLinkedVehicle>(config, clock, dynamics);
    ASSERT_TRUE(vehicle->open().isOk());
  }
  void tick() {
    const TimePoint t = clock.now() + kTick;
    dynamics.advanceTo(t);
    if (stream) (void)vehicle->sendSetpoint(goal);
    const std::uint64_t sent = vehicle->linkStats().setpoints_sent;
    vehicle->step(t);
    if (vehicle->linkStats().setpoints_sent != sent) last_setpoint_tx = t;
  }
  TimePoint last_setpoint_tx{};  // when the link last streamed a setpoint
  bool acked(std::uint16_t command) {
    mavlink::CommandAck a;
    return vehicle->link().lastAck(command, a) && a.result == mavlink::kResultAccepted;
  }
  const VehicleState& truth() const { return dynamics.state(); }
  void takeOff(double alt_m) {
    ASSERT_TRUE(runUntil([&] { return vehicle->linkState() == LinkState::kStandby; }, seconds(2)));
    ASSERT_TRUE(vehicle->link().setGuidedMode().isOk());
    ASSERT_TRUE(runUntil([&] { return acked(mavlink::kCmdDoSetMode); }, seconds(1)));
    ASSERT_TRUE(vehicle->link().arm(true).isOk());
    ASSERT_TRUE(runUntil([&] { return acked(mavlink::kCmdComponentArmDisarm); }, seconds(1)));
    ASSERT_TRUE(vehicle->autopilot().armed());
    ASSERT_TRUE(vehicle->link().takeoff(alt_m).isOk());
    ASSERT_TRUE(runUntil([&] { return acked(mavlink::kCmdNavTakeoff); }, seconds(1)));
    ASSERT_TRUE(runUntil(
        [&] { return std::abs(truth().p_W_B.z() - alt_m) < 0.03 && truth().v_W.norm() < 0.05; }, seconds(10)))
        << truth().p_W_B.transpose();
  }
};

TEST_F(Linked, ArmAndTakeOffToOneMetreThroughTheLink) {
  const TimePoint t0 = clock.now();
  takeOff(1.0);
  std::printf("take-off to 1 m: settled after %.2f s at z = %.4f m\n", toSeconds(clock.now() - t0),
              truth().p_W_B.z());
  EXPECT_NEAR(truth().p_W_B.head<2>().norm(), 0.0, 0.02);
  EXPECT_TRUE(vehicle->link().autopilot().armed);
  EXPECT_EQ(vehicle->link().autopilot().custom_mode, 4u);  // GUIDED
  EXPECT_GT(vehicle->port().commands(), 100u);
  VehicleState seen;
  ASSERT_TRUE(vehicle->link().vehicleState(seen));  // the state came back over CAN
  EXPECT_NEAR(seen.p_W_B.z(), truth().p_W_B.z(), 0.01);
  EXPECT_EQ(dynamics.rejectedSetpoints(), 0u);
  EXPECT_EQ(vehicle->autopilot().node().rxStats().crc_mismatch, 0u);
}

TEST_F(Linked, PositionStreamFliesTheDynamicsToTheTarget) {
  takeOff(1.0);
  goal.p_W = {3.0, 2.0, 1.5};
  goal.yaw_rad = 0.5;
  stream = true;
  const TimePoint t0 = clock.now();
  ASSERT_TRUE(runUntil([&] { return (truth().p_W_B - goal.p_W).norm() < 0.05; }, seconds(20)));
  const double reach_s = toSeconds(clock.now() - t0);
  run(seconds(3));
  const double err_m = (truth().p_W_B - goal.p_W).norm();
  const double yaw_err = std::abs(yawOf(truth().q_W_B) - goal.yaw_rad);
  std::printf(
      "3.6 m leg: within 5 cm after %.2f s; 3 s later error %.4f m, yaw error %.4f rad, speed %.4f m/s, "
      "max speed %.3f m/s\n",
      reach_s, err_m, yaw_err, truth().v_W.norm(), dynamics.limits().max_speed_mps);
  EXPECT_LT(err_m, 0.02);
  EXPECT_LT(yaw_err, 0.01);
  EXPECT_LT(truth().v_W.norm(), 0.02);
  EXPECT_TRUE(vehicle->port().flown().p_W.isApprox(goal.p_W, 1e-6));  // through NED and back (float)
  EXPECT_LE(dynamics.limits().max_speed_mps, dynamics.config().limits.max_velocity_mps * 1.05);
  EXPECT_GT(vehicle->autopilot().stats().setpoints_accepted, 100u);
  EXPECT_EQ(vehicle->autopilot().stats().setpoints_invalid, 0u);
  EXPECT_EQ(dynamics.rejectedSetpoints(), 0u);
  const LinkStats& ls = vehicle->linkStats();
  std::printf("setpoint interval %.3f..%.3f s, %llu sent\n", ls.setpoint_interval_min_s,
              ls.setpoint_interval_max_s, static_cast<unsigned long long>(ls.setpoints_sent));
}

TEST_F(Linked, StoppedStreamMakesTheAutopilotHoldThenLandTheRealVehicle) {
  takeOff(1.0);
  goal.p_W = {1.0, 0.0, 1.5};
  stream = true;
  ASSERT_TRUE(runUntil([&] { return (truth().p_W_B - goal.p_W).norm() < 0.03; }, seconds(15)));
  run(seconds(1));
  stream = false;
  vehicle->clearSetpoint();
  ASSERT_TRUE(runUntil([&] { return vehicle->autopilot().failsafe() != Failsafe::kNone; }, seconds(3)));
  const TimePoint last_sent = last_setpoint_tx;
  const double after_s = toSeconds(vehicle->autopilot().failsafeSince() - last_sent);
  const double timeout_s = config.autopilot.companion_timeout_s;
  EXPECT_GE(after_s, timeout_s - toSeconds(kTick));
  EXPECT_LE(after_s, timeout_s + toSeconds(kTick));
  EXPECT_EQ(vehicle->autopilot().mode(), CopterMode::kBrake);
  const Eigen::Vector3d hold = truth().p_W_B;
  double hold_drift_m = 0.0;
  ASSERT_TRUE(runUntil(
      [&] {
        hold_drift_m = std::max(hold_drift_m, (truth().p_W_B - hold).norm());
        return vehicle->autopilot().failsafe() == Failsafe::kLand;
      },
      seconds(5)));
  const double hold_s = toSeconds(clock.now() - vehicle->autopilot().failsafeSince());
  double min_z = truth().p_W_B.z(), max_descent_mps = 0.0;
  ASSERT_TRUE(runUntil(
      [&] {
        min_z = std::min(min_z, truth().p_W_B.z());
        max_descent_mps = std::max(max_descent_mps, -truth().v_W.z());
        return !vehicle->autopilot().armed();
      },
      seconds(10)));
  std::printf(
      "failsafe %.3f s after the last setpoint; held %.2f s (drift %.4f m); landed at z = %.3f m "
      "(lowest %.3f m, fastest descent %.3f m/s), %.3f m from the hold point\n",
      after_s, hold_s, hold_drift_m, truth().p_W_B.z(), min_z, max_descent_mps,
      (truth().p_W_B - hold).head<2>().norm());
  EXPECT_GT(min_z, -0.03);  // touched down, did not sink through the ground
  EXPECT_LT(max_descent_mps, config.autopilot.land_speed_mps * 1.1);
  EXPECT_LT(hold_drift_m, 0.05);
  EXPECT_NEAR(hold_s, config.autopilot.failsafe_hold_s, 0.02);
  EXPECT_LT(truth().p_W_B.z(), config.autopilot.landed_tolerance_m);
  EXPECT_LT((truth().p_W_B - hold).head<2>().norm(), 0.05);
  EXPECT_FALSE(vehicle->port().armed());
  run(seconds(2));
  EXPECT_NEAR(truth().p_W_B.z(), config.autopilot.ground_z_m, 0.01);  // disarmed: settled onto the ground
  EXPECT_FALSE(vehicle->link().autopilot().armed);                    // the link heard it (HEARTBEAT)
  EXPECT_EQ(vehicle->autopilot().stats().failsafes, 1u);
}

// --- the LockstepLoop with the link in the path ---------------------------------------

// A waypoint after one plan; it hashes every state it sees.
class OneWaypoint final : public OnboardSide {
 public:
  OneWaypoint(Eigen::Vector3d start, Eigen::Vector3d wp, double yaw) : start_(start), wp_(wp), yaw_(yaw) {}
  void onFrame(const SimFrame&, const VehicleState&) override { ++frames; }
  Setpoint onControl(const VehicleState& s) override {
    hash = fnv(hash, s.p_W_B.data(), 3 * sizeof(double));
    hash = fnv(hash, s.q_W_B.coeffs().data(), 4 * sizeof(double));
    Setpoint sp;
    sp.stamp = s.stamp;
    sp.p_W = ready_ ? wp_ : start_;
    sp.yaw_rad = yaw_;
    return sp;
  }
  bool planDue(TimePoint) override { return !planned_; }
  void plan(TimePoint) override { planned_ = true; }
  void planReady(TimePoint) override { ready_ = true; }

  static std::uint64_t fnv(std::uint64_t h, const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001B3ull;
    return h;
  }
  std::uint64_t hash = 0xCBF29CE484222325ull;
  int frames = 0;

 private:
  Eigen::Vector3d start_, wp_;
  double yaw_;
  bool planned_ = false, ready_ = false;
};

struct LinkedFlight {
  std::uint64_t hash = 0;
  VehicleState final_state;
  std::uint64_t allocations = ~0ull;
  LinkStats link;
  AutopilotStats autopilot;
  std::uint64_t refused = 0;
  std::uint64_t commands = 0;
  std::size_t collisions = 0;
};

LinkedFlight flyLinked(const Scene& scene, const Eigen::Vector3d& wp) {
  SimCameraConfig cc;
  cc.geometry.depth_width_px = 106;
  cc.geometry.depth_height_px = 60;
  cc.rgb_width_px = 80;
  cc.rgb_height_px = 45;
  auto camera = SimCamera::create(scene, cc);
  EXPECT_TRUE(camera);
  ManualClock clock;
  VehicleDynamics dynamics(DynamicsConfig{}, scene.start_p_W, scene.start_yaw_rad);
  CollisionMonitor collisions(scene, 0.3);
  FixedCostTimer timer(milliseconds(200));
  LockstepConfig lc;
  lc.duration_s = 6.0;
  LockstepLoop loop(lc, clock, dynamics, *camera.value(), collisions, timer);
  CanLinkedVehicleConfig vc;
  vc.autopilot.airborne_start = true;  // missions start hovering at the scene's start pose
  CanLinkedVehicle vehicle(vc, clock, dynamics);
  EXPECT_TRUE(vehicle.open().isOk());
  OneWaypoint mission(scene.start_p_W, wp, scene.start_yaw_rad);
  CanLinkedOnboard onboard(mission, vehicle);
  loop.runFor(onboard, seconds(2));  // warm-up: link up, stream running, every slot used
  LinkedFlight r;
  {
    testing::AllocationCounter heap;
    loop.run(onboard);
    r.allocations = heap.count();
  }
  r.hash = mission.hash;
  r.final_state = dynamics.state();
  r.link = vehicle.linkStats();
  r.autopilot = vehicle.autopilot().stats();
  r.refused = onboard.refused();
  r.commands = vehicle.port().commands();
  r.collisions = collisions.eventCount();
  return r;
}

TEST(LinkedLockstep, RunThroughTheLinkIsDeterministicAndAllocationFree) {
  auto scene = loadScene(scenePath(std::string(SNBV_SOURCE_DIR) + "/config/scenes", "kitchen_dining"));
  ASSERT_TRUE(scene) << scene.error();
  const Eigen::Vector3d wp = scene.value().start_p_W + Eigen::Vector3d(1.0, 0.5, 0.2);
  const LinkedFlight a = flyLinked(scene.value(), wp);
  const LinkedFlight b = flyLinked(scene.value(), wp);
  std::printf(
      "6 s lockstep through the link: %llu setpoints sent, %llu accepted, %llu refused before contact, "
      "final error %.4f m, allocations after warm-up %llu\n",
      static_cast<unsigned long long>(a.link.setpoints_sent),
      static_cast<unsigned long long>(a.autopilot.setpoints_accepted),
      static_cast<unsigned long long>(a.refused), (a.final_state.p_W_B - wp).norm(),
      static_cast<unsigned long long>(a.allocations));
  EXPECT_EQ(a.allocations, 0u);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(std::memcmp(a.final_state.p_W_B.data(), b.final_state.p_W_B.data(), 3 * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.final_state.q_W_B.coeffs().data(), b.final_state.q_W_B.coeffs().data(),
                        4 * sizeof(double)),
            0);
  EXPECT_EQ(a.link.setpoints_sent, b.link.setpoints_sent);
  EXPECT_EQ(a.autopilot.setpoints_accepted, b.autopilot.setpoints_accepted);
  EXPECT_EQ(a.autopilot.telemetry_sent, b.autopilot.telemetry_sent);
  // The vehicle flew the autopilot's commands, and they led it to the waypoint.
  EXPECT_GE(a.link.setpoints_sent, 115u);  // 20 Hz for ~6 s
  EXPECT_EQ(a.autopilot.setpoints_accepted, a.link.setpoints_sent);
  EXPECT_EQ(a.autopilot.failsafes, 0u);
  EXPECT_LE(a.refused, 2u);  // only before the first contact
  EXPECT_GT(a.commands, 250u);
  EXPECT_LT((a.final_state.p_W_B - wp).norm(), 0.05);
  EXPECT_EQ(a.collisions, 0u);
}

// The onboard side behind CanLinkedOnboard sees the link's state, never the simulator's:
// it records what it gets and (privileged, for the test) the truth at that instant.
class Recorder final : public OnboardSide {
 public:
  Recorder(const VehicleDynamics& truth, const CanLinkedVehicle& vehicle, Eigen::Vector3d wp, double yaw)
      : truth_(truth), vehicle_(vehicle), wp_(wp), yaw_(yaw) {}
  void onFrame(const SimFrame& frame, const VehicleState& s) override {
    ++frames;
    Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
    T_W_B.linear() = s.q_W_B.toRotationMatrix();
    T_W_B.translation() = s.p_W_B;
    max_frame_pose_vs_state_m =
        std::max(max_frame_pose_vs_state_m,
                 (frame.depth.T_W_C.translation() - (T_W_B * vehicle_.T_B_C()).translation()).norm());
    max_frame_vs_true_camera_m = std::max(
        max_frame_vs_true_camera_m, (frame.depth.T_W_C.translation() - truth_.T_W_C().translation()).norm());
    frame_stamp_mismatch += s.stamp != frame.depth.stamp;
    privileged_buffers += frame.depth_true_m.size() + frame.depth_object.size() + frame.rgb_object.size();
    depth_view_ok += frame.depth.depth_m != nullptr && frame.masks.mask_index != nullptr;
  }
  Setpoint onControl(const VehicleState& s) override {
    ++ticks;
    VehicleState expected;
    link_mismatch += !vehicle_.estimatedState(s.stamp, expected) || expected.p_W_B != s.p_W_B ||
                     !expected.q_W_B.coeffs().isApprox(s.q_W_B.coeffs(), 0.0);
    const double err = (s.p_W_B - truth_.state().p_W_B).norm();
    last_error_m = err;
    max_error_m = std::max(max_error_m, err);
    equal_to_truth += s.p_W_B == truth_.state().p_W_B;
    stamp_mismatch += s.stamp != truth_.state().stamp;
    Setpoint sp;
    sp.stamp = s.stamp;
    sp.p_W = ready_ ? wp_ : s.p_W_B;
    sp.yaw_rad = yaw_;
    return sp;
  }
  bool planDue(TimePoint) override { return !planned_; }
  void plan(TimePoint) override { planned_ = true; }
  void planReady(TimePoint) override { ready_ = true; }

  int frames = 0, ticks = 0, link_mismatch = 0, equal_to_truth = 0, stamp_mismatch = 0,
      frame_stamp_mismatch = 0;
  int depth_view_ok = 0;
  std::size_t privileged_buffers = 0;
  double max_error_m = 0.0, last_error_m = 0.0, max_frame_pose_vs_state_m = 0.0,
         max_frame_vs_true_camera_m = 0.0;

 private:
  const VehicleDynamics& truth_;
  const CanLinkedVehicle& vehicle_;
  Eigen::Vector3d wp_;
  double yaw_;
  bool planned_ = false, ready_ = false;
};

TEST(LinkedLockstep, OnboardSideFliesOnTheStateTheLinkReports) {
  auto scene = loadScene(scenePath(std::string(SNBV_SOURCE_DIR) + "/config/scenes", "kitchen_dining"));
  ASSERT_TRUE(scene) << scene.error();
  SimCameraConfig cc;
  cc.geometry.depth_width_px = 106;
  cc.geometry.depth_height_px = 60;
  cc.rgb_width_px = 80;
  cc.rgb_height_px = 45;
  auto camera = SimCamera::create(scene.value(), cc);
  ASSERT_TRUE(camera);
  ManualClock clock;
  VehicleDynamics dynamics(DynamicsConfig{}, scene->start_p_W, scene->start_yaw_rad);
  CollisionMonitor collisions(scene.value(), 0.3);
  FixedCostTimer timer(milliseconds(200));
  LockstepConfig lc;
  lc.duration_s = 10.0;
  LockstepLoop loop(lc, clock, dynamics, *camera.value(), collisions, timer);
  CanLinkedVehicleConfig vc;
  vc.autopilot.airborne_start = true;
  CanLinkedVehicle vehicle(vc, clock, dynamics);
  ASSERT_TRUE(vehicle.open().isOk());
  const Eigen::Vector3d wp = scene->start_p_W + Eigen::Vector3d(2.0, 0.0, 0.0);
  Recorder recorder(dynamics, vehicle, wp, scene->start_yaw_rad);
  CanLinkedOnboard onboard(recorder, vehicle);

  loop.runFor(onboard, milliseconds(1200));  // the waypoint is being flown towards
  EXPECT_GT(dynamics.state().v_W.norm(), 0.2);
  EXPECT_GE(onboard.ticksWithoutState(), 1u);  // nothing reported before the first telemetry
  EXPECT_EQ(recorder.link_mismatch, 0);        // what it got is the link's decoded state
  EXPECT_EQ(recorder.equal_to_truth, 0);       // ... which is never the simulator's state
  EXPECT_EQ(recorder.stamp_mismatch, 0);       // ... stamped at the tick
  EXPECT_LT(recorder.max_error_m, 0.02);       // float32 telemetry, propagated over ≤ 50 ms
  EXPECT_GT(recorder.frames, 3);
  EXPECT_EQ(recorder.frame_stamp_mismatch, 0);
  EXPECT_LT(recorder.max_frame_pose_vs_state_m, 1e-12);  // images posed from that state
  EXPECT_GT(recorder.max_frame_vs_true_camera_m, 0.0);
  EXPECT_LT(recorder.max_frame_vs_true_camera_m, 0.02);
  EXPECT_EQ(recorder.privileged_buffers, 0u);
  EXPECT_EQ(recorder.depth_view_ok, recorder.frames);

  // The autopilot stops reporting while the vehicle still flies: the onboard side's state
  // stops 0.5 s of propagation later, the true vehicle does not.
  const double reporting_error_m = recorder.max_error_m;
  vehicle.setAutopilotRunning(false);
  loop.runFor(onboard, milliseconds(1500));
  std::printf(
      "onboard vs true position: at most %.4f m while reporting, %.3f m after 1.5 s without reports\n",
      reporting_error_m, recorder.last_error_m);
  EXPECT_GT(recorder.last_error_m, 0.1);
}

}  // namespace
}  // namespace snbv::sim
