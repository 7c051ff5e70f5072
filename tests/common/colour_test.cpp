// HSV to RGB on the hue circle's corners and sectors, wrapping and clamping.
#include "snbv/common/colour.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace {

using Rgb = std::array<std::uint8_t, 3>;

TEST(HsvToRgb, PrimariesSecondariesGreysAndWrap) {
  EXPECT_EQ(snbv::hsvToRgb(0.0, 1.0, 1.0), (Rgb{255, 0, 0}));
  EXPECT_EQ(snbv::hsvToRgb(1.0 / 6.0, 1.0, 1.0), (Rgb{255, 255, 0}));
  EXPECT_EQ(snbv::hsvToRgb(2.0 / 6.0, 1.0, 1.0), (Rgb{0, 255, 0}));
  EXPECT_EQ(snbv::hsvToRgb(3.0 / 6.0, 1.0, 1.0), (Rgb{0, 255, 255}));
  EXPECT_EQ(snbv::hsvToRgb(4.0 / 6.0, 1.0, 1.0), (Rgb{0, 0, 255}));
  EXPECT_EQ(snbv::hsvToRgb(5.0 / 6.0, 1.0, 1.0), (Rgb{255, 0, 255}));
  EXPECT_EQ(snbv::hsvToRgb(0.25, 0.0, 0.5), (Rgb{128, 128, 128}));  // no saturation: grey
  EXPECT_EQ(snbv::hsvToRgb(0.7, 1.0, 0.0), (Rgb{0, 0, 0}));
  EXPECT_EQ(snbv::hsvToRgb(1.0 + 2.0 / 6.0, 1.0, 1.0), snbv::hsvToRgb(2.0 / 6.0, 1.0, 1.0));  // wraps
  EXPECT_EQ(snbv::hsvToRgb(-1.0 / 6.0, 1.0, 1.0), snbv::hsvToRgb(5.0 / 6.0, 1.0, 1.0));
  EXPECT_EQ(snbv::hsvToRgb(0.0, 2.0, 7.0), (Rgb{255, 0, 0}));  // clamped
  // Not finite (a depth pixel without a return): a colour, not a read outside the table.
  EXPECT_EQ(snbv::hsvToRgb(std::nan(""), 1.0, 1.0), (Rgb{255, 0, 0}));
  EXPECT_EQ(snbv::hsvToRgb(std::numeric_limits<double>::infinity(), 1.0, 1.0), (Rgb{255, 0, 0}));
  EXPECT_EQ(snbv::hsvToRgb(0.5, std::nan(""), std::nan("")), (Rgb{0, 0, 0}));
  // Halfway through the first sector: green at half.
  EXPECT_EQ(snbv::hsvToRgb(1.0 / 12.0, 1.0, 1.0), (Rgb{255, 128, 0}));
}

}  // namespace
