#include "snbv/dds/participant.hpp"

#include <utility>

#include "internal.hpp"
#include "snbv/dds/config_schema.hpp"

namespace snbv::dds {

TopicNames topicNames(const std::string& prefix) {
  const std::string p = "rt/" + prefix + "/";
  return {p + "camera/depth", p + "camera/camera_info", p + "camera/instance_masks", p + "pose",
          p + "path",         p + "status",             p + "map_mesh"};
}

std::string ddsTopicName(const std::string& prefix, const std::string& ros_name) {
  if (!ros_name.empty() && ros_name.front() == '/') return "rt" + ros_name;
  return "rt/" + prefix + "/" + ros_name;
}

namespace {

/// The participant QoS properties of Cyclone's security plugins (dds_security_api_defs.h
/// DDS_SEC_PROP_*). Caller deletes it.
dds_qos_t* securityQos(const DdsSecurityConfig& s) {
  const std::string dir = s.plugin_dir.empty() ? std::string(SNBV_DDS_SECURITY_PLUGIN_DIR) : s.plugin_dir;
  const auto file = [](const std::string& path) { return "file:" + path; };
  dds_qos_t* q = dds_create_qos();
  const std::pair<const char*, std::string> props[] = {
      {"dds.sec.auth.library.path", dir + "/libdds_security_auth.so"},
      {"dds.sec.auth.library.init", "init_authentication"},
      {"dds.sec.auth.library.finalize", "finalize_authentication"},
      {"dds.sec.crypto.library.path", dir + "/libdds_security_crypto.so"},
      {"dds.sec.crypto.library.init", "init_crypto"},
      {"dds.sec.crypto.library.finalize", "finalize_crypto"},
      {"dds.sec.access.library.path", dir + "/libdds_security_ac.so"},
      {"dds.sec.access.library.init", "init_access_control"},
      {"dds.sec.access.library.finalize", "finalize_access_control"},
      {"dds.sec.auth.identity_ca", file(s.identity_ca)},
      {"dds.sec.auth.identity_certificate", file(s.identity_certificate)},
      {"dds.sec.auth.private_key", file(s.private_key)},
      {"dds.sec.access.permissions_ca", file(s.permissions_ca)},
      {"dds.sec.access.governance", file(s.governance)},
      {"dds.sec.access.permissions", file(s.permissions)},
  };
  for (const auto& [name, value] : props) dds_qset_prop(q, name, value.c_str());
  return q;
}

}  // namespace

TopicNames topicNames(const DdsConfig& config) {
  TopicNames t = topicNames(config.topic_prefix);
  t.depth = ddsTopicName(config.topic_prefix, config.depth_topic);
  t.camera_info = ddsTopicName(config.topic_prefix, config.camera_info_topic);
  t.instance_masks = ddsTopicName(config.topic_prefix, config.masks_topic);
  return t;
}

Result<std::unique_ptr<Participant>, std::string> Participant::create(const DdsConfig& config) {
  if (!config.enabled) return Err{std::string("DDS is disabled (dds.enabled: false)")};
  for (const std::string* name : {&config.depth_topic, &config.camera_info_topic, &config.masks_topic}) {
    if (const std::string problem = rosTopicProblem(*name); !problem.empty()) {
      return Err{"DDS: camera topic '" + *name + "': " + problem};
    }
  }
  if (config.domain_id < 0 || config.domain_id > 232) return Err{std::string("dds.domain_id outside 0..232")};
  dds_qos_t* qos = config.security.enabled ? securityQos(config.security) : nullptr;
  const dds_entity_t pp = dds_create_participant(static_cast<dds_domainid_t>(config.domain_id), qos, nullptr);
  if (qos != nullptr) dds_delete_qos(qos);
  if (pp < 0) {
    return Err{std::string("Cyclone DDS refused to create a participant on domain ") +
               std::to_string(config.domain_id) + ": " + dds_strretcode(pp) +
               " (check CYCLONEDDS_URI and the network interface)"};
  }
  return std::unique_ptr<Participant>(new Participant(config, pp));
}

Participant::Participant(const DdsConfig& config, std::int32_t handle)
    : config_(config), topics_(topicNames(config)), handle_(handle) {}

Participant::~Participant() { (void)dds_delete(handle_); }

}  // namespace snbv::dds
