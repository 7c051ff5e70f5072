#include "snbv/common/colour.hpp"

#include <algorithm>
#include <cmath>

namespace snbv {

std::array<std::uint8_t, 3> hsvToRgb(double h, double s, double v) noexcept {
  s = std::isfinite(s) ? std::clamp(s, 0.0, 1.0) : 0.0;
  v = std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0;
  h = std::isfinite(h) ? (h - std::floor(h)) * 6.0 : 0.0;  // [0, 6): the hue circle's sector and place in it
  const int sector = std::clamp(static_cast<int>(h), 0, 5);
  const double f = h - sector;
  const double p = v * (1.0 - s), q = v * (1.0 - s * f), t = v * (1.0 - s * (1.0 - f));
  const std::array<std::array<double, 3>, 6> rgb{
      {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}}};
  const auto byte = [](double x) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(x, 0.0, 1.0) * 255.0));
  };
  const auto& c = rgb[static_cast<std::size_t>(sector)];
  return {byte(c[0]), byte(c[1]), byte(c[2])};
}

}  // namespace snbv
