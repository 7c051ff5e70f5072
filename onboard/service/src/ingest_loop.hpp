#pragma once
// The ingest + mapping thread: frames from the queue, their poses from the autopilot's
// stream, labelled and fused into the map (service.hpp: the topology).

#include <Eigen/Geometry>

#include "pi_mutex.hpp"
#include "service_state.hpp"
#include "snbv/firmware_bridge/pose_history.hpp"

namespace snbv::service_detail {

/// The autopilot's pose samples (from the link, on the control thread) for the frames'
/// poses (looked up on the ingest thread): the history under its own small lock.
class PoseFeed final : public PoseSampleSink {
 public:
  PoseFeed(std::size_t samples, double max_gap_s) : history_(samples, max_gap_s) {}
  void onPosition(TimePoint t, const Eigen::Vector3d& p_W_B) noexcept override;
  void onAttitude(TimePoint t, const Eigen::Quaterniond& q_W_B) noexcept override;
  [[nodiscard]] PoseLookup lookup(TimePoint t, Eigen::Isometry3d& T_W_B) noexcept;

 private:
  PiMutex mutex_;
  PoseHistory history_;
};

class IngestLoop {
 public:
  explicit IngestLoop(ServiceState& s);
  /// Where the link puts the autopilot's poses (frame_pose.source: autopilot).
  [[nodiscard]] PoseFeed& poseFeed() noexcept { return pose_feed_; }
  /// The thread's body: until stop_ingest.
  void run() noexcept;

 private:
  /// T_W_C of `depth` at its stamp from the autopilot's poses. A frame newer than the
  /// newest sample (or arriving before the first one) waits, bounded by wait_s, for the
  /// stream to catch up. False: counted by reason.
  bool poseFrame(DepthImage& depth) noexcept;
  /// Labels and fuses one frame, releases its slot, counts the outcome.
  void integrate(FrameQueue::Slot* slot) noexcept;

  ServiceState& s_;
  PoseFeed pose_feed_;
  Eigen::Isometry3d T_B_C_;
  Duration pose_wait_;
  Duration max_age_;
};

}  // namespace snbv::service_detail
