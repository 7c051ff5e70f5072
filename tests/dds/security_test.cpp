// DDS Security through Cyclone's plugins (Debian's libddsc0debian): with security on, a
// participant without a certificate publishes camera frames and none reaches the
// subscriber, while a participant holding the vehicle's certificate gets through.
// Certificates are made here with openssl; the governance and permissions documents are
// the shipped ones (onboard/dds/security/), signed here by a test permissions CA.
#include <dds/dds.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "loopback_env.hpp"
#include "snbv/dds/config_schema.hpp"
#include "snbv/dds/frames.hpp"
#include "snbv/dds/participant.hpp"
#include "test_frame.hpp"

namespace snbv::dds {
namespace {

using testing::loopbackConfig;
using testing::makeFrame;
using testing::waitUntil;

bool run(const std::string& command) {
  return std::system((command + " >/dev/null 2>&1").c_str()) == 0;
}

/// An identity/permissions CA, the vehicle's certificate and the signed documents in `dir`.
bool makeCredentials(const std::string& dir) {
  const std::string ec = "-newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes";
  const std::string src = std::string(SNBV_SOURCE_DIR) + "/onboard/dds/security";
  return run("openssl req -x509 " + ec + " -keyout " + dir + "/ca.key -out " + dir +
             "/ca.pem -days 2 -subj '/CN=snbv test CA/O=snbv'") &&
         run("openssl req " + ec + " -keyout " + dir + "/vehicle.key -out " + dir +
             "/vehicle.csr -subj '/CN=snbv vehicle/O=snbv'") &&
         run("openssl x509 -req -in " + dir + "/vehicle.csr -CA " + dir + "/ca.pem -CAkey " + dir +
             "/ca.key -CAcreateserial -days 2 -out " + dir + "/vehicle.pem") &&
         run("openssl smime -sign -text -in " + src + "/governance.xml -out " + dir +
             "/governance.p7s -signer " + dir + "/ca.pem -inkey " + dir + "/ca.key") &&
         run("openssl smime -sign -text -in " + src + "/permissions.xml -out " + dir +
             "/permissions.p7s -signer " + dir + "/ca.pem -inkey " + dir + "/ca.key");
}

constexpr std::int64_t kIntruderStampS = 1000;  // the unauthenticated participant's frames
constexpr std::int64_t kVehicleStampS = 2000;   // the authenticated one's

TEST(DdsSecurity, AnUnauthenticatedParticipantsFramesNeverReachTheService) {
  if (!run("command -v openssl")) GTEST_SKIP() << "no openssl";
  const std::string dir = ::testing::TempDir() + "/snbv-dds-sec-" + std::to_string(::getpid());
  ASSERT_TRUE(run("mkdir -p " + dir));
  ASSERT_TRUE(makeCredentials(dir));
  DdsConfig plain = loopbackConfig();
  DdsConfig secure = plain;
  secure.security = {true,
                     dir + "/ca.pem",
                     dir + "/vehicle.pem",
                     dir + "/vehicle.key",
                     dir + "/ca.pem",
                     dir + "/governance.p7s",
                     dir + "/permissions.p7s",
                     ""};

  // The intruder: another process on the domain, no security (the same topics, QoS, types).
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto p = Participant::create(plain);
    if (!p) ::_exit(2);
    auto pub = FramePublisher::create(*p.value());
    if (!pub) ::_exit(3);
    auto f = makeFrame(32, 24, 32, 24, TimePoint{}, 0.0);
    for (int i = 0; i < 300; ++i) {  // 6 s
      f.depth.stamp = f.masks.stamp = TimePoint{std::chrono::seconds(kIntruderStampS + i)};
      (void)pub.value()->publish(f.depth, f.masks);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::_exit(pub.value()->matchedReaders() == 0 ? 0 : 1);  // 0: never matched a secured reader
  }

  auto onboard = Participant::create(secure);
  ASSERT_TRUE(onboard) << onboard.error();
  std::vector<std::int64_t> seen;
  auto sub = FrameSubscriber::create(*onboard.value(), [&](const DepthImage& d, const InstanceMasks&) {
    seen.push_back(std::chrono::duration_cast<std::chrono::seconds>(d.stamp.time_since_epoch()).count());
  });
  ASSERT_TRUE(sub) << sub.error();
  auto vehicle = Participant::create(secure);
  ASSERT_TRUE(vehicle) << vehicle.error();
  auto pub = FramePublisher::create(*vehicle.value());
  ASSERT_TRUE(pub);
  const auto poll = [&] { (void)sub.value()->poll(); };
  ASSERT_TRUE(waitUntil([&] { return pub.value()->matchedReaders() > 0; }, poll, 10.0))
      << "the authenticated publisher never matched (handshake failed?)";
  auto f = makeFrame(32, 24, 32, 24, TimePoint{}, 0.0);
  for (int i = 0; i < 5; ++i) {
    f.depth.stamp = f.masks.stamp = TimePoint{std::chrono::seconds(kVehicleStampS + i)};
    ASSERT_TRUE(pub.value()->publish(f.depth, f.masks).isOk());
    const std::size_t before = seen.size();
    ASSERT_TRUE(waitUntil([&] { return seen.size() > before; }, poll));
  }
  // Keep listening while the intruder publishes.
  (void)waitUntil([] { return false; }, poll, 4.0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the unauthenticated publisher matched a secured reader";
  std::size_t intruder = 0;
  for (const auto s : seen) intruder += s < kVehicleStampS ? 1u : 0u;
  EXPECT_EQ(intruder, 0u);
  EXPECT_EQ(seen.size(), 5u);
  EXPECT_EQ(sub.value()->stats().depth_samples, 5u);  // nothing else was even taken
  (void)run("rm -rf " + dir);
}

// Cyclone itself, past our checks: with the security plugins and the shipped documents a
// participant on 230 is made and one on 231 refused ("Could not find domain 231 in
// governance"; documents naming 231 or 232 do not parse at all: "Can not parse governance
// file", tried by hand with <max>232</max>), while without security 231 and 232 are accepted. Our config
// check says the same (kMaxSecureDomainId; snbv_onboard --check:
// SnbvOnboard.DdsDomainsCycloneWouldRefuseAreRefusedAtCheck).
TEST(DdsSecurity, CycloneRefusesADomainAbove230WithSecurity) {
  if (!run("command -v openssl")) GTEST_SKIP() << "no openssl";
  const std::string dir = ::testing::TempDir() + "/snbv-dds-sec-dom-" + std::to_string(::getpid());
  ASSERT_TRUE(run("mkdir -p " + dir));
  ASSERT_TRUE(makeCredentials(dir));
  testing::useLoopback();
  const std::string plugins = SNBV_DDS_SECURITY_PLUGIN_DIR;
  const std::pair<const char*, std::string> props[] = {
      {"dds.sec.auth.library.path", plugins + "/libdds_security_auth.so"},
      {"dds.sec.auth.library.init", "init_authentication"},
      {"dds.sec.auth.library.finalize", "finalize_authentication"},
      {"dds.sec.crypto.library.path", plugins + "/libdds_security_crypto.so"},
      {"dds.sec.crypto.library.init", "init_crypto"},
      {"dds.sec.crypto.library.finalize", "finalize_crypto"},
      {"dds.sec.access.library.path", plugins + "/libdds_security_ac.so"},
      {"dds.sec.access.library.init", "init_access_control"},
      {"dds.sec.access.library.finalize", "finalize_access_control"},
      {"dds.sec.auth.identity_ca", "file:" + dir + "/ca.pem"},
      {"dds.sec.auth.identity_certificate", "file:" + dir + "/vehicle.pem"},
      {"dds.sec.auth.private_key", "file:" + dir + "/vehicle.key"},
      {"dds.sec.access.permissions_ca", "file:" + dir + "/ca.pem"},
      {"dds.sec.access.governance", "file:" + dir + "/governance.p7s"},
      {"dds.sec.access.permissions", "file:" + dir + "/permissions.p7s"},
  };
  dds_qos_t* qos = dds_create_qos();
  for (const auto& [name, value] : props) dds_qset_prop(qos, name, value.c_str());
  const auto accepted = [&](int domain, bool secure) {
    const dds_entity_t pp =
        dds_create_participant(static_cast<dds_domainid_t>(domain), secure ? qos : nullptr, nullptr);
    if (pp > 0) (void)dds_delete(pp);
    return pp > 0;
  };
  EXPECT_TRUE(accepted(230, true));
  EXPECT_FALSE(accepted(231, true));
  EXPECT_TRUE(accepted(231, false));
  EXPECT_TRUE(accepted(232, false));
  EXPECT_FALSE(accepted(233, false));
  dds_delete_qos(qos);
  DdsConfig c;
  c.security.enabled = true;
  c.domain_id = 230;
  EXPECT_TRUE(domainIdProblem(c).empty());
  c.domain_id = 231;
  EXPECT_FALSE(domainIdProblem(c).empty());
  c.security.enabled = false;
  EXPECT_TRUE(domainIdProblem(c).empty());
  c.domain_id = 233;
  EXPECT_FALSE(domainIdProblem(c).empty());
  (void)run("rm -rf " + dir);
}

}  // namespace
}  // namespace snbv::dds
