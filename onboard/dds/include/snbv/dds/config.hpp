#pragma once
/// DDS (Cyclone DDS) settings of the onboard service and the SIL world: domain, topic
/// names, QoS queue depths, and the sizes every buffer is preallocated to. Plain data. Each
/// key is declared once, in the tables below (snbv/config/keys.hpp); the structs and the
/// schema (config_schema.hpp) come from them.

#include <string>
#include <vector>

#include "snbv/config/keys.hpp"

namespace snbv::dds {

enum class DepthEncoding { k32FC1, k16UC1 };
enum class Reliability { kReliable, kBestEffort };
enum class Durability { kVolatile, kTransientLocal };

/// dds.qos.<topic>: the QoS of our reader or writer on one topic (history KEEP_LAST
/// `history_depth`). A RELIABLE reader matches RELIABLE writers only, a BEST_EFFORT one any
/// writer; a TRANSIENT_LOCAL reader matches TRANSIENT_LOCAL writers only, a VOLATILE one any
/// (DDS request/offered rules, as ROS 2's QoS compatibility table).
#define SNBV_TOPIC_QOS_KEYS(KEY, CHOICE, SECTION)                                                          \
  CHOICE(Reliability, reliability, Reliability::kReliable,                                                 \
         ({{"reliable", Reliability::kReliable}, {"best_effort", Reliability::kBestEffort}}),              \
         "reliable (a reader then matches reliable writers only) or best_effort (matches any writer)")     \
  CHOICE(                                                                                                  \
      Durability, durability, Durability::kVolatile,                                                       \
      ({{"volatile", Durability::kVolatile}, {"transient_local", Durability::kTransientLocal}}),           \
      "volatile, or transient_local: the writer keeps its last history_depth samples for late readers (a " \
      "transient_local reader matches transient_local writers only)")                                      \
  KEY(int, history_depth, 2, .range(1, 64).unit("samples"),                                                \
      "KEEP_LAST depth; a flood replaces the oldest samples")

struct TopicQos {
  SNBV_CONFIG_MEMBERS(SNBV_TOPIC_QOS_KEYS)
};

/// dds.qos: per topic. Camera readers: RELIABLE, VOLATILE, so they match realsense2_camera
/// 4.x as it ships (images IMAGE_QOS = SYSTEM_DEFAULT: a DDS writer's default, RELIABLE,
/// VOLATILE, KEEP_LAST 1; camera info DEFAULT_QOS = DEFAULT: RELIABLE, VOLATILE, KEEP_LAST
/// 10; its constants.h) and a segmentation node publishing with rclcpp's default QoS; a
/// driver set to SENSOR_DATA (BEST_EFFORT) needs best_effort here. Telemetry: pose and path
/// VOLATILE; status and map mesh TRANSIENT_LOCAL depth 1 (latched, as a map server's map),
/// so rviz2 or `ros2 topic echo` started later get the latest at once.
#define SNBV_DDS_QOS_KEYS(KEY, CHOICE, SECTION)                                                   \
  SECTION(TopicQos, depth_image, {}, topicQosSchema()) /* depth_topic (reader) */                 \
  SECTION(TopicQos, camera_info, {}, topicQosSchema()) /* camera_info_topic (reader) */           \
  SECTION(TopicQos, masks, {}, topicQosSchema())       /* masks_topic (reader) */                 \
  SECTION(TopicQos, pose, {}, topicQosSchema())        /* rt/<prefix>/pose */                     \
  SECTION(TopicQos, path, {}, topicQosSchema())        /* rt/<prefix>/path */                     \
  SECTION(TopicQos, status, (TopicQos{Reliability::kReliable, Durability::kTransientLocal, 1}),   \
          topicQosSchema())                                                                       \
  SECTION(TopicQos, map_mesh, (TopicQos{Reliability::kReliable, Durability::kTransientLocal, 1}), \
          topicQosSchema())

struct DdsQosConfig {
  SNBV_CONFIG_MEMBERS(SNBV_DDS_QOS_KEYS)
};

/// dds.security: DDS Security (OMG DDS-Security 1.1 through Cyclone's plugins:
/// authentication with X.509 certificates, access control by signed governance and
/// permissions documents, AES-GCM encryption). Files as paths; README.md "DDS Security"
/// says how to make them.
#define SNBV_DDS_SECURITY_KEYS(KEY, CHOICE, SECTION)                                                   \
  KEY(bool, enabled, false, ,                                                                          \
      "Join the domain with DDS Security (every participant of the domain must then have it)")         \
  KEY(std::string, identity_ca, "", .items(0, 400), "PEM certificate of the identity CA")              \
  KEY(std::string, identity_certificate, "", .items(0, 400),                                           \
      "PEM certificate of this participant, signed by the identity CA")                                \
  KEY(std::string, private_key, "", .items(0, 400), "PEM private key of the identity certificate")     \
  KEY(std::string, permissions_ca, "", .items(0, 400),                                                 \
      "PEM certificate of the CA that signed governance and permissions")                              \
  KEY(std::string, governance, "", .items(0, 400),                                                     \
      "Signed (S/MIME) governance document (onboard/dds/security/governance.xml)")                     \
  KEY(std::string, permissions, "", .items(0, 400),                                                    \
      "Signed (S/MIME) permissions document (onboard/dds/security/permissions.xml)")                   \
  KEY(std::string, plugin_dir, "", .items(0, 400),                                                     \
      "Directory of Cyclone's security plugins (libdds_security_{auth,ac,crypto}.so; empty: Debian's " \
      "libddsc0debian directory)")

struct DdsSecurityConfig {
  SNBV_CONFIG_MEMBERS(SNBV_DDS_SECURITY_KEYS)
};

/// dds.camera_input: where camera input is taken from (README.md "Nobody else's frames").
/// By default only from the companion itself: the camera topics live on a DDS domain of
/// their own that this process joins with a Cyclone configuration of its own
/// (CYCLONEDDS_URI does not apply to it): bound to `interface` only, multicast off,
/// discovery by unicast to `peers` only. A participant elsewhere on the vehicle's network
/// is never discovered there, so its samples are dropped by Cyclone before any reader sees
/// them. The camera driver and segmentation node join that domain (ROS 2: ROS_DOMAIN_ID =
/// `domain_id`, CYCLONEDDS_URI as in README.md).
#define SNBV_DDS_CAMERA_INPUT_KEYS(KEY, CHOICE, SECTION)                                                   \
  KEY(bool, local_only, true, ,                                                                            \
      "Camera topics on a domain of their own, bound to `interface`, multicast off, unicast discovery to " \
      "`peers` only (false: on dds.domain_id, open to anyone on that domain)")                             \
  KEY(int, domain_id, 1, .range(0, kMaxDomainId),                                                          \
      "The camera domain (ROS_DOMAIN_ID of the camera driver and segmentation node); not dds.domain_id")   \
  KEY(std::string, interface, "lo", .items(1, 15),                                                         \
      "The camera domain's only network interface: lo (camera on the companion) or a named one (a wired "  \
      "link to a separate camera computer)")                                                               \
  KEY(std::vector<std::string>, peers, (std::vector<std::string>{"127.0.0.1"}), .items(1, 8),              \
      "Addresses the camera domain's discovery goes to (unicast), e.g. 127.0.0.1")

struct DdsCameraInputConfig {
  SNBV_CONFIG_MEMBERS(SNBV_DDS_CAMERA_INPUT_KEYS)
};

/// dds: telemetry out and camera input in. Camera input topics are ROS 2 names: "/a/b" is
/// absolute (DDS rt/a/b), "a/b" is under the prefix (rt/<prefix>/a/b). Defaults: what
/// realsense2_camera 4.x publishes with its default namespace and name (`camera`/`camera`:
/// depth 16UC1 in mm on depth/image_rect_raw, its CameraInfo beside it) and a segmentation
/// node's masks.
#define SNBV_DDS_KEYS(KEY, CHOICE, SECTION)                                                          \
  KEY(bool, enabled, true, , "Run the DDS participant (false: no DDS at all)")                       \
  KEY(int, domain_id, 0, .range(0, kMaxDomainId),                                                    \
      "DDS domain of the telemetry (the ground station's ROS_DOMAIN_ID); at most 230 with security") \
  KEY(std::string, topic_prefix, "snbv", .items(1, 64),                                              \
      "Topics are rt/<prefix>/<name>, seen by ROS 2 as /<prefix>/<name>")                            \
  KEY(std::string, map_frame, "map", .items(1, 63), "frame_id of pose, path and mesh (W, ENU)")      \
  KEY(std::string, camera_frame, "camera_depth_optical_frame", .items(1, 63),                        \
      "frame_id of published depth images")                                                          \
  KEY(std::string, depth_topic, "/camera/camera/depth/image_rect_raw", .items(1, 200),               \
      "Depth images (sensor_msgs/Image 16UC1 mm or 32FC1 m); '/x' absolute, 'x' under the prefix")   \
  KEY(std::string, camera_info_topic, "/camera/camera/depth/camera_info", .items(1, 200),            \
      "The depth camera's sensor_msgs/CameraInfo")                                                   \
  KEY(std::string, masks_topic, "/segmentation/instance_masks", .items(1, 200),                      \
      "Instance masks (snbv_msgs/InstanceMasks) of the segmentation node")                           \
  KEY(double, max_stamp_future_s, 0.1, .range(0.0, 10.0).unit("s"),                                  \
      "Camera samples stamped further ahead of our system time are refused (future_stamp)")          \
  KEY(bool, nan_depth_is_no_reading, false, ,                                                        \
      "32FC1 depth: NaN/Inf pixels mean no reading (REP 117) instead of refusing the image")         \
  SECTION(DdsQosConfig, qos, {}, qosSchema())                                                        \
  KEY(int, max_samples_per_take, 2, .range(1, 64).unit("samples"),                                   \
      "Samples one poll takes from one reader, at most (bounds the poll's cost)")                    \
  KEY(double, writer_max_blocking_s, 0.002, .range(0.0, 0.1).unit("s"),                              \
      "A reliable write waits at most this long for queue space, then fails and is counted")         \
  KEY(int, max_width_px, 1280, .range(16, 8192).unit("px"),                                          \
      "Widest depth or mask image accepted (buffers are sized for it)")                              \
  KEY(int, max_height_px, 800, .range(16, 8192).unit("px"), "Tallest depth or mask image accepted")  \
  KEY(int, max_pending_frames, 3, .range(1, 16).unit("frames"),                                      \
      "Depth images and mask sets held while waiting for their partner")                             \
  KEY(double, match_tolerance_s, 0.001, .range(0.0, 0.1).unit("s"),                                  \
      "Depth and masks pair when their stamps differ by at most this")                               \
  CHOICE(DepthEncoding, depth_encoding, DepthEncoding::k32FC1,                                       \
         ({{"32FC1", DepthEncoding::k32FC1}, {"16UC1", DepthEncoding::k16UC1}}),                     \
         "Encoding a frame publisher writes: metres as float, or millimetres as uint16")             \
  SECTION(DdsSecurityConfig, security, {}, securitySchema())                                         \
  SECTION(DdsCameraInputConfig, camera_input, {}, cameraInputSchema())                               \
  KEY(int, max_path_poses, 512, .range(2, 100000).unit("poses"),                                     \
      "Longer planned paths are truncated (counted)")                                                \
  KEY(int, max_mesh_triangles, 60000, .range(1, 2000000).unit("triangles"),                          \
      "Larger map meshes are truncated (counted)")                                                   \
  KEY(int, max_targets, 8, .range(1, 64), "Targets in one status message")

struct DdsConfig {
  SNBV_CONFIG_MEMBERS(SNBV_DDS_KEYS)
};

}  // namespace snbv::dds
