#pragma once
/// Stamps in system time (CLOCK_REALTIME: what ROS 2 nodes and camera drivers put in
/// std_msgs/Header, what rosbag and `ros2 topic delay` compare against) and the steady clock
/// the service runs on, mapped both ways once, here.
///
/// The offset system − steady is measured by reading steady, system, steady and taking the
/// midpoint (error ≤ half the bracket, typically well under 1 µs). refresh() measures again
/// and adopts the new offset only when it moved by more than `hysteresis` (an NTP step or
/// an accumulated slew), so a stamp converted twice gives the same answer and a round trip
/// steady → system → steady is exact between real clock changes.
///
/// Any thread (the offset is one atomic); allocation-free; a few clock reads per refresh().

#include <atomic>
#include <chrono>
#include <cstdint>

#include "snbv/common/clock.hpp"

namespace snbv {

class SystemTimeMap {
 public:
  /// `steady` is the service's clock. `system` stands in for CLOCK_REALTIME in tests
  /// (nullptr: the real one). Both outlive the map. Measures the offset once.
  explicit SystemTimeMap(const Clock& steady, const Clock* system = nullptr,
                         Duration hysteresis = std::chrono::microseconds(200)) noexcept;

  /// System time now (the real CLOCK_REALTIME, or the injected clock).
  [[nodiscard]] TimePoint systemNow() const noexcept;
  /// Measures the offset again; adopts it if it moved by more than the hysteresis. True then.
  bool refresh() noexcept;
  /// system − steady, as last adopted.
  [[nodiscard]] Duration offset() const noexcept {
    return Duration{offset_ns_.load(std::memory_order_relaxed)};
  }
  [[nodiscard]] TimePoint toSteady(TimePoint system_stamp) const noexcept { return system_stamp - offset(); }
  [[nodiscard]] TimePoint toSystem(TimePoint steady_stamp) const noexcept { return steady_stamp + offset(); }
  /// Times the offset changed (NTP steps, slews beyond the hysteresis).
  [[nodiscard]] std::uint64_t adjustments() const noexcept {
    return adjustments_.load(std::memory_order_relaxed);
  }

 private:
  [[nodiscard]] Duration measure() const noexcept;
  const Clock& steady_;
  const Clock* system_;
  Duration hysteresis_;
  std::atomic<std::int64_t> offset_ns_{0};
  std::atomic<std::uint64_t> adjustments_{0};
};

}  // namespace snbv
