#pragma once
// Test set-up of Cyclone DDS on one machine: the loopback interface only, unicast
// discovery (lo has no multicast), and a domain id and topic prefix unique to this
// process so that tests running in parallel (ctest -j) never see each other's samples.

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <string>
#include <thread>

#include "snbv/dds/config.hpp"

namespace snbv::dds::testing {

inline constexpr const char* kLoopbackUri =
    "<CycloneDDS><Domain Id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General>"
    "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>30</"
    "MaxAutoParticipantIndex>"
    "<Peers><Peer Address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";

/// Points Cyclone at the loopback interface (before the first participant is made).
inline void useLoopback() {
  ::setenv("CYCLONEDDS_URI", kLoopbackUri, 1);
}

/// A config on a domain and with a topic prefix derived from this process.
inline DdsConfig loopbackConfig() {
  useLoopback();
  DdsConfig c;
  const auto pid = static_cast<int>(::getpid());
  c.domain_id = 100 + pid % 120;
  c.camera_input.domain_id = pid % 100;  // the local-only camera domain: never the telemetry one
  c.topic_prefix = "snbvtest" + std::to_string(pid);
  // Camera topics under the prefix too (their defaults are absolute RealSense names).
  c.depth_topic = "camera/depth";
  c.camera_info_topic = "camera/camera_info";
  c.masks_topic = "camera/instance_masks";
  c.nan_depth_is_no_reading = true;  // their frames carry a NaN pixel ("no reading", REP 117)
  return c;
}

/// Calls `step` every 2 ms until `done` holds or `timeout_s` passes. True if done.
inline bool waitUntil(const std::function<bool()>& done, const std::function<void()>& step,
                      double timeout_s = 5.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    step();
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return done();
}

}  // namespace snbv::dds::testing
