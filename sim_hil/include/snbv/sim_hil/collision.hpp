#pragma once
/// Collision monitor: the vehicle's body, a sphere of configurable radius around B's
/// origin, against the scene's geometry (exact distances to primitives, closest points on
/// mesh triangles). Each new contact (entering contact with an object) is an event in the
/// results; staying in contact is one event. A mission test fails on any event.
///
/// Single-threaded; fixed memory (events beyond the capacity are counted, not stored).

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "snbv/common/clock.hpp"
#include "snbv/sim_hil/scene.hpp"

namespace snbv::sim {

struct CollisionEvent {
  TimePoint stamp{};
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< body position at contact [m]
  std::uint32_t object = 0;                       ///< index into Scene::objects
  double penetration_m = 0.0;                     ///< radius − distance at the first contact sample
};

class CollisionMonitor {
 public:
  static constexpr std::size_t kMaxEvents = 256;

  /// `scene` must outlive the monitor. Start-up only (allocates per-primitive bounds).
  CollisionMonitor(const Scene& scene, double body_radius_m);

  /// Checks the body at p_W at time `stamp`; true when in contact with anything.
  /// O(primitives) with bounding-box rejection; no allocation.
  bool check(TimePoint stamp, const Eigen::Vector3d& p_W) noexcept;

  /// Distance [m] from p_W to the nearest scene surface (negative inside a solid), and the
  /// object it belongs to. No allocation.
  [[nodiscard]] double clearance(const Eigen::Vector3d& p_W, std::uint32_t* object = nullptr) const noexcept;

  [[nodiscard]] std::size_t eventCount() const noexcept { return event_count_; }  ///< all, stored or not
  [[nodiscard]] const CollisionEvent* events() const noexcept { return events_.data(); }
  [[nodiscard]] std::size_t storedEvents() const noexcept { return std::min(event_count_, kMaxEvents); }
  [[nodiscard]] double bodyRadius() const noexcept { return radius_m_; }

 private:
  const Scene& scene_;
  double radius_m_;
  std::vector<Eigen::AlignedBox3d> prim_bounds_;  // inflated by the radius
  std::array<CollisionEvent, kMaxEvents> events_{};
  std::size_t event_count_ = 0;
  bool in_contact_ = false;
  std::uint32_t contact_object_ = 0;
};

}  // namespace snbv::sim
