#pragma once
/// One DDS domain participant (Cyclone DDS, C API) and the topic names of snbv. Every
/// reader and writer (FrameSubscriber, FramePublisher, TelemetryPublisher,
/// TelemetrySubscriber) is made from a Participant and must not outlive it. Cyclone's own
/// configuration (network interface, peers) of the telemetry domain comes from the
/// CYCLONEDDS_URI environment variable, as for any Cyclone or ROS 2 (rmw_cyclonedds_cpp)
/// process; the local-only camera domain has its own (createCameraInput); see README.md.
///
/// Threads: a Participant may be shared; each reader/writer object is used from one
/// thread at a time. Cyclone runs its own receive and send threads inside the process.

#include <cstdint>
#include <memory>
#include <string>

#include "snbv/common/status.hpp"
#include "snbv/dds/config.hpp"

namespace snbv::dds {

/// Topic names on the wire (ROS 2 convention: "rt/" + the ROS topic without its '/').
struct TopicNames {
  std::string depth;           ///< dds.depth_topic (rt/<prefix>/camera/depth by prefix) sensor_msgs/Image
  std::string camera_info;     ///< rt/<prefix>/camera/camera_info   sensor_msgs/CameraInfo
  std::string instance_masks;  ///< rt/<prefix>/camera/instance_masks snbv_msgs/InstanceMasks
  std::string pose;            ///< rt/<prefix>/pose                 geometry_msgs/PoseStamped
  std::string path;            ///< rt/<prefix>/path                 nav_msgs/Path
  std::string status;          ///< rt/<prefix>/status               snbv_msgs/Status
  std::string map_mesh;        ///< rt/<prefix>/map_mesh             visualization_msgs/Marker
};
/// Every topic under `prefix` (the camera topics at their relative defaults).
[[nodiscard]] TopicNames topicNames(const std::string& prefix);
/// The topics of `config`: telemetry under the prefix, the camera topics as configured
/// ("/a/b" → rt/a/b; "a/b" → rt/<prefix>/a/b).
[[nodiscard]] TopicNames topicNames(const DdsConfig& config);
/// The DDS name of ROS 2 topic `ros_name` ("/a/b" absolute, "a/b" under the prefix).
[[nodiscard]] std::string ddsTopicName(const std::string& prefix, const std::string& ros_name);

class Participant {
 public:
  /// Joins domain `config.domain_id`. Start-up only (allocates; Cyclone starts its
  /// threads and opens its sockets). Error message if Cyclone refuses (bad
  /// CYCLONEDDS_URI, no usable network interface) or the config is inconsistent.
  [[nodiscard]] static Result<std::unique_ptr<Participant>, std::string> create(const DdsConfig& config);
  /// The participant the camera topics use (FrameSubscriber onboard, FramePublisher on the
  /// camera's side). With `camera_input.local_only` (the default): on domain
  /// `camera_input.domain_id`, which this process joins with a Cyclone configuration of its
  /// own (CYCLONEDDS_URI does not apply): `camera_input.interface` only, multicast off,
  /// unicast discovery to `camera_input.peers` only, no DDS Security. Participants of this
  /// process on that domain share the configuration (a second one with other settings is
  /// refused). Without local_only: the same as create(). Start-up only (allocates). Error
  /// message if the interface does not exist, the domain is dds.domain_id, or Cyclone refuses.
  [[nodiscard]] static Result<std::unique_ptr<Participant>, std::string> createCameraInput(
      const DdsConfig& config);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  [[nodiscard]] const DdsConfig& config() const noexcept { return config_; }
  [[nodiscard]] const TopicNames& topics() const noexcept { return topics_; }
  /// The Cyclone entity handle (dds_entity_t) of the participant, for the module's inside.
  [[nodiscard]] std::int32_t handle() const noexcept { return handle_; }

 private:
  Participant(const DdsConfig& config, std::int32_t handle, int explicit_domain);
  DdsConfig config_;
  TopicNames topics_;
  std::int32_t handle_;
  int explicit_domain_;  ///< the camera domain this participant holds (-1: an implicit domain)
};

}  // namespace snbv::dds
