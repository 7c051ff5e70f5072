#include <gtest/gtest.h>

#include "snbv/config/loader.hpp"
#include "snbv/perception/config_schema.hpp"

namespace snbv {
namespace {

TEST(PerceptionConfig, DefaultsLoadAndNewKeysAreRead) {
  const auto r = config::loadText<PerceptionConfig>(
      "min_mask_score: 0.6\n"
      "segmentation:\n"
      "  depth_discontinuity_ratio: 0.05\n"
      "  normal_smoothing_px: 7\n"
      "  concave_edge_angle_deg: 20\n"
      "  max_segments: 512\n"
      "association:\n"
      "  min_overlap_fraction: 0.4\n"
      "  instance_capacity: 300\n",
      "perception.yaml", perceptionSchema());
  ASSERT_TRUE(r.hasValue()) << r.error().problem;
  EXPECT_DOUBLE_EQ(r->min_mask_score, 0.6);
  EXPECT_DOUBLE_EQ(r->segmentation.depth_discontinuity_ratio, 0.05);
  EXPECT_EQ(r->segmentation.normal_smoothing_px, 7);
  EXPECT_DOUBLE_EQ(r->segmentation.concave_edge_angle_deg, 20.0);
  EXPECT_EQ(r->segmentation.max_segments, 512);
  EXPECT_EQ(r->segmentation.min_segment_px, DepthSegmentationConfig{}.min_segment_px);
  EXPECT_DOUBLE_EQ(r->association.min_overlap_fraction, 0.4);
  EXPECT_EQ(r->association.instance_capacity, 300);
}

TEST(PerceptionConfig, OutOfRangeAndInconsistentValuesAreRefusedByName) {
  struct Case {
    const char* text;
    const char* key;
  };
  const Case cases[] = {
      {"segmentation:\n  normal_smoothing_px: 4\n", "segmentation.normal_smoothing_px"},
      {"segmentation:\n  concave_edge_angle_deg: 95\n", "segmentation.concave_edge_angle_deg"},
      {"segmentation:\n  max_segments: 0\n", "segmentation.max_segments"},
      {"association:\n  instance_capacity: 65535\n", "association.instance_capacity"},
      {"association:\n  min_overlap_fraction: 0\n", "association.min_overlap_fraction"},
      {"association:\n  unknown_key: 1\n", "association.unknown_key"},
  };
  for (const Case& c : cases) {
    const auto r = config::loadText<PerceptionConfig>(c.text, "perception.yaml", perceptionSchema());
    ASSERT_FALSE(r.hasValue()) << c.text;
    EXPECT_NE(r.error().key.find(c.key), std::string::npos) << r.error().key << " for " << c.text;
  }
}

TEST(PerceptionConfig, EveryKeyHasADoc) {
  for (const config::Section* s : {static_cast<const config::Section*>(&depthSegmentationSchema()),
                                   static_cast<const config::Section*>(&semanticAssociationSchema())}) {
    for (const config::Entry& e : s->entries()) EXPECT_FALSE(e.help.empty()) << e.key;
  }
}

}  // namespace
}  // namespace snbv
