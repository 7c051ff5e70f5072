// Frontier-based exploration (Yoder & Scherer 2016), the paper's second baseline:
// frontier voxels (observed FREE next to UNKNOWN) grouped into compact clusters; the tree
// node that reaches a large-enough cluster at least cost is flown to, the whole path, and
// its view faces the cluster. Views are not scored. Done when no cluster is left.

#include <algorithm>
#include <cmath>
#include <vector>

#include "planner_policy.hpp"

namespace snbv::planning {

namespace {

constexpr double kFrontierSameM = 0.3;  ///< frontier clusters whose centroids are this close are the same

class FrontierPolicy final : public PlannerPolicy {
 public:
  FrontierPolicy(const PlanningConfig& config, double voxel_size_m, const PlanningVolume& volume,
                 PlannerStats& stats)
      : config_(config), voxel_size_(voxel_size_m), volume_(volume), stats_(stats) {
    frontier_label_.resize(volume.cellCount());
    frontier_queue_.reserve(1 << 16);
    clusters_.reserve(1 << 12);
    frontier_done_.reserve(1024);
  }

  bool scoresViews() const noexcept override { return false; }

  Selection select(PlanState& s, bool search) noexcept override {
    (void)search;
    Selection out;
    out.frontier_clusters = findFrontiers();
    if (scanInPlace(s, out)) return out;
    out.best = nearestView(s, out.goal_yaw_rad, s.vehicle_W);
    // Done when no large cluster is left that has not been set aside, in a volume with
    // observed free space (before the first frames there is none: not the end of it).
    out.mode =
        frontier_free_cells_ > 0 && frontier_eligible_ == 0 && s.tree_complete ? Mode::kDone : Mode::kSearch;
    return out;
  }

  // The whole path to the chosen view (Yoder & Scherer).
  std::size_t lastFlown(std::span<const std::uint32_t> path, std::span<const TreeNode> nodes,
                        bool search) const noexcept override {
    (void)nodes, (void)search;
    return path.size() - 1;
  }

 private:
  struct Cluster {
    Eigen::Vector3d centroid_W = Eigen::Vector3d::Zero();
    std::size_t size = 0;
  };

  /// A tree that cannot leave the vehicle's spot (every node within kFrontierSameM of it:
  /// the observed free space around the vehicle is too small for its clearance, as at the
  /// collapsed room's start, facing its corner with the unseen space behind) gives no view
  /// of any cluster but a turn towards it, and looking at a cluster from here again is what
  /// sets it aside: the planner would set aside every cluster in front of it and end the
  /// mission unexplored without ever moving. Instead it flies to the tree's node farthest
  /// from the vehicle (a few centimetres; frames from there grow the free space), or, when
  /// even that is not away from here, to its first turn candidate (a quarter turn with 3 of
  /// them); nothing is set aside meanwhile.
  bool scanInPlace(PlanState& s, Selection& out) const noexcept {
    if (s.config.rrt.turn_candidates < 1 || s.nodes.size() < 2 || frontier_free_cells_ == 0) return false;
    std::uint32_t farthest = 1;  // the first turn candidate (the tree puts them right after the root)
    double far_m = 0.0;
    for (std::size_t i = 1; i < s.nodes.size(); ++i) {
      const double d = (s.nodes[i].viewpoint.p_W - s.vehicle_W).norm();
      if (d >= kFrontierSameM) return false;
      if (d > far_m) {
        far_m = d;
        farthest = static_cast<std::uint32_t>(i);
      }
    }
    out.best = far_m > 0.05 ? farthest : 1u;
    out.goal_yaw_rad = s.nodes[out.best].viewpoint.yaw_rad;
    out.mode = Mode::kSearch;
    s.branch_gain[out.best] = 1.0;
    return true;
  }

  /// Frontier selection (Yoder & Scherer 2016): the tree node that reaches a large-enough
  /// frontier cluster at least cost, cost = path length + distance beyond the view
  /// distance to the cluster's centroid. `face_yaw` gets the yaw towards that cluster.
  ///
  /// A cluster chosen again by a plan from (nearly) the same place, after the previous
  /// plan already turned the camera to it, and still there, cannot be cleared from where
  /// the tree reaches (its unknown side is hidden, e.g. behind furniture or in a wall):
  /// it is set aside (`frontier_done_`, bounded) and never chosen again. Without this the
  /// planner would look at that cluster forever and never fly.
  std::uint32_t nearestView(PlanState& s, double& face_yaw, const Eigen::Vector3d& vehicle_W) {
    const auto nodes = s.nodes;
    std::uint32_t best = kNoParent;
    double best_cost = INFINITY;
    const Cluster* chosen = nullptr;
    const auto setAside = [&](const Eigen::Vector3d& c) {
      for (const Eigen::Vector3d& d : frontier_done_) {
        if ((d - c).norm() < kFrontierSameM) return true;
      }
      return false;
    };
    frontier_eligible_ = 0;
    // Views of a cluster are the tree nodes within view distance of it, at the cost of the
    // path there (Yoder & Scherer). Only when no node sees any cluster does the vehicle
    // head for the nearest one: cost = the distance still to cover, path length only
    // breaking ties — with path and remaining distance traded one to one, turning in place
    // would always tie and the vehicle would never leave its start.
    bool any_view = false;
    for (const Cluster& c : clusters_) {
      if (c.size < static_cast<std::size_t>(config_.frontier.min_cluster_voxels) || setAside(c.centroid_W))
        continue;
      for (std::size_t i = 1; i < nodes.size() && !any_view; ++i) {
        any_view = (nodes[i].viewpoint.p_W - c.centroid_W).norm() <= config_.frontier.view_distance_m;
      }
    }
    for (const Cluster& c : clusters_) {
      if (c.size < static_cast<std::size_t>(config_.frontier.min_cluster_voxels) || setAside(c.centroid_W))
        continue;
      ++frontier_eligible_;
      for (std::size_t i = 1; i < nodes.size(); ++i) {
        const double dist = (nodes[i].viewpoint.p_W - c.centroid_W).norm();
        const bool sees = dist <= config_.frontier.view_distance_m;
        if (any_view && !sees) continue;
        const double cost =
            any_view ? nodes[i].cost_m : (dist - config_.frontier.view_distance_m) + 1e-3 * nodes[i].cost_m;
        if (cost < best_cost) {
          best_cost = cost;
          best = static_cast<std::uint32_t>(i);
          const Eigen::Vector3d d = c.centroid_W - nodes[i].viewpoint.p_W;
          face_yaw = std::atan2(d.y(), d.x());
          chosen = &c;
        }
      }
    }
    if (chosen != nullptr) {
      const bool again = (chosen->centroid_W - last_frontier_W_).norm() < kFrontierSameM;
      const bool stayed = (vehicle_W - last_frontier_from_W_).norm() < kFrontierSameM;
      if (again && stayed) {
        if (frontier_done_.size() < frontier_done_.capacity()) frontier_done_.push_back(chosen->centroid_W);
        ++stats_.frontiers_set_aside;
      }
      last_frontier_W_ = chosen->centroid_W;
      last_frontier_from_W_ = vehicle_W;
    }
    if (best != kNoParent) s.branch_gain[best] = 1.0 / (1.0 + std::max(0.0, best_cost));
    return best;
  }

  /// Frontier clusters_ of the flight volume: observed FREE cells with an UNKNOWN face
  /// neighbour, grouped by 26-connectivity. Returns how many are large enough.
  std::size_t findFrontiers() {
    constexpr std::uint32_t kNone = 0xFFFFFFFFu, kFrontier = 0xFFFFFFFEu;
    std::fill(frontier_label_.begin(), frontier_label_.end(), kNone);
    clusters_.clear();
    frontier_free_cells_ = 0;
    const auto toKey = [&](const std::array<double, 3>& p, int k) {
      return static_cast<int>(std::floor(p[static_cast<std::size_t>(k)] / voxel_size_));
    };
    const mapping::GridIndex a{toKey(config_.bounds.min_m, 0), toKey(config_.bounds.min_m, 1),
                               toKey(config_.bounds.min_m, 2)};
    const mapping::GridIndex b{toKey(config_.bounds.max_m, 0), toKey(config_.bounds.max_m, 1),
                               toKey(config_.bounds.max_m, 2)};
    const auto state = [&](int x, int y, int z) {
      const mapping::GridIndex v{x, y, z};
      return volume_.contains(v) ? PlanningVolume::stateOf(volume_.cell(volume_.index(v)))
                                 : mapping::VoxelState::kUnknown;
    };
    for (int z = a.z; z <= b.z; ++z)
      for (int y = a.y; y <= b.y; ++y)
        for (int x = a.x; x <= b.x; ++x) {
          if (state(x, y, z) != mapping::VoxelState::kFree) continue;
          ++frontier_free_cells_;
          const bool frontier = state(x + 1, y, z) == mapping::VoxelState::kUnknown ||
                                state(x - 1, y, z) == mapping::VoxelState::kUnknown ||
                                state(x, y + 1, z) == mapping::VoxelState::kUnknown ||
                                state(x, y - 1, z) == mapping::VoxelState::kUnknown ||
                                state(x, y, z + 1) == mapping::VoxelState::kUnknown ||
                                state(x, y, z - 1) == mapping::VoxelState::kUnknown;
          if (frontier) frontier_label_[volume_.index({x, y, z})] = kFrontier;
        }
    std::size_t large = 0;
    for (int z = a.z; z <= b.z; ++z)
      for (int y = a.y; y <= b.y; ++y)
        for (int x = a.x; x <= b.x; ++x) {
          const std::size_t seed = volume_.index({x, y, z});
          if (frontier_label_[seed] != kFrontier || clusters_.size() == clusters_.capacity()) continue;
          const auto id = static_cast<std::uint32_t>(clusters_.size());
          const double extent_voxels = config_.frontier.max_cluster_extent_m / voxel_size_;
          const int extent2 = static_cast<int>(extent_voxels * extent_voxels);
          Cluster cluster;
          frontier_queue_.clear();
          frontier_queue_.push_back(static_cast<std::uint32_t>(seed));
          frontier_label_[seed] = id;
          for (std::size_t head = 0; head < frontier_queue_.size(); ++head) {
            const mapping::GridIndex v = volume_.keyOf(frontier_queue_[head]);
            cluster.centroid_W += Eigen::Vector3d(v.x + 0.5, v.y + 0.5, v.z + 0.5) * voxel_size_;
            ++cluster.size;
            for (int dz = -1; dz <= 1; ++dz)
              for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                  const mapping::GridIndex nb{v.x + dx, v.y + dy, v.z + dz};
                  if (!volume_.contains(nb)) continue;
                  // Clusters stay compact (within max_cluster_extent_m of their seed): the
                  // frontier around an explored region is one connected shell, whose
                  // centroid lies in the explored space and is no place to look at.
                  const int ex = nb.x - x, ey = nb.y - y, ez = nb.z - z;
                  if (ex * ex + ey * ey + ez * ez > extent2) continue;
                  const std::size_t j = volume_.index(nb);
                  if (frontier_label_[j] != kFrontier) continue;
                  frontier_label_[j] = id;
                  if (frontier_queue_.size() < frontier_queue_.capacity())
                    frontier_queue_.push_back(static_cast<std::uint32_t>(j));
                }
          }
          cluster.centroid_W /= static_cast<double>(cluster.size);
          if (cluster.size >= static_cast<std::size_t>(config_.frontier.min_cluster_voxels)) ++large;
          clusters_.push_back(cluster);
        }
    return large;
  }

  const PlanningConfig& config_;
  double voxel_size_;
  const PlanningVolume& volume_;
  PlannerStats& stats_;
  // Scratch: cluster label per flight-volume cell, BFS queue, clusters.
  std::vector<std::uint32_t> frontier_label_;
  std::vector<std::uint32_t> frontier_queue_;
  std::vector<Cluster> clusters_;
  std::vector<Eigen::Vector3d> frontier_done_;  ///< clusters set aside (see nearestView)
  Eigen::Vector3d last_frontier_W_ = Eigen::Vector3d::Constant(1e9);
  Eigen::Vector3d last_frontier_from_W_ = Eigen::Vector3d::Constant(1e9);  ///< where that plan started
  std::size_t frontier_eligible_ = 0;    ///< large clusters not set aside, at the last selection
  std::size_t frontier_free_cells_ = 0;  ///< observed FREE cells of the flight volume, last search
};

}  // namespace

std::unique_ptr<PlannerPolicy> makeFrontierPolicy(const PlanningConfig& config, double voxel_size_m,
                                                  const PlanningVolume& volume, PlannerStats& stats) {
  return std::make_unique<FrontierPolicy>(config, voxel_size_m, volume, stats);
}

}  // namespace snbv::planning
