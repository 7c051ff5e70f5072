#pragma once
/// PX4's HEARTBEAT custom_mode, as PX4 encodes it (PX4-Autopilot
/// src/modules/commander/px4_custom_mode.h: union px4_custom_mode { uint16 reserved;
/// uint8 main_mode; uint8 sub_mode; }, little-endian, so main_mode is bits 16-23 and
/// sub_mode bits 24-31). The same encoding goes into MAV_CMD_DO_SET_MODE as param2 (main)
/// and param3 (sub), with param1 = MAV_MODE_FLAG_CUSTOM_MODE_ENABLED (as MAVSDK and QGC do).

#include <cstdint>

namespace snbv::px4 {

enum MainMode : std::uint8_t {
  kMainManual = 1,
  kMainAltctl = 2,
  kMainPosctl = 3,
  kMainAuto = 4,
  kMainAcro = 5,
  kMainOffboard = 6,
  kMainStabilized = 7,
};
enum AutoSubMode : std::uint8_t {
  kSubAutoReady = 1,
  kSubAutoTakeoff = 2,
  kSubAutoLoiter = 3,
  kSubAutoMission = 4,
  kSubAutoRtl = 5,
  kSubAutoLand = 6,
};

inline constexpr std::uint8_t kMavAutopilotPx4 = 12;  ///< MAV_AUTOPILOT_PX4

[[nodiscard]] constexpr std::uint8_t mainMode(std::uint32_t custom_mode) noexcept {
  return static_cast<std::uint8_t>((custom_mode >> 16) & 0xFFu);
}
[[nodiscard]] constexpr std::uint8_t subMode(std::uint32_t custom_mode) noexcept {
  return static_cast<std::uint8_t>((custom_mode >> 24) & 0xFFu);
}
[[nodiscard]] constexpr std::uint32_t customMode(std::uint8_t main, std::uint8_t sub = 0) noexcept {
  return (std::uint32_t{main} << 16) | (std::uint32_t{sub} << 24);
}

}  // namespace snbv::px4
