#include "snbv/dds/config_schema.hpp"

namespace snbv::dds {

std::string rosTopicProblem(const std::string& name) {
  if (name.empty() || name == "/") return "empty";
  for (const char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                    ch == '_' || ch == '/';
    if (!ok) return std::string("character '") + ch + "' is not allowed";
  }
  if (name.find("//") != std::string::npos) return "contains '//'";
  if (name.back() == '/') return "ends in '/'";
  return {};
}

std::string networkNameProblem(const std::string& name) {
  if (name.empty()) return "empty";
  for (const char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                    ch == '_' || ch == '-' || ch == '.' || ch == ':';
    if (!ok) return std::string("character '") + ch + "' is not allowed";
  }
  return {};
}

namespace {

const config::TypedSection<DdsCameraInputConfig>& cameraInputSchema() {
  static const auto schema = [] {
    config::TypedSection<DdsCameraInputConfig> s(
        "camera_input", "Where camera frames are taken from: by default only from the companion itself");
    s.add("local_only", &DdsCameraInputConfig::local_only)
        .doc(
            "Camera topics on a domain of their own, bound to `interface`, multicast off, unicast discovery "
            "to "
            "`peers` only (false: on dds.domain_id, open to anyone on that domain)");
    s.add("domain_id", &DdsCameraInputConfig::domain_id)
        .range(0, kMaxDomainId)
        .doc(
            "The camera domain (ROS_DOMAIN_ID of the camera driver and segmentation node); not "
            "dds.domain_id");
    s.add("interface", &DdsCameraInputConfig::interface)
        .items(1, 15)
        .doc(
            "The camera domain's only network interface: lo (camera on the companion) or a named one (a "
            "wired "
            "link to a separate camera computer)");
    s.addCheck("interface", "an interface name ([A-Za-z0-9_.:-])",
               [](const DdsCameraInputConfig& c) { return networkNameProblem(c.interface); });
    s.add("peers", &DdsCameraInputConfig::peers)
        .items(1, 8)
        .doc("Addresses the camera domain's discovery goes to (unicast), e.g. 127.0.0.1");
    s.addCheck("peers", "IP addresses or host names ([A-Za-z0-9_.:-])", [](const DdsCameraInputConfig& c) {
      for (const std::string& p : c.peers) {
        if (std::string problem = networkNameProblem(p); !problem.empty()) return "'" + p + "': " + problem;
      }
      return std::string();
    });
    return s;
  }();
  return schema;
}

const config::TypedSection<TopicQos>& topicQosSchema() {
  static const auto schema = [] {
    config::TypedSection<TopicQos> s("qos", "Our reader's or writer's QoS on one topic");
    s.addChoice("reliability", &TopicQos::reliability,
                {{"reliable", Reliability::kReliable}, {"best_effort", Reliability::kBestEffort}})
        .doc("reliable (a reader then matches reliable writers only) or best_effort (matches any writer)");
    s.addChoice("durability", &TopicQos::durability,
                {{"volatile", Durability::kVolatile}, {"transient_local", Durability::kTransientLocal}})
        .doc(
            "volatile, or transient_local: the writer keeps its last history_depth samples for late readers "
            "(a "
            "transient_local reader matches transient_local writers only)");
    s.add("history_depth", &TopicQos::history_depth)
        .range(1, 64)
        .unit("samples")
        .doc("KEEP_LAST depth; a flood replaces the oldest samples");
    return s;
  }();
  return schema;
}

const config::TypedSection<DdsQosConfig>& qosSchema() {
  static const auto schema = [] {
    config::TypedSection<DdsQosConfig> s("qos",
                                         "Every topic's QoS (defaults: realsense2_camera 4.x and rclcpp's)");
    const auto& t = topicQosSchema();
    s.addSection("depth_image", &DdsQosConfig::depth_image, t);
    s.addSection("camera_info", &DdsQosConfig::camera_info, t);
    s.addSection("masks", &DdsQosConfig::masks, t);
    s.addSection("pose", &DdsQosConfig::pose, t);
    s.addSection("path", &DdsQosConfig::path, t);
    s.addSection("status", &DdsQosConfig::status, t);
    s.addSection("map_mesh", &DdsQosConfig::map_mesh, t);
    return s;
  }();
  return schema;
}

const config::TypedSection<DdsSecurityConfig>& securitySchema() {
  static const auto schema = [] {
    config::TypedSection<DdsSecurityConfig> s("security",
                                              "DDS Security: authentication, access control, encryption");
    s.add("enabled", &DdsSecurityConfig::enabled)
        .doc("Join the domain with DDS Security (every participant of the domain must then have it)");
    const auto file = [&s](const char* key, std::string DdsSecurityConfig::*field, const char* what) {
      s.add(key, field).items(0, 400).doc(what);
    };
    file("identity_ca", &DdsSecurityConfig::identity_ca, "PEM certificate of the identity CA");
    file("identity_certificate", &DdsSecurityConfig::identity_certificate,
         "PEM certificate of this participant, signed by the identity CA");
    file("private_key", &DdsSecurityConfig::private_key, "PEM private key of the identity certificate");
    file("permissions_ca", &DdsSecurityConfig::permissions_ca,
         "PEM certificate of the CA that signed governance and permissions");
    file("governance", &DdsSecurityConfig::governance,
         "Signed (S/MIME) governance document (onboard/dds/security/governance.xml)");
    file("permissions", &DdsSecurityConfig::permissions,
         "Signed (S/MIME) permissions document (onboard/dds/security/permissions.xml)");
    file("plugin_dir", &DdsSecurityConfig::plugin_dir,
         "Directory of Cyclone's security plugins (empty: Debian's libddsc0debian directory)");
    s.addCheck("enabled", "every file given when security is enabled", [](const DdsSecurityConfig& c) {
      if (!c.enabled) return std::string();
      for (const std::string* f : {&c.identity_ca, &c.identity_certificate, &c.private_key, &c.permissions_ca,
                                   &c.governance, &c.permissions}) {
        if (f->empty()) return std::string("a certificate, key or document path is empty");
      }
      return std::string();
    });
    return s;
  }();
  return schema;
}

}  // namespace

std::string domainIdProblem(const DdsConfig& c) {
  if (c.domain_id < 0 || c.domain_id > kMaxDomainId) {
    return "domain_id " + std::to_string(c.domain_id) + " outside 0.." + std::to_string(kMaxDomainId);
  }
  if (c.security.enabled && c.domain_id > kMaxSecureDomainId) {
    return "domain_id " + std::to_string(c.domain_id) +
           " with security enabled: Cyclone's access control accepts 0.." +
           std::to_string(kMaxSecureDomainId) + " only";
  }
  return {};
}

std::string cameraDomainProblem(const DdsConfig& c) {
  if (!c.camera_input.local_only) return {};
  if (c.camera_input.domain_id < 0 || c.camera_input.domain_id > kMaxDomainId) {
    return "camera_input.domain_id " + std::to_string(c.camera_input.domain_id) + " outside 0.." +
           std::to_string(kMaxDomainId);
  }
  if (c.camera_input.domain_id == c.domain_id) {
    return "camera_input.domain_id " + std::to_string(c.camera_input.domain_id) +
           " is also dds.domain_id: a local-only camera needs a domain of its own";
  }
  return {};
}

const config::TypedSection<DdsConfig>& ddsSchema() {
  static const auto schema = [] {
    config::TypedSection<DdsConfig> s("dds",
                                      "DDS telemetry and camera input (Cyclone DDS, ROS 2 wire types)");
    s.add("enabled", &DdsConfig::enabled).doc("Run the DDS participant (false: no DDS at all)");
    s.add("domain_id", &DdsConfig::domain_id)
        .range(0, kMaxDomainId)
        .doc("DDS domain of the telemetry (the ground station's ROS_DOMAIN_ID); at most 230 with security");
    s.add("topic_prefix", &DdsConfig::topic_prefix)
        .items(1, 64)
        .doc("Topics are rt/<prefix>/<name>, seen by ROS 2 as /<prefix>/<name>");
    s.add("map_frame", &DdsConfig::map_frame).items(1, 63).doc("frame_id of pose, path and mesh (W, ENU)");
    s.add("camera_frame", &DdsConfig::camera_frame).items(1, 63).doc("frame_id of published depth images");
    const auto topic = [&s](const char* key, std::string DdsConfig::*field, const char* what) {
      s.add(key, field).items(1, 200).doc(what);
      s.addCheck(key, "a ROS 2 topic name ([A-Za-z0-9_/], no '//', not ending in '/')",
                 [field](const DdsConfig& c) { return rosTopicProblem(c.*field); });
    };
    topic("depth_topic", &DdsConfig::depth_topic,
          "Depth images (sensor_msgs/Image 16UC1 mm or 32FC1 m); '/x' absolute, 'x' under the prefix");
    topic("camera_info_topic", &DdsConfig::camera_info_topic, "The depth camera's sensor_msgs/CameraInfo");
    topic("masks_topic", &DdsConfig::masks_topic,
          "Instance masks (snbv_msgs/InstanceMasks) of the segmentation node");
    s.add("max_stamp_future_s", &DdsConfig::max_stamp_future_s)
        .range(0.0, 10.0)
        .unit("s")
        .doc("Camera samples stamped further ahead of our system time are refused (future_stamp)");
    s.add("nan_depth_is_no_reading", &DdsConfig::nan_depth_is_no_reading)
        .doc("32FC1 depth: NaN/Inf pixels mean no reading (REP 117) instead of refusing the image");
    s.addSection("qos", &DdsConfig::qos, qosSchema());
    s.add("max_samples_per_take", &DdsConfig::max_samples_per_take)
        .range(1, 64)
        .unit("samples")
        .doc("Samples one poll takes from one reader, at most (bounds the poll's cost)");
    s.add("writer_max_blocking_s", &DdsConfig::writer_max_blocking_s)
        .range(0.0, 0.1)
        .unit("s")
        .doc("A reliable write waits at most this long for queue space, then fails and is counted");
    s.add("max_width_px", &DdsConfig::max_width_px)
        .range(16, 8192)
        .unit("px")
        .doc("Widest depth or mask image accepted (buffers are sized for it)");
    s.add("max_height_px", &DdsConfig::max_height_px)
        .range(16, 8192)
        .unit("px")
        .doc("Tallest depth or mask image accepted");
    s.add("max_pending_frames", &DdsConfig::max_pending_frames)
        .range(1, 16)
        .unit("frames")
        .doc("Depth images and mask sets held while waiting for their partner");
    s.add("match_tolerance_s", &DdsConfig::match_tolerance_s)
        .range(0.0, 0.1)
        .unit("s")
        .doc("Depth and masks pair when their stamps differ by at most this");
    s.addChoice("depth_encoding", &DdsConfig::depth_encoding,
                {{"32FC1", DepthEncoding::k32FC1}, {"16UC1", DepthEncoding::k16UC1}})
        .doc("Encoding a frame publisher writes: metres as float, or millimetres as uint16");
    s.addSection("security", &DdsConfig::security, securitySchema());
    s.addCheck("domain_id",
               "at most 230 when security is enabled (Cyclone's access control refuses larger ids)",
               [](const DdsConfig& c) { return domainIdProblem(c); });
    s.addSection("camera_input", &DdsConfig::camera_input, cameraInputSchema());
    s.addCheck("camera_input", "camera_input.domain_id differs from domain_id when camera_input.local_only",
               [](const DdsConfig& c) { return cameraDomainProblem(c); });
    s.add("max_path_poses", &DdsConfig::max_path_poses)
        .range(2, 100000)
        .unit("poses")
        .doc("Longer planned paths are truncated (counted)");
    s.add("max_mesh_triangles", &DdsConfig::max_mesh_triangles)
        .range(1, 2000000)
        .unit("triangles")
        .doc("Larger map meshes are truncated (counted)");
    s.add("max_targets", &DdsConfig::max_targets).range(1, 64).doc("Targets in one status message");
    return s;
  }();
  return schema;
}

}  // namespace snbv::dds
