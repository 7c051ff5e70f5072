#include "snbv/common/status.hpp"

#include <gtest/gtest.h>

#include <string>

#include "snbv/testing/allocation_counter.hpp"

namespace {

snbv::Result<int> halve(int x) {
  if (x % 2 != 0) return snbv::Err{snbv::Status(snbv::StatusCode::kInvalidArgument, "odd")};
  return x / 2;
}

}  // namespace

TEST(Status, DefaultIsOk) {
  const snbv::Status s;
  EXPECT_TRUE(s.isOk());
  EXPECT_TRUE(static_cast<bool>(s));
  EXPECT_EQ(s.code(), snbv::StatusCode::kOk);
  EXPECT_TRUE(s.message().empty());
}

TEST(Status, CarriesCodeAndStaticMessage) {
  const snbv::Status s(snbv::StatusCode::kResourceExhausted, "pool full");
  EXPECT_FALSE(s.isOk());
  EXPECT_EQ(s.code(), snbv::StatusCode::kResourceExhausted);
  EXPECT_EQ(s.message(), "pool full");
  EXPECT_EQ(snbv::toString(s.code()), "resource_exhausted");
}

TEST(Status, EveryCodeHasAName) {
  for (int c = 0; c <= static_cast<int>(snbv::StatusCode::kInternal); ++c) {
    EXPECT_NE(snbv::toString(static_cast<snbv::StatusCode>(c)), "unknown") << c;
  }
}

TEST(Result, ValueOrError) {
  const auto ok = halve(8);
  ASSERT_TRUE(ok.hasValue());
  EXPECT_EQ(*ok, 4);
  const auto bad = halve(3);
  ASSERT_FALSE(bad.hasValue());
  EXPECT_EQ(bad.error().code(), snbv::StatusCode::kInvalidArgument);
  EXPECT_EQ(bad.error().message(), "odd");
}

TEST(Result, CustomErrorType) {
  snbv::Result<int, std::string> r = snbv::Err{std::string("broken")};
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error(), "broken");
}

TEST(Result, StatusPathDoesNotAllocate) {
  snbv::testing::AllocationCounter heap;
  int sum = 0;
  for (int i = 0; i < 100; ++i) {
    const auto r = halve(i);
    if (r) sum += *r;
  }
  const auto allocations = heap.count();  // read before any assertion can allocate
  EXPECT_EQ(sum, 1225);
  EXPECT_EQ(allocations, 0u);
}
