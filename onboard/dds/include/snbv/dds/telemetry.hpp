#pragma once
/// Telemetry for a ground station (rviz2, `ros2 topic echo`): vehicle pose
/// (geometry_msgs/PoseStamped), planned path (nav_msgs/Path), mode and targets
/// (snbv_msgs/Status) and the map mesh (visualization_msgs/Marker, TRIANGLE_LIST), all in
/// frame `map_frame` (W, ENU). TelemetryPublisher is the onboard side (the telemetry
/// thread); TelemetrySubscriber the ground side (tests, the SIL world's metrics).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "snbv/common/clock.hpp"
#include "snbv/common/status.hpp"
#include "snbv/dds/participant.hpp"

namespace snbv::dds {

enum class TargetState : std::uint8_t { kPending = 0, kSearching = 1, kFound = 2, kAcquired = 3 };

/// One target of the mission as the onboard side sees it.
struct TargetReport {
  std::string_view class_name;  ///< COCO name (at most 31 characters are sent)
  TargetState state = TargetState::kPending;
  Eigen::Vector3d p_W =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  ///< estimate [m], NaN: none
};

struct StatusReport {
  TimePoint stamp{};
  std::string_view mode;  ///< idle | search | acquisition | done | hold (≤ 31 characters)
  std::uint32_t target_index = 0;
  std::span<const TargetReport> targets;  ///< at most max_targets are sent (more: counted)
  std::string_view link_state;            ///< up | down | lost (≤ 15 characters)
  std::uint64_t frames_integrated = 0;
  std::uint64_t frames_dropped = 0;
  std::uint64_t plans = 0;
  std::uint64_t overruns = 0;
};

struct TelemetryPublisherStats {
  std::uint64_t poses = 0;
  std::uint64_t paths = 0;
  std::uint64_t statuses = 0;
  std::uint64_t meshes = 0;
  std::uint64_t write_failures = 0;  ///< writes that timed out or failed
  std::uint64_t path_truncated = 0;  ///< paths longer than max_path_poses
  std::uint64_t mesh_truncated = 0;  ///< meshes larger than max_mesh_triangles
  std::uint64_t targets_truncated = 0;
};

class TelemetryPublisher {
 public:
  /// Writers on the four telemetry topics (QoS from config.qos) and every message
  /// buffer, sized for max_path_poses, max_mesh_triangles and max_targets. Start-up only.
  [[nodiscard]] static Result<std::unique_ptr<TelemetryPublisher>, std::string> create(
      Participant& participant);
  ~TelemetryPublisher();
  TelemetryPublisher(const TelemetryPublisher&) = delete;
  TelemetryPublisher& operator=(const TelemetryPublisher&) = delete;

  // Each publish call: telemetry thread; snbv allocates nothing (Cyclone allocates one
  // serialised sample per write); a reliable write waits at most writer_max_blocking_s,
  // then returns kResourceExhausted and counts it. Cost O(message size).

  /// Vehicle pose: B in W (p_W_B [m], q_W_B) at `stamp`.
  [[nodiscard]] Status publishPose(TimePoint stamp, const Eigen::Vector3d& p_W_B,
                                   const Eigen::Quaterniond& q_W_B) noexcept;
  /// Planned path: positions p_W [m] with headings yaw_rad (same length, or empty for
  /// yaw 0). Beyond max_path_poses the path is cut (counted).
  [[nodiscard]] Status publishPath(TimePoint stamp, std::span<const Eigen::Vector3d> p_W,
                                   std::span<const double> yaw_rad) noexcept;
  [[nodiscard]] Status publishStatus(const StatusReport& status) noexcept;
  /// Map mesh as a triangle soup (3 vertices per triangle, W [m]) with optional RGB per
  /// vertex (empty: one grey colour). Beyond max_mesh_triangles the soup is cut (counted).
  [[nodiscard]] Status publishMesh(TimePoint stamp, std::span<const Eigen::Vector3f> vertices_W,
                                   std::span<const std::array<std::uint8_t, 3>> colours) noexcept;

  [[nodiscard]] const TelemetryPublisherStats& stats() const noexcept;

 private:
  struct Impl;
  explicit TelemetryPublisher(std::unique_ptr<Impl> impl) noexcept;
  std::unique_ptr<Impl> impl_;
};

/// What a ground station last received (owned copies).
struct PoseSample {
  TimePoint stamp{};
  std::string frame_id;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_W = Eigen::Quaterniond::Identity();
};
struct PathSample {
  TimePoint stamp{};
  std::string frame_id;
  std::vector<Eigen::Vector3d> p_W;
  std::vector<double> yaw_rad;
};
struct StatusSample {
  TimePoint stamp{};
  std::uint32_t seq = 0;
  std::string mode;
  std::uint32_t target_index = 0;
  std::vector<std::string> target_classes;
  std::vector<TargetState> target_state;
  std::vector<Eigen::Vector3d> target_p_W;
  std::string link_state;
  std::uint64_t frames_integrated = 0;
  std::uint64_t frames_dropped = 0;
  std::uint64_t plans = 0;
  std::uint64_t overruns = 0;
};
struct MeshSample {
  TimePoint stamp{};
  std::string frame_id;
  std::int32_t marker_type = 0;               ///< 11: TRIANGLE_LIST
  std::vector<Eigen::Vector3f> vertices_W;    ///< 3 per triangle
  std::vector<std::array<float, 4>> colours;  ///< RGBA per vertex, or empty
};

struct TelemetrySubscriberStats {
  std::uint64_t poses = 0;
  std::uint64_t paths = 0;
  std::uint64_t statuses = 0;
  std::uint64_t meshes = 0;
  std::uint64_t status_seq_gaps = 0;  ///< status messages missing by their seq
};

class TelemetrySubscriber {
 public:
  /// Readers on the four telemetry topics. Ground side: allocates (copies every sample).
  [[nodiscard]] static Result<std::unique_ptr<TelemetrySubscriber>, std::string> create(
      Participant& participant);
  ~TelemetrySubscriber();
  TelemetrySubscriber(const TelemetrySubscriber&) = delete;
  TelemetrySubscriber& operator=(const TelemetrySubscriber&) = delete;

  /// Takes at most max_samples_per_take samples per topic and keeps the newest of each.
  /// Returns the samples taken. One thread.
  std::size_t poll();

  [[nodiscard]] const std::optional<PoseSample>& pose() const noexcept;
  [[nodiscard]] const std::optional<PathSample>& path() const noexcept;
  [[nodiscard]] const std::optional<StatusSample>& status() const noexcept;
  [[nodiscard]] const std::optional<MeshSample>& mesh() const noexcept;
  [[nodiscard]] const TelemetrySubscriberStats& stats() const noexcept;

 private:
  struct Impl;
  explicit TelemetrySubscriber(std::unique_ptr<Impl> impl) noexcept;
  std::unique_ptr<Impl> impl_;
};

}  // namespace snbv::dds
