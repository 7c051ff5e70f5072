#pragma once
/// Collision monitor: the vehicle's body, a sphere of configurable radius around B's
/// origin, against the scene's geometry (exact distances to primitives, closest points on
/// mesh triangles). Each new contact (entering contact with an object) is an event in the
/// results; staying in contact is one event. A mission test fails on any event. Each event
/// says when, where, how fast, what (object and part), how deep, and what was being flown
/// (the plan and the trajectory segment; summary.json "collision_events").
///
/// Single-threaded; fixed memory (events beyond the capacity are counted, not stored).

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "snbv/common/clock.hpp"
#include "snbv/planning/trajectory.hpp"
#include "snbv/sim_hil/scene.hpp"

namespace snbv::sim {

/// What was being flown when a contact began (set by the onboard side's adapter).
struct FlightContext {
  std::int64_t plan = -1;  ///< 0-based index of the plan flown; −1 before the first
  TimePoint since{};       ///< when that plan's trajectory started
  const planning::Trajectory* trajectory = nullptr;  ///< its trajectory (outlives the context); null: hold
};

struct CollisionEvent {
  TimePoint stamp{};
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< body position at contact [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  ///< body velocity at contact [m/s]
  std::uint32_t object = 0;                       ///< index into Scene::objects
  std::int32_t part = -1;      ///< the object's part hit (ObjectConfig::parts); −1: a mesh
  double penetration_m = 0.0;  ///< radius − distance at the first contact sample
  std::int64_t plan = -1;      ///< FlightContext::plan at contact
  double plan_t_s = 0.0;       ///< time since that plan's trajectory started [s]
  /// The trajectory segment (from viewpoint `segment` to `segment` + 1) nearest the
  /// contact; −1 when no trajectory was flown (a hold).
  std::int32_t segment = -1;
  Eigen::Vector3d segment_from_W = Eigen::Vector3d::Zero();  ///< its end points [m]
  Eigen::Vector3d segment_to_W = Eigen::Vector3d::Zero();
};

class CollisionMonitor {
 public:
  static constexpr std::size_t kMaxEvents = 256;

  /// `scene` must outlive the monitor. Start-up only (allocates per-primitive bounds).
  CollisionMonitor(const Scene& scene, double body_radius_m);

  /// Checks the body at p_W at time `stamp`; true when in contact with anything.
  /// O(primitives) with bounding-box rejection; no allocation.
  bool check(TimePoint stamp, const Eigen::Vector3d& p_W,
             const Eigen::Vector3d& v_W = Eigen::Vector3d::Zero()) noexcept;
  /// What is flown from now on; copied into each new event. No allocation.
  void setContext(const FlightContext& context) noexcept { context_ = context; }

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
  FlightContext context_{};
};

}  // namespace snbv::sim
