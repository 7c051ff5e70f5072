#include "snbv/dds/participant.hpp"

#include <map>
#include <mutex>
#include <utility>

#include "internal.hpp"
#include "snbv/dds/config_schema.hpp"

namespace snbv::dds {

TopicNames topicNames(const std::string& prefix) {
  const std::string p = "rt/" + prefix + "/";
  return {p + "camera/depth",
          p + "camera/camera_info",
          p + "camera/instance_masks",
          p + "pose",
          p + "path",
          p + "status",
          p + "map_mesh"};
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

/// Cyclone's configuration of the local-only camera domain: `interface` only, no multicast,
/// SPDP by unicast to `peers` at the ports of participant indices 0..30 (ParticipantIndex
/// auto: each participant of the domain on one host takes the next free index). Names were
/// checked by networkNameProblem, so nothing here can break out of the XML.
std::string cameraDomainXml(const DdsCameraInputConfig& c) {
  std::string peers;
  for (const std::string& p : c.peers) peers += "<Peer Address=\"" + p + "\"/>";
  return "<CycloneDDS><Domain Id=\"any\"><General><Interfaces><NetworkInterface name=\"" + c.interface +
         "\"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
         "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>30</"
         "MaxAutoParticipantIndex><Peers>" +
         peers + "</Peers></Discovery></Domain></CycloneDDS>";
}

/// The explicitly created camera domains of this process (Cyclone creates a domain once per
/// process and id): the first participant creates it, the last one deletes it.
struct ExplicitDomain {
  dds_entity_t handle = 0;
  int participants = 0;
  std::string xml;
};
std::mutex explicit_domains_mutex;
std::map<int, ExplicitDomain>& explicitDomains() {
  static std::map<int, ExplicitDomain> domains;
  return domains;
}

Result<bool, std::string> acquireCameraDomain(const DdsCameraInputConfig& c) {
  const std::lock_guard<std::mutex> lock(explicit_domains_mutex);
  ExplicitDomain& d = explicitDomains()[c.domain_id];
  const std::string xml = cameraDomainXml(c);
  if (d.participants > 0) {
    if (d.xml != xml) {
      return Err{"DDS: camera domain " + std::to_string(c.domain_id) +
                 " already joined by this process with another interface or peers"};
    }
    ++d.participants;
    return true;
  }
  const dds_entity_t h = dds_create_domain(static_cast<dds_domainid_t>(c.domain_id), xml.c_str());
  if (h < 0) {
    explicitDomains().erase(c.domain_id);
    return Err{"Cyclone DDS refused the local-only camera domain " + std::to_string(c.domain_id) +
               " on interface '" + c.interface + "': " + dds_strretcode(h) +
               (h == DDS_RETCODE_PRECONDITION_NOT_MET
                    ? " (this process is on that domain already: dds.domain_id?)"
                    : " (no such interface?)")};
  }
  d = {h, 1, xml};
  return true;
}

void releaseCameraDomain(int domain_id) {
  const std::lock_guard<std::mutex> lock(explicit_domains_mutex);
  auto it = explicitDomains().find(domain_id);
  if (it == explicitDomains().end()) return;
  if (--it->second.participants > 0) return;
  (void)dds_delete(it->second.handle);  // a domain created explicitly is deleted explicitly
  explicitDomains().erase(it);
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
  if (const std::string problem = domainIdProblem(config); !problem.empty()) return Err{"dds." + problem};
  dds_qos_t* qos = config.security.enabled ? securityQos(config.security) : nullptr;
  const dds_entity_t pp = dds_create_participant(static_cast<dds_domainid_t>(config.domain_id), qos, nullptr);
  if (qos != nullptr) dds_delete_qos(qos);
  if (pp < 0) {
    return Err{std::string("Cyclone DDS refused to create a participant on domain ") +
               std::to_string(config.domain_id) + ": " + dds_strretcode(pp) +
               " (check CYCLONEDDS_URI and the network interface)"};
  }
  return std::unique_ptr<Participant>(new Participant(config, pp, -1));
}

Result<std::unique_ptr<Participant>, std::string> Participant::createCameraInput(const DdsConfig& config) {
  if (!config.camera_input.local_only) return create(config);
  if (!config.enabled) return Err{std::string("DDS is disabled (dds.enabled: false)")};
  for (const std::string* name : {&config.depth_topic, &config.camera_info_topic, &config.masks_topic}) {
    if (const std::string problem = rosTopicProblem(*name); !problem.empty()) {
      return Err{"DDS: camera topic '" + *name + "': " + problem};
    }
  }
  const DdsCameraInputConfig& c = config.camera_input;
  if (const std::string problem = cameraDomainProblem(config); !problem.empty()) return Err{"dds." + problem};
  if (const std::string problem = networkNameProblem(c.interface); !problem.empty()) {
    return Err{"dds.camera_input.interface '" + c.interface + "': " + problem};
  }
  if (c.peers.empty()) return Err{std::string("dds.camera_input.peers: empty")};
  for (const std::string& p : c.peers) {
    if (const std::string problem = networkNameProblem(p); !problem.empty()) {
      return Err{"dds.camera_input.peers '" + p + "': " + problem};
    }
  }
  if (auto acquired = acquireCameraDomain(c); !acquired) return Err{acquired.error()};
  // No security on the camera domain: nothing outside `interface` reaches it.
  const dds_entity_t pp = dds_create_participant(static_cast<dds_domainid_t>(c.domain_id), nullptr, nullptr);
  if (pp < 0) {
    releaseCameraDomain(c.domain_id);
    return Err{std::string("Cyclone DDS refused to create a participant on the camera domain ") +
               std::to_string(c.domain_id) + ": " + dds_strretcode(pp)};
  }
  return std::unique_ptr<Participant>(new Participant(config, pp, c.domain_id));
}

Participant::Participant(const DdsConfig& config, std::int32_t handle, int explicit_domain)
    : config_(config), topics_(topicNames(config)), handle_(handle), explicit_domain_(explicit_domain) {}

Participant::~Participant() {
  (void)dds_delete(handle_);
  if (explicit_domain_ >= 0) releaseCameraDomain(explicit_domain_);
}

}  // namespace snbv::dds
