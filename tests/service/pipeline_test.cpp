#include "snbv/service/pipeline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "snbv/msgs/coco.hpp"

// Before its first trajectory the pipeline holds where the vehicle was when control began,
// not at the origin of W: the lockstep SIL flew there for the 0.2 s before its first plan
// (0.85 m/s² flown, a Table 1 violation, two-target kitchen seed 2).
TEST(OnboardPipeline, HoldsWhereTheVehicleIsBeforeItsFirstTrajectory) {
  snbv::SteadyClock clock;
  const std::vector<snbv::ClassId> targets{*snbv::classId("person")};
  auto pipeline = snbv::OnboardPipeline::create(snbv::OnboardServiceConfig{}, targets, clock);
  ASSERT_TRUE(pipeline) << pipeline.error().message();
  snbv::VehicleState state;
  state.p_W_B = {3.0, 4.0, 1.5};
  state.q_W_B = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()));
  const snbv::Setpoint first = pipeline.value()->setpoint(clock.now(), state);
  EXPECT_TRUE(first.p_W.isApprox(state.p_W_B));
  EXPECT_NEAR(first.yaw_rad, 1.0, 1e-9);
  EXPECT_EQ(first.v_W.norm() + first.a_W.norm(), 0.0);
  // The hold stays put while the vehicle drifts (it is the target, not the estimate).
  state.p_W_B += Eigen::Vector3d(0.2, -0.1, 0.05);
  const snbv::Setpoint later = pipeline.value()->setpoint(clock.now(), state);
  EXPECT_TRUE(later.p_W.isApprox(first.p_W));
  EXPECT_TRUE(pipeline.value()->trajectoryDone(clock.now()));
}
