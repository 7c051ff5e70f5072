#pragma once
/// DDS (Cyclone DDS) settings of the onboard service and the SIL world: domain, topic
/// names, QoS queue depths, and the sizes every buffer is preallocated to. Plain data;
/// schema in config_schema.hpp.

#include <string>
#include <vector>

namespace snbv::dds {

enum class DepthEncoding { k32FC1, k16UC1 };
enum class Reliability { kReliable, kBestEffort };
enum class Durability { kVolatile, kTransientLocal };

/// The QoS of our reader or writer on one topic (history KEEP_LAST `history_depth`). A
/// RELIABLE reader matches RELIABLE writers only, a BEST_EFFORT one any writer; a
/// TRANSIENT_LOCAL reader matches TRANSIENT_LOCAL writers only, a VOLATILE one any (DDS
/// request/offered rules, as ROS 2's QoS compatibility table).
struct TopicQos {
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  int history_depth = 2;  ///< KEEP_LAST depth [samples]
};

/// Per topic. Camera readers: RELIABLE, VOLATILE, so they match realsense2_camera 4.x as it
/// ships (images IMAGE_QOS = SYSTEM_DEFAULT: a DDS writer's default, RELIABLE, VOLATILE,
/// KEEP_LAST 1; camera info DEFAULT_QOS = DEFAULT: RELIABLE, VOLATILE, KEEP_LAST 10; its
/// constants.h) and a segmentation node publishing with rclcpp's default QoS; a driver set
/// to SENSOR_DATA (BEST_EFFORT) needs best_effort here. Telemetry: pose and path VOLATILE;
/// status and map mesh TRANSIENT_LOCAL depth 1 (latched, as a map server's map), so rviz2
/// or `ros2 topic echo` started later get the latest at once.
struct DdsQosConfig {
  TopicQos depth_image;                                                       ///< depth_topic (reader)
  TopicQos camera_info;                                                       ///< camera_info_topic (reader)
  TopicQos masks;                                                             ///< masks_topic (reader)
  TopicQos pose;                                                              ///< rt/<prefix>/pose
  TopicQos path;                                                              ///< rt/<prefix>/path
  TopicQos status{Reliability::kReliable, Durability::kTransientLocal, 1};    ///< rt/<prefix>/status
  TopicQos map_mesh{Reliability::kReliable, Durability::kTransientLocal, 1};  ///< rt/<prefix>/map_mesh
};

/// DDS Security (OMG DDS-Security 1.1 through Cyclone's plugins: authentication with X.509
/// certificates, access control by signed governance and permissions documents, AES-GCM
/// encryption). Files as paths; README.md "DDS Security" says how to make them.
struct DdsSecurityConfig {
  bool enabled = false;
  std::string identity_ca;           ///< PEM certificate of the identity CA
  std::string identity_certificate;  ///< PEM certificate of this participant, signed by the identity CA
  std::string private_key;           ///< PEM private key of that certificate
  std::string permissions_ca;        ///< PEM certificate of the CA that signed the two documents below
  std::string governance;            ///< signed (S/MIME) governance document
  std::string permissions;           ///< signed (S/MIME) permissions document
  std::string plugin_dir;  ///< where libdds_security_{auth,ac,crypto}.so are ("": Debian's libddsc0debian)
};

/// Where camera input is taken from (README.md "Nobody else's frames"). By default only from
/// the companion itself: the camera topics live on a DDS domain of their own that this
/// process joins with a Cyclone configuration of its own (CYCLONEDDS_URI does not apply to
/// it): bound to `interface` only, multicast off, discovery by unicast to `peers` only. A
/// participant elsewhere on the vehicle's network is never discovered there, so its samples
/// are dropped by Cyclone before any reader sees them. The camera driver and segmentation
/// node join that domain (ROS 2: ROS_DOMAIN_ID = `domain_id`, CYCLONEDDS_URI as in README.md).
struct DdsCameraInputConfig {
  /// true: camera topics on `domain_id`, local as above. false: camera topics on
  /// dds.domain_id beside the telemetry, where anyone on that domain can publish frames
  /// (then use dds.security).
  bool local_only = true;
  int domain_id = 1;                            ///< the camera domain (must differ from dds.domain_id)
  std::string interface = "lo";                 ///< the only network interface of the camera domain
  std::vector<std::string> peers{"127.0.0.1"};  ///< unicast discovery goes to these addresses only
};

struct DdsConfig {
  bool enabled = true;                ///< false: the service runs without DDS
  int domain_id = 0;                  ///< DDS domain (ROS_DOMAIN_ID of the ground station)
  std::string topic_prefix = "snbv";  ///< topics are rt/<prefix>/<name> (ROS 2: /<prefix>/<name>)
  std::string map_frame = "map";      ///< frame_id of pose, path and mesh
  std::string camera_frame = "camera_depth_optical_frame";  ///< frame_id of depth images

  /// Camera input topics, as ROS 2 names: "/a/b" is absolute (DDS rt/a/b), "a/b" is under
  /// the prefix (rt/<prefix>/a/b). Defaults: what realsense2_camera 4.x publishes with its
  /// default namespace and name (`camera`/`camera`: depth 16UC1 in mm on
  /// depth/image_rect_raw, its CameraInfo beside it) and a segmentation node's masks.
  std::string depth_topic = "/camera/camera/depth/image_rect_raw";
  std::string camera_info_topic = "/camera/camera/depth/camera_info";
  std::string masks_topic = "/segmentation/instance_masks";
  double max_stamp_future_s = 0.1;  ///< a camera stamp further ahead of our system time is refused
  bool nan_depth_is_no_reading =
      false;  ///< 32FC1: NaN/Inf pixels are "no reading" (REP 117) instead of refused

  DdsQosConfig qos;                      ///< every topic's reliability, durability and history depth
  int max_samples_per_take = 2;          ///< samples one poll takes from one reader, at most
  double writer_max_blocking_s = 0.002;  ///< a reliable write waits at most this long, then fails (counted)

  int max_width_px = 1280;  ///< larger depth or mask images are rejected
  int max_height_px = 800;
  int max_pending_frames = 3;        ///< depth images / mask sets waiting for their partner
  double match_tolerance_s = 0.001;  ///< depth and masks pair when their stamps differ by at most this
  DepthEncoding depth_encoding = DepthEncoding::k32FC1;  ///< what a FramePublisher writes

  DdsSecurityConfig security;
  DdsCameraInputConfig camera_input;

  int max_path_poses = 512;        ///< longer paths are truncated (counted)
  int max_mesh_triangles = 60000;  ///< larger meshes are truncated (counted)
  int max_targets = 8;             ///< targets in one status message
};

}  // namespace snbv::dds
