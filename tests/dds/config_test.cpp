#include <gtest/gtest.h>

#include "snbv/config/loader.hpp"
#include "snbv/dds/config_schema.hpp"

namespace snbv::dds {
namespace {

TEST(DdsConfig, LoadsAndRejectsOutOfRange) {
  DdsConfig c;
  auto ok =
      config::loadTextInto("domain_id: 7\nqos:\n  depth_image: {history_depth: 3}\ndepth_encoding: 16UC1\n",
                           "test", ddsSchema(), &c);
  ASSERT_TRUE(ok) << ok.error().message();
  EXPECT_EQ(c.domain_id, 7);
  EXPECT_EQ(c.qos.depth_image.history_depth, 3);
  EXPECT_EQ(c.depth_encoding, DepthEncoding::k16UC1);
  DdsConfig d;
  auto bad = config::loadTextInto("qos:\n  masks: {history_depth: 0}\n", "test", ddsSchema(), &d);
  EXPECT_FALSE(bad);
  auto unknown = config::loadTextInto("queue: 3\n", "test", ddsSchema(), &d);
  EXPECT_FALSE(unknown);
}

}  // namespace
}  // namespace snbv::dds
