#include "snbv/dds/participant.hpp"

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
  const dds_entity_t pp = dds_create_participant(static_cast<dds_domainid_t>(config.domain_id), nullptr, nullptr);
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
