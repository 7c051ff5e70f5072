#include "snbv/sim_hil/lockstep.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "snbv/config/loader.hpp"
#include "snbv/sim_hil/collision.hpp"
#include "snbv/sim_hil/scene.hpp"
#include "snbv/sim_hil/scene_schema.hpp"

namespace {

using namespace snbv::sim;
using snbv::VehicleState;

const std::string kScenes = std::string(SNBV_SOURCE_DIR) + "/config/scenes";

std::uint64_t fnv(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001B3ull;
  return h;
}

// A scripted onboard side: a list of waypoints, one per plan; it hashes every frame and
// state it sees and checks that its clock reads the frame's time (lockstep).
class Scripted final : public OnboardSide {
 public:
  Scripted(const snbv::Clock& clock, std::vector<Eigen::Vector3d> waypoints)
      : clock_(clock), waypoints_(std::move(waypoints)) {}

  void onFrame(const SimFrame& f, const VehicleState& s) override {
    EXPECT_EQ(clock_.now(), f.depth.stamp);
    EXPECT_EQ(clock_.now(), s.stamp);
    hash = fnv(hash, f.depth_m.data(), f.depth_m.size() * sizeof(float));
    hash = fnv(hash, f.mask_index.data(), f.mask_index.size());
    ++frames;
  }
  snbv::Setpoint onControl(const VehicleState& s) override {
    hash = fnv(hash, s.p_W_B.data(), 3 * sizeof(double));
    hash = fnv(hash, s.q_W_B.coeffs().data(), 4 * sizeof(double));
    snbv::Setpoint sp;
    sp.stamp = clock_.now();
    sp.p_W = active_ < 0 ? s.p_W_B : waypoints_[static_cast<std::size_t>(active_)];
    if (active_ < 0 && !holding_) {
      hold_ = s.p_W_B;
      holding_ = true;
    }
    if (active_ < 0) sp.p_W = hold_;
    sp.yaw_rad = yaw_;
    return sp;
  }
  bool planDue(snbv::TimePoint) override { return next_ < waypoints_.size(); }
  void plan(snbv::TimePoint) override { planned_ = static_cast<int>(next_++); }
  void planReady(snbv::TimePoint now) override {
    active_ = planned_;
    ready_times.push_back(now);
  }

  std::uint64_t hash = 0xCBF29CE484222325ull;
  int frames = 0;
  std::vector<snbv::TimePoint> ready_times;
  double yaw_ = 0.0;

 private:
  const snbv::Clock& clock_;
  std::vector<Eigen::Vector3d> waypoints_;
  std::size_t next_ = 0;
  int planned_ = -1, active_ = -1;
  bool holding_ = false;
  Eigen::Vector3d hold_ = Eigen::Vector3d::Zero();
};

struct Flight {
  std::uint64_t hash = 0;
  VehicleState final_state;
  std::size_t collisions = 0;
  LockstepStats stats;
  std::vector<snbv::TimePoint> ready_times;
  Eigen::Vector3d p_at_3s = Eigen::Vector3d::Zero();
};

Flight fly(const Scene& scene, std::uint64_t seed, snbv::Duration plan_cost, double scale,
           std::vector<Eigen::Vector3d> waypoints, double seconds) {
  SimCameraConfig cc;
  cc.seed = seed;
  cc.noise.segmentation = SegmentationNoise::kRealistic;
  cc.geometry.depth_width_px = 212;  // a quarter of the resolution: same code, faster tests
  cc.geometry.depth_height_px = 120;
  cc.rgb_width_px = 160;
  cc.rgb_height_px = 90;
  auto camera = SimCamera::create(scene, cc);
  EXPECT_TRUE(camera);
  snbv::ManualClock clock;
  VehicleDynamics vehicle(DynamicsConfig{}, scene.start_p_W, scene.start_yaw_rad);
  CollisionMonitor collisions(scene, 0.3);
  FixedCostTimer timer(plan_cost);
  LockstepConfig lc;
  lc.compute_time_scale = scale;
  lc.duration_s = seconds;
  LockstepLoop loop(lc, clock, vehicle, *camera.value(), collisions, timer);
  Scripted onboard(clock, std::move(waypoints));
  onboard.yaw_ = scene.start_yaw_rad;
  loop.runFor(onboard, snbv::fromSeconds(3.0));
  Flight r;
  r.p_at_3s = vehicle.state().p_W_B;
  loop.run(onboard);
  r.hash = onboard.hash;
  r.final_state = vehicle.state();
  r.collisions = collisions.eventCount();
  r.stats = loop.stats();
  r.ready_times = onboard.ready_times;
  EXPECT_EQ(clock.now(), vehicle.state().stamp);
  return r;
}

}  // namespace

TEST(Lockstep, SameSeedGivesBitIdenticalRunsOtherSeedDoesNot) {
  auto scene = loadScene(scenePath(kScenes, "kitchen_dining"));
  ASSERT_TRUE(scene) << scene.error();
  const std::vector<Eigen::Vector3d> wps{{3.0, 2.5, 1.3}, {4.0, 4.0, 1.5}, {6.0, 4.0, 1.5}};
  const Flight a = fly(scene.value(), 7, std::chrono::milliseconds(300), 1.0, wps, 8.0);
  const Flight b = fly(scene.value(), 7, std::chrono::milliseconds(300), 1.0, wps, 8.0);
  const Flight c = fly(scene.value(), 8, std::chrono::milliseconds(300), 1.0, wps, 8.0);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(std::memcmp(a.final_state.p_W_B.data(), b.final_state.p_W_B.data(), 3 * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.final_state.q_W_B.coeffs().data(), b.final_state.q_W_B.coeffs().data(),
                        4 * sizeof(double)),
            0);
  EXPECT_EQ(a.ready_times, b.ready_times);
  EXPECT_NE(a.hash, c.hash);  // other noise
  EXPECT_EQ(a.stats.frames, 8u * 15u + 1u);
  EXPECT_EQ(a.stats.plans, 3u);
  EXPECT_EQ(a.collisions, 0u);
}

TEST(Lockstep, PlannerComputeTimeIsChargedToSimulatedTime) {
  auto scene = loadScene(scenePath(kScenes, "kitchen_dining"));
  ASSERT_TRUE(scene);
  const std::vector<Eigen::Vector3d> wps{{4.0, 2.0, 1.3}};
  const Flight fast = fly(scene.value(), 1, std::chrono::seconds(2), 0.0, wps, 4.0);
  const Flight slow = fly(scene.value(), 1, std::chrono::seconds(2), 1.0, wps, 4.0);
  const Flight half = fly(scene.value(), 1, std::chrono::seconds(2), 0.5, wps, 4.0);
  ASSERT_EQ(fast.ready_times.size(), 1u);
  ASSERT_EQ(slow.ready_times.size(), 1u);
  ASSERT_EQ(half.ready_times.size(), 1u);
  EXPECT_EQ(fast.ready_times[0], snbv::TimePoint{});
  EXPECT_EQ(slow.ready_times[0], snbv::TimePoint{} + std::chrono::seconds(2));
  EXPECT_EQ(half.ready_times[0], snbv::TimePoint{} + std::chrono::seconds(1));
  EXPECT_EQ(slow.stats.compute_charged, std::chrono::seconds(2));
  EXPECT_EQ(slow.stats.compute_measured, std::chrono::seconds(2));
  // The slow planner's vehicle started 2 s later, so it is less far along the way at 3 s.
  const double fast_progress = (fast.p_at_3s - scene->start_p_W).norm();
  const double slow_progress = (slow.p_at_3s - scene->start_p_W).norm();
  EXPECT_GT(fast_progress, slow_progress + 1.0);
}

// The planner's deadline in SIL runs that charge compute: it runs out after the CPU time
// the planning thread used (what is charged), not after wall time, which a loaded machine
// spends waiting for a core.
TEST(Lockstep, PlannerDeadlineRunsOnTheThreadsCpuTime) {
  ThreadCpuClock cpu;
  const snbv::Deadline deadline = snbv::Deadline::after(cpu, std::chrono::milliseconds(20));
  const snbv::TimePoint before_sleep = cpu.now();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_LT(cpu.now() - before_sleep, std::chrono::milliseconds(10)) << "sleeping uses no CPU time";
  EXPECT_FALSE(deadline.expired());
  const auto wall0 = std::chrono::steady_clock::now();
  volatile double sink = 0.0;
  while (!deadline.expired()) sink = sink + 1.0;  // ends: this thread's CPU time advances
  EXPECT_GE(std::chrono::steady_clock::now() - wall0, std::chrono::milliseconds(15))
      << "CPU time never runs ahead of wall time";
  EXPECT_FALSE(cpu.waitUntil(cpu.now() + std::chrono::seconds(1))) << "nothing waits on CPU time";
}

TEST(CollisionMonitor, FlyingIntoAWallIsOneEventAndTheStartIsFree) {
  auto scene = loadScene(scenePath(kScenes, "collapsed_room"));
  ASSERT_TRUE(scene);
  CollisionMonitor monitor(scene.value(), 0.3);
  EXPECT_GT(monitor.clearance(scene->start_p_W), 0.3);
  EXPECT_FALSE(monitor.check(snbv::TimePoint{}, scene->start_p_W));
  // Slide towards the west wall (x = 0) at the start's height.
  bool contact = false;
  for (int i = 0; i <= 150; ++i) {
    const Eigen::Vector3d p(1.5 - 0.01 * i, 1.5, 1.2);
    contact = monitor.check(snbv::TimePoint{} + std::chrono::milliseconds(10 * i), p);
  }
  EXPECT_TRUE(contact);
  ASSERT_EQ(monitor.eventCount(), 1u);
  EXPECT_EQ(scene->objects[monitor.events()[0].object].name, "wall_west");
  EXPECT_NEAR(monitor.events()[0].p_W.x(), 0.3, 0.011);
  EXPECT_LT(monitor.events()[0].penetration_m, 0.011);
}

// Issue 16: a collision said only "collisions: 1". A vehicle flown along a planned
// trajectory into the upper part of a shelf: the event says when, where, how fast, the
// object and its part, how deep, and which plan and segment were being flown.
TEST(CollisionMonitor, EventRecordsObjectPartVelocityAndThePlanFlown) {
  const char* yaml = R"(name: shelf_room
room: {size_m: [6, 6, 3]}
start: {position_m: [1, 1, 1.5], yaw_deg: 0}
objects:
  - {name: shelf_1, class: refrigerator, instance_id: 1, position_m: [3, 3, 0],
     parts: [{shape: box, position_m: [0, 0, 0.25], size_m: [1, 1, 0.5]},
             {shape: box, position_m: [0, 0, 1.5], size_m: [1, 1, 0.5]}]}
)";
  auto cfg = snbv::config::loadText(yaml, "shelf.yaml", sceneSchema());
  ASSERT_TRUE(cfg) << cfg.error().message();
  auto scene = buildScene(cfg.value(), ".");
  ASSERT_TRUE(scene) << scene.error();
  const std::vector<snbv::planning::Viewpoint> views{
      {{1, 1, 1.5}, 0.0}, {{1, 3, 1.5}, 0.0}, {{5, 3, 1.5}, 0.0}};
  snbv::planning::Trajectory t;
  ASSERT_TRUE(t.build(
                   views, snbv::LimitsConfig{}, [](const Eigen::Vector3d&) { return true; }, 0.1)
                  .isOk());
  const double radius_m = 0.2;
  CollisionMonitor monitor(scene.value(), radius_m);
  const snbv::TimePoint since = snbv::TimePoint{} + std::chrono::seconds(10);
  monitor.setContext({7, since, &t});
  for (double s = 0.0; s <= t.duration_s(); s += 0.005) {
    const snbv::Setpoint sp = t.sample(s);
    (void)monitor.check(since + snbv::fromSeconds(s), sp.p_W, sp.v_W);
  }
  ASSERT_EQ(monitor.eventCount(), 1u);
  const CollisionEvent& e = monitor.events()[0];
  EXPECT_EQ(scene->objects[e.object].name, "shelf_1");
  EXPECT_EQ(e.part, 1);  // the upper box
  EXPECT_NEAR(e.p_W.x(), 2.5 - radius_m, 0.01);
  EXPECT_NEAR(e.p_W.y(), 3.0, 1e-6);
  EXPECT_GT(e.v_W.x(), 0.1);  // flying +x into it
  EXPECT_NEAR(e.v_W.y(), 0.0, 1e-6);
  EXPECT_GT(e.penetration_m, 0.0);
  EXPECT_LT(e.penetration_m, 0.01);
  EXPECT_EQ(e.plan, 7);
  EXPECT_NEAR(e.plan_t_s, snbv::toSeconds(e.stamp - since), 1e-9);
  EXPECT_GT(e.plan_t_s, 0.0);
  EXPECT_EQ(e.segment, 1);
  EXPECT_EQ(e.segment_from_W, Eigen::Vector3d(1, 3, 1.5));
  EXPECT_EQ(e.segment_to_W, Eigen::Vector3d(5, 3, 1.5));
}
