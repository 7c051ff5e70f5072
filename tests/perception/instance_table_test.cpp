#include "snbv/perception/instance_table.hpp"

#include <gtest/gtest.h>

#include "snbv/msgs/frames.hpp"
#include "snbv/testing/allocation_counter.hpp"

namespace snbv {
namespace {

const ClassId kChair = *classId("chair");
const ClassId kCouch = *classId("couch");
const ClassId kBed = *classId("bed");

TEST(InstanceTable, IdsAreDenseFromOneAndExhaustionIsCounted) {
  InstanceTable table(3);
  snbv::testing::AllocationCounter heap;
  const InstanceId a = table.create(kChair);
  const InstanceId b = table.create(kCouch);
  const InstanceId c = table.create(kBed);
  const InstanceId d = table.create(kBed);
  const auto allocations = heap.count();
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 2);
  EXPECT_EQ(c, 3);
  EXPECT_EQ(d, kNoInstance);
  EXPECT_EQ(table.stats().exhausted, 1u);
  EXPECT_EQ(table.size(), 3);
  EXPECT_EQ(allocations, 0u);
}

TEST(InstanceTable, ClassIsThePluralityAndTiesKeepTheCurrentClass) {
  InstanceTable table(4);
  const InstanceId id = table.create(kChair);
  EXPECT_EQ(table.classOf(id), kChair);
  ASSERT_TRUE(table.vote(id, kCouch).isOk());
  EXPECT_EQ(table.classOf(id), kChair);  // 1 : 1
  ASSERT_TRUE(table.vote(id, kCouch).isOk());
  EXPECT_EQ(table.classOf(id), kCouch);  // 1 : 2
  ASSERT_TRUE(table.vote(id, kBed).isOk());
  ASSERT_TRUE(table.vote(id, kBed).isOk());
  EXPECT_EQ(table.classOf(id), kCouch);  // bed ties couch at 2 : 2
  ASSERT_TRUE(table.vote(id, kBed).isOk());
  EXPECT_EQ(table.classOf(id), kBed);
  EXPECT_EQ(table.totalVotes(id), 6u);
  EXPECT_EQ(table.votes(id, kCouch), 2u);
  EXPECT_EQ(table.stats().class_flips, 2u);
}

TEST(InstanceTable, BadVotesAreRefusedAndCounted) {
  InstanceTable table(2);
  const InstanceId id = table.create(kChair);
  EXPECT_EQ(table.vote(2, kChair).code(), StatusCode::kNotFound);
  EXPECT_EQ(table.vote(kNoInstance, kChair).code(), StatusCode::kNotFound);
  EXPECT_EQ(table.vote(kNotSeenByRgb, kChair).code(), StatusCode::kNotFound);
  EXPECT_EQ(table.vote(id, static_cast<ClassId>(kClassCount)).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(table.create(static_cast<ClassId>(250)), kNoInstance);
  EXPECT_EQ(table.stats().bad_votes, 5u);
  EXPECT_EQ(table.classOf(kNotSeenByRgb), kBackgroundClass);
  table.clear();
  EXPECT_EQ(table.size(), 0);
  EXPECT_FALSE(table.contains(id));
  EXPECT_EQ(table.create(kBed), 1);
  EXPECT_EQ(table.votes(1, kChair), 0u);
}

}  // namespace
}  // namespace snbv
