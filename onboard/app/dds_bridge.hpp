#pragma once
/// snbv_onboard's DDS glue: the telemetry sink that publishes the service's telemetry on
/// the ROS 2-compatible topics (onboard/dds TelemetryPublisher), and the frame thread
/// that takes camera frames from DDS (FrameSubscriber) into OnboardService::pushFrame.
/// Start-up allocates every buffer; the per-call paths allocate nothing in snbv (Cyclone
/// allocates per write, see onboard/dds/README.md).

#include <array>
#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "snbv/common/status.hpp"
#include "snbv/common/system_time.hpp"
#include "snbv/dds/frames.hpp"
#include "snbv/dds/participant.hpp"
#include "snbv/dds/telemetry.hpp"
#include "snbv/service/service.hpp"
#include "snbv/service/telemetry.hpp"

namespace snbv::app {

/// Publishes pose, path (the trajectory sampled every 0.25 s), status (mode, target,
/// link, counters) and the map mesh; forwards everything to `also` (the log) too.
class DdsTelemetry final : public TelemetrySink {
 public:
  /// Stamps go out in system time (`system_time`: the steady clock's stamps mapped), as ROS 2
  /// tools (rviz2's TF, rosbag, `ros2 topic delay`) expect.
  DdsTelemetry(dds::TelemetryPublisher& publisher, TelemetrySink& also, std::vector<ClassId> targets,
               std::size_t max_path_poses, const SystemTimeMap& system_time);
  void pose(const VehicleState& state) noexcept override;
  void path(const planning::Trajectory& trajectory, TimePoint since) noexcept override;
  void status(const MissionStatus& status) noexcept override;
  void counters(const ServiceCounters& counters) noexcept override;
  void mesh(const mapping::Mesh& mesh) noexcept override;

 private:
  dds::TelemetryPublisher& pub_;
  TelemetrySink& also_;
  const SystemTimeMap& system_time_;
  std::vector<ClassId> targets_;
  std::vector<dds::TargetReport> reports_;
  std::vector<Eigen::Vector3d> path_p_;
  std::vector<double> path_yaw_;
  ServiceCounters last_counters_{};  ///< telemetry thread only
  TimePoint last_stamp_{};
};

/// The frame input over DDS: one thread that waits for camera samples, pairs them and
/// pushes each pair into the service (the service's one frame producer).
class DdsFrameThread {
 public:
  /// Readers created here (start-up); the thread starts at start(). Camera stamps are
  /// system time, mapped to the service's steady clock through `system_time` (which this
  /// thread refreshes: an NTP step is followed within one poll).
  [[nodiscard]] static Result<std::unique_ptr<DdsFrameThread>, std::string> create(
      dds::Participant& participant, OnboardService& service, SystemTimeMap& system_time);
  ~DdsFrameThread();
  void start();
  void stop() noexcept;
  [[nodiscard]] const dds::FrameSubscriberStats& stats() const noexcept { return subscriber_->stats(); }

 private:
  DdsFrameThread() = default;
  std::unique_ptr<dds::FrameSubscriber> subscriber_;
  SystemTimeMap* system_time_ = nullptr;
  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace snbv::app
