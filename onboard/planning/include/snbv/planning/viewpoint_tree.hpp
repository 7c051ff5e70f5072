#pragma once
/// The candidate tree: RRT* (or RRT) over viewpoints (x, y, z, yaw), grown from the
/// current pose in observed free space within the flight volume (paper §3.3, after
/// RH-NBV). OMPL provides the R³ × SO(2) state space, its seeded sampling and the GNAT
/// nearest-neighbour structure; the growth loop is ours because an NBV tree has no goal,
/// keeps every node (each is a candidate view) and is reseeded with the rest of the
/// previous best branch (receding horizon) — none of which OMPL's RRTstar offers.
///
/// OMPL stays inside viewpoint_tree.cpp. Planner thread only. Node storage is fixed at
/// construction (max_nodes); OMPL's GNAT allocates while nodes are added, bounded by
/// max_nodes and released by clear().

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>

#include "snbv/common/clock.hpp"
#include "snbv/common/status.hpp"
#include "snbv/planning/config.hpp"
#include "snbv/planning/trajectory.hpp"

namespace snbv::planning {

inline constexpr std::uint32_t kNoParent = 0xFFFFFFFFu;

struct TreeNode {
  Viewpoint viewpoint;
  std::uint32_t parent = kNoParent;  ///< index of b_{j−1}; kNoParent for the root
  double edge_m = 0.0;               ///< δ from the parent [m]
  double cost_m = 0.0;               ///< path length from the root [m]
  std::uint32_t depth = 0;           ///< edges from the root
};

/// Free-space queries the tree needs from the map (observed FREE with clearance;
/// UNKNOWN is not free). Planner thread.
struct FreeSpace {
  std::function<bool(const Eigen::Vector3d& p_W)> point_free;
  std::function<bool(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W)> segment_free;
};

struct TreeStats {
  std::uint64_t samples = 0;   ///< states drawn
  std::uint64_t rejected = 0;  ///< samples or edges not in free space
  std::uint64_t rewires = 0;   ///< RRT* parent changes
  std::uint64_t seeded = 0;    ///< nodes taken over from the previous best branch
  bool deadline_hit = false;   ///< growth stopped by the deadline, not by max_nodes
};

class ViewpointTree {
 public:
  /// Validates `config` and `bounds`; allocates node storage for rrt.max_nodes.
  [[nodiscard]] static Result<std::unique_ptr<ViewpointTree>> create(const RrtConfig& config,
                                                                     const BoundsConfig& bounds);
  ~ViewpointTree();
  ViewpointTree(const ViewpointTree&) = delete;
  ViewpointTree& operator=(const ViewpointTree&) = delete;

  /// Clears the tree and grows a new one from `root` until max_nodes or `deadline`.
  /// `seed_branch`: the remainder of the previous best branch (its first element follows
  /// the root); its viewpoints still in free space are inserted first, in order.
  /// kUnavailable if the root itself is not in free space (the tree is then just the root).
  [[nodiscard]] Status grow(const Viewpoint& root, std::span<const Viewpoint> seed_branch,
                            const FreeSpace& free_space, Deadline deadline) noexcept;

  [[nodiscard]] std::span<const TreeNode> nodes() const noexcept;

  /// Gives `node` another heading (its position, parent and costs stay): the planner's
  /// heading choice. The tree's structure depends on positions only.
  void setYaw(std::uint32_t node, double yaw_rad) noexcept;
  [[nodiscard]] const TreeStats& stats() const noexcept { return stats_; }

  /// Writes the branch root → `node` (root first) into `out`; returns its length, or 0
  /// when `out` is too small.
  std::size_t branch(std::uint32_t node, std::span<std::uint32_t> out) const noexcept;

 private:
  struct Impl;
  explicit ViewpointTree(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  TreeStats stats_;
};

}  // namespace snbv::planning
