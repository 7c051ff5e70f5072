// Camera input only from the companion itself (dds.camera_input, README.md "Nobody else's
// frames"): the camera topics live on a domain of their own that the onboard side joins
// bound to the loopback interface, multicast off, discovery by unicast to 127.0.0.1 only
// (Cyclone's General/Interfaces, AllowMulticast and Discovery/Peers, given to
// dds_create_domain). A participant on another interface of this machine (standing for a
// machine on the vehicle's Wi-Fi: it reaches only this machine's address on that network)
// publishes frames on the camera domain, another publishes them on the telemetry domain
// (where a ground station lives); none of theirs is received, while a camera process on
// the companion gets every frame through.
//
// Every publisher is a child process forked before the parent makes any DDS entity
// (Cyclone makes a domain once per process and id, and a fork of a running Cyclone is
// not usable); each TEST is its own process under ctest (gtest_discover_tests).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "loopback_env.hpp"
#include "snbv/config/loader.hpp"
#include "snbv/dds/config_schema.hpp"
#include "snbv/dds/frames.hpp"
#include "snbv/dds/participant.hpp"
#include "test_frame.hpp"

namespace snbv::dds {
namespace {

using testing::loopbackConfig;
using testing::makeFrame;
using testing::waitUntil;

/// A network interface of this machine other than loopback, with its IPv4 address.
struct OtherInterface {
  std::string name;
  std::string address;
};

bool findOtherInterface(OtherInterface& out) {
  ifaddrs* list = nullptr;
  if (::getifaddrs(&list) != 0) return false;
  bool found = false;
  for (const ifaddrs* a = list; a != nullptr && !found; a = a->ifa_next) {
    if (a->ifa_addr == nullptr || a->ifa_addr->sa_family != AF_INET) continue;
    if ((a->ifa_flags & IFF_UP) == 0 || (a->ifa_flags & IFF_LOOPBACK) != 0) continue;
    char text[INET_ADDRSTRLEN] = {};
    const auto* in = reinterpret_cast<const sockaddr_in*>(a->ifa_addr);
    if (::inet_ntop(AF_INET, &in->sin_addr, text, sizeof text) == nullptr) continue;
    out = {a->ifa_name, text};
    found = true;
  }
  ::freeifaddrs(list);
  return found;
}

enum class Side { kCameraDomain, kTelemetryDomain };

constexpr std::int64_t kOffCompanionStampS = 1000;     // frames of the participant on the other interface
constexpr std::int64_t kLocalStampS = 2000;            // frames of the camera on the companion
constexpr std::int64_t kTelemetryDomainStampS = 3000;  // frames published on the telemetry domain

/// Forks a process that publishes `count` frames stamped `stamp_s`, `stamp_s` + 1, … every
/// `period_ms` on `side`. With `wait_for_reader` it first waits (10 s) for a matched reader
/// and exits 0 when it had one; otherwise it exits 0 when it never matched one.
pid_t forkPublisher(const DdsConfig& c, Side side, std::int64_t stamp_s, int count, int period_ms,
                    bool wait_for_reader) {
  const pid_t child = ::fork();
  if (child != 0) return child;
  auto p = side == Side::kCameraDomain ? Participant::createCameraInput(c) : Participant::create(c);
  if (!p) ::_exit(2);
  auto pub = FramePublisher::create(*p.value());
  if (!pub) ::_exit(3);
  if (wait_for_reader && !waitUntil([&] { return pub.value()->matchedReaders() > 0; }, [] {}, 10.0))
    ::_exit(4);
  auto f = makeFrame(32, 24, 32, 24, TimePoint{}, 0.0);
  bool matched = false;
  for (int i = 0; i < count; ++i) {
    f.depth.stamp = f.masks.stamp = TimePoint{std::chrono::seconds(stamp_s + i)};
    (void)pub.value()->publish(f.depth, f.masks);
    matched = matched || pub.value()->matchedReaders() > 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(period_ms));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let the last one arrive
  ::_exit(wait_for_reader == matched ? 0 : 1);
}

int exitStatus(pid_t child) {
  int status = 0;
  if (::waitpid(child, &status, 0) != child || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

/// The onboard side as snbv_onboard wires it: a telemetry participant on dds.domain_id and
/// the frame subscriber on the camera-input participant. Polls for `listen_s` (or until
/// `stop` holds) and returns the stamps [s] of the frames received.
struct Onboard {
  std::unique_ptr<Participant> telemetry;
  std::unique_ptr<Participant> camera;
  std::unique_ptr<FrameSubscriber> sub;
  std::vector<std::int64_t> seen;
  bool create(const DdsConfig& c, std::string& error) {
    auto t = Participant::create(c);
    auto p = Participant::createCameraInput(c);
    if (!t || !p) {
      error = t ? p.error() : t.error();
      return false;
    }
    telemetry = std::move(t).value();
    camera = std::move(p).value();
    auto s = FrameSubscriber::create(*camera, [this](const DepthImage& d, const InstanceMasks&) {
      seen.push_back(std::chrono::duration_cast<std::chrono::seconds>(d.stamp.time_since_epoch()).count());
    });
    if (!s) {
      error = s.error();
      return false;
    }
    sub = std::move(s).value();
    return true;
  }
  void listen(double seconds) {
    (void)waitUntil([] { return false; }, [&] { (void)sub->poll(); }, seconds);
  }
  [[nodiscard]] std::size_t countIn(std::int64_t from_s, std::int64_t to_s) const {
    std::size_t n = 0;
    for (const auto s : seen) n += (s >= from_s && s < to_s) ? 1u : 0u;
    return n;
  }
};

TEST(DdsCameraInput, FramesFromOffTheCompanionOrTheTelemetryDomainNeverCountTheLocalCamerasDo) {
  OtherInterface other;
  if (!findOtherInterface(other)) GTEST_SKIP() << "no network interface besides loopback";
  DdsConfig c = loopbackConfig();
  ASSERT_TRUE(c.camera_input.local_only) << "the default";
  ASSERT_EQ(c.camera_input.interface, "lo");
  // A machine on the vehicle's network: the camera domain, but bound to `other` and
  // discovering this machine at its address there.
  DdsConfig off = c;
  off.camera_input.interface = other.name;
  off.camera_input.peers = {other.address};
  const pid_t off_companion = forkPublisher(off, Side::kCameraDomain, kOffCompanionStampS, 300, 20, false);
  const pid_t telemetry_side =
      forkPublisher(c, Side::kTelemetryDomain, kTelemetryDomainStampS, 300, 20, false);
  const pid_t local = forkPublisher(c, Side::kCameraDomain, kLocalStampS, 5, 300, true);
  ASSERT_GT(off_companion, 0);
  ASSERT_GT(telemetry_side, 0);
  ASSERT_GT(local, 0);

  Onboard onboard;
  std::string error;
  ASSERT_TRUE(onboard.create(c, error)) << error;
  onboard.listen(7.0);  // the intruders publish for 6 s

  EXPECT_EQ(exitStatus(local), 0) << "the local camera never matched the onboard reader";
  EXPECT_EQ(exitStatus(off_companion), 0)
      << "the participant on " << other.name << " matched the camera reader";
  EXPECT_EQ(exitStatus(telemetry_side), 0) << "a camera reader listens on the telemetry domain";
  EXPECT_EQ(onboard.countIn(kLocalStampS, kLocalStampS + 1000), 5u);
  EXPECT_EQ(onboard.countIn(kOffCompanionStampS, kOffCompanionStampS + 1000), 0u) << "from " << other.name;
  EXPECT_EQ(onboard.countIn(kTelemetryDomainStampS, kTelemetryDomainStampS + 1000), 0u)
      << "from the telemetry domain";
  EXPECT_EQ(onboard.sub->stats().depth_samples, 5u);  // nothing else was even taken
}

// The control of the test above: the same participant on the other interface gets its
// frames in once the camera domain is bound to that interface (so it is the interface
// binding that kept them out, not a publisher unable to publish), and with local_only off
// a publisher on the telemetry domain gets in (the old behaviour: anyone on the domain).
TEST(DdsCameraInput, ControlTheSamePublishersGetInWhenTheCameraDomainIsOpenToThem) {
  OtherInterface other;
  if (!findOtherInterface(other)) GTEST_SKIP() << "no network interface besides loopback";
  DdsConfig c = loopbackConfig();
  DdsConfig on_other = c;
  on_other.camera_input.interface = other.name;
  on_other.camera_input.peers = {other.address};
  DdsConfig open = c;
  open.camera_input.local_only = false;
  const pid_t off_companion = forkPublisher(on_other, Side::kCameraDomain, kOffCompanionStampS, 5, 300, true);
  const pid_t telemetry_side =
      forkPublisher(open, Side::kTelemetryDomain, kTelemetryDomainStampS, 5, 300, true);
  ASSERT_GT(off_companion, 0);
  ASSERT_GT(telemetry_side, 0);

  Onboard on_other_side;
  std::string error;
  ASSERT_TRUE(on_other_side.create(on_other, error)) << error;
  Onboard open_side;
  ASSERT_TRUE(open_side.create(open, error)) << error;
  (void)waitUntil([&] { return on_other_side.seen.size() >= 5 && open_side.seen.size() >= 5; },
                  [&] {
                    (void)on_other_side.sub->poll();
                    (void)open_side.sub->poll();
                  },
                  12.0);
  EXPECT_EQ(exitStatus(off_companion), 0);
  EXPECT_EQ(exitStatus(telemetry_side), 0);
  EXPECT_EQ(on_other_side.countIn(kOffCompanionStampS, kOffCompanionStampS + 1000), 5u);
  EXPECT_EQ(open_side.countIn(kTelemetryDomainStampS, kTelemetryDomainStampS + 1000), 5u);
}

TEST(DdsCameraInput, ConfigRefusesACameraDomainThatIsTheTelemetryDomainOrAnInterfaceNameThatBreaksTheXml) {
  DdsConfig c;
  EXPECT_TRUE(cameraDomainProblem(c).empty());
  EXPECT_NE(c.camera_input.domain_id, c.domain_id) << "the defaults are usable";
  auto same = config::loadTextInto("domain_id: 4\ncamera_input:\n  domain_id: 4\n", "test", ddsSchema(), &c);
  ASSERT_FALSE(same);
  EXPECT_NE(same.error().message().find("camera_input"), std::string::npos) << same.error().message();
  DdsConfig d;
  EXPECT_TRUE(config::loadTextInto("domain_id: 4\ncamera_input:\n  domain_id: 4\n  local_only: false\n",
                                   "test", ddsSchema(), &d))
      << "without local_only the camera topics are on dds.domain_id anyway";
  DdsConfig e;
  EXPECT_FALSE(config::loadTextInto("camera_input:\n  interface: 'lo\"/><x'\n", "test", ddsSchema(), &e));
  EXPECT_FALSE(config::loadTextInto("camera_input:\n  peers: ['127.0.0.1<']\n", "test", ddsSchema(), &e));
  EXPECT_FALSE(config::loadTextInto("camera_input:\n  peers: []\n", "test", ddsSchema(), &e));
  // At run time too (a config made in code).
  DdsConfig f = loopbackConfig();
  f.camera_input.domain_id = f.domain_id;
  EXPECT_FALSE(Participant::createCameraInput(f));
  f = loopbackConfig();
  f.camera_input.interface = "nosuchif0";
  auto missing = Participant::createCameraInput(f);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().find("nosuchif0"), std::string::npos) << missing.error();
}

}  // namespace
}  // namespace snbv::dds
