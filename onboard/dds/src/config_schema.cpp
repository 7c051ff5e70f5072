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
    SNBV_CONFIG_ENTRIES(s, SNBV_DDS_CAMERA_INPUT_KEYS);
    s.addCheck("interface", "an interface name ([A-Za-z0-9_.:-])",
               [](const DdsCameraInputConfig& c) { return networkNameProblem(c.interface); });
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

SNBV_CONFIG_SCHEMA(topicQosSchema, TopicQos, SNBV_TOPIC_QOS_KEYS, "qos",
                   "Our reader's or writer's QoS on one topic")

SNBV_CONFIG_SCHEMA(qosSchema, DdsQosConfig, SNBV_DDS_QOS_KEYS, "qos",
                   "Every topic's QoS (defaults: realsense2_camera 4.x and rclcpp's)")

const config::TypedSection<DdsSecurityConfig>& securitySchema() {
  static const auto schema = [] {
    config::TypedSection<DdsSecurityConfig> s("security",
                                              "DDS Security: authentication, access control, encryption");
    SNBV_CONFIG_ENTRIES(s, SNBV_DDS_SECURITY_KEYS);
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
    SNBV_CONFIG_ENTRIES(s, SNBV_DDS_KEYS);
    const auto topic = [&s](const char* key, std::string DdsConfig::*field) {
      s.addCheck(key, "a ROS 2 topic name ([A-Za-z0-9_/], no '//', not ending in '/')",
                 [field](const DdsConfig& c) { return rosTopicProblem(c.*field); });
    };
    topic("depth_topic", &DdsConfig::depth_topic);
    topic("camera_info_topic", &DdsConfig::camera_info_topic);
    topic("masks_topic", &DdsConfig::masks_topic);
    s.addCheck("domain_id",
               "at most 230 when security is enabled (Cyclone's access control refuses larger ids)",
               [](const DdsConfig& c) { return domainIdProblem(c); });
    s.addCheck("camera_input", "camera_input.domain_id differs from domain_id when camera_input.local_only",
               [](const DdsConfig& c) { return cameraDomainProblem(c); });
    return s;
  }();
  return schema;
}

}  // namespace snbv::dds
