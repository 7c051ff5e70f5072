#pragma once
/// Colours for pictures of the map and the scene (mesh vertex colours, instance masks,
/// depth images): HSV to 8-bit RGB.

#include <array>
#include <cstdint>

namespace snbv {

/// HSV to RGB, each channel rounded to 0..255. `h` wraps (any real number; 1 is a full turn;
/// not finite: 0), `s` and `v` are clamped to [0, 1] (not finite: 0).
[[nodiscard]] std::array<std::uint8_t, 3> hsvToRgb(double h, double s, double v) noexcept;

}  // namespace snbv
