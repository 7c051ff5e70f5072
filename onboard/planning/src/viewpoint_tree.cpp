#include "snbv/planning/viewpoint_tree.hpp"

#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace snbv::planning {

namespace ob = ompl::base;

namespace {

/// Uniform viewpoints in the flight volume × SO(2), from a locally seeded RNG so that the
/// same seed gives the same tree whatever else in the process uses OMPL.
class ViewpointSampler final : public ob::StateSampler {
 public:
  ViewpointSampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::StateSampler(space) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* state) override {
    auto* compound = state->as<ob::CompoundState>();
    const auto* cspace = space_->as<ob::CompoundStateSpace>();
    const auto& bounds = cspace->getSubspace(0)->as<ob::RealVectorStateSpace>()->getBounds();
    auto* pos = compound->as<ob::RealVectorStateSpace::StateType>(0);
    for (unsigned i = 0; i < 3; ++i) pos->values[i] = rng_.uniformReal(bounds.low[i], bounds.high[i]);
    compound->as<ob::SO2StateSpace::StateType>(1)->value =
        rng_.uniformReal(-std::numbers::pi, std::numbers::pi);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    sampleUniform(state);
    space_->interpolate(near, state, std::min(1.0, distance / std::max(1e-9, space_->distance(near, state))),
                        state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    sampleUniformNear(state, mean, std_dev);
  }
};

}  // namespace

struct ViewpointTree::Impl {
  RrtConfig config;
  std::shared_ptr<ob::CompoundStateSpace> space;
  std::unique_ptr<ViewpointSampler> sampler;
  ob::State* sample_state = nullptr;
  std::vector<TreeNode> nodes;  // capacity max_nodes + 1 (one scratch slot for queries)
  std::vector<std::uint32_t> first_child;
  std::vector<std::uint32_t> next_sibling;
  std::vector<std::uint32_t> near;   // scratch: RRT* neighbourhood
  std::vector<std::uint32_t> stack;  // scratch: cost propagation
  ompl::NearestNeighborsGNATNoThreadSafety<std::uint32_t> nn;

  ~Impl() {
    if (sample_state != nullptr) space->freeState(sample_state);
  }

  double distance(std::uint32_t a, std::uint32_t b) const {
    return (nodes[a].viewpoint.p_W - nodes[b].viewpoint.p_W).norm();
  }

  void link(std::uint32_t child, std::uint32_t parent) {
    nodes[child].parent = parent;
    next_sibling[child] = first_child[parent];
    first_child[parent] = child;
  }

  void unlink(std::uint32_t child) {
    const std::uint32_t parent = nodes[child].parent;
    std::uint32_t* slot = &first_child[parent];
    while (*slot != child) slot = &next_sibling[*slot];
    *slot = next_sibling[child];
    next_sibling[child] = kNoParent;
  }

  std::uint32_t add(const Viewpoint& vp, std::uint32_t parent, bool searchable = true) {
    const auto id = static_cast<std::uint32_t>(nodes.size());
    TreeNode n;
    n.viewpoint = vp;
    first_child.push_back(kNoParent);
    next_sibling.push_back(kNoParent);
    if (parent != kNoParent) {
      n.edge_m = (vp.p_W - nodes[parent].viewpoint.p_W).norm();
      n.cost_m = nodes[parent].cost_m + n.edge_m;
      n.depth = nodes[parent].depth + 1;
    }
    nodes.push_back(n);
    if (parent != kNoParent) link(id, parent);
    if (searchable) nn.add(id);
    return id;
  }

  /// After `root`'s cost changed, recomputes cost and depth of its whole subtree.
  void propagate(std::uint32_t root) {
    stack.clear();
    stack.push_back(root);
    while (!stack.empty()) {
      const std::uint32_t p = stack.back();
      stack.pop_back();
      for (std::uint32_t c = first_child[p]; c != kNoParent; c = next_sibling[c]) {
        nodes[c].cost_m = nodes[p].cost_m + nodes[c].edge_m;
        nodes[c].depth = nodes[p].depth + 1;
        stack.push_back(c);
      }
    }
  }
};

ViewpointTree::ViewpointTree(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ViewpointTree::~ViewpointTree() = default;

Result<std::unique_ptr<ViewpointTree>> ViewpointTree::create(const RrtConfig& config,
                                                             const BoundsConfig& bounds) {
  if (config.max_nodes < 2 || config.max_edge_m <= 0.0 || config.rewire_radius_m <= 0.0) {
    return Err{Status(StatusCode::kInvalidArgument, "tree needs max_nodes >= 2 and positive radii")};
  }
  for (std::size_t i = 0; i < 3; ++i) {
    if (!(bounds.max_m[i] > bounds.min_m[i])) {
      return Err{Status(StatusCode::kInvalidArgument, "empty flight volume")};
    }
  }
  try {
    auto impl = std::make_unique<Impl>();
    impl->config = config;
    impl->space = std::make_shared<ob::CompoundStateSpace>();
    auto position = std::make_shared<ob::RealVectorStateSpace>(3);
    ob::RealVectorBounds b(3);
    for (unsigned i = 0; i < 3; ++i) {
      b.setLow(i, bounds.min_m[i]);
      b.setHigh(i, bounds.max_m[i]);
    }
    position->setBounds(b);
    impl->space->addSubspace(position, 1.0);
    impl->space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 0.1);
    impl->space->lock();
    impl->sampler =
        std::make_unique<ViewpointSampler>(impl->space.get(), static_cast<std::uint_fast32_t>(config.seed));
    impl->sample_state = impl->space->allocState();
    const auto capacity = static_cast<std::size_t>(config.max_nodes) + 1;
    impl->nodes.reserve(capacity);
    impl->first_child.reserve(capacity);
    impl->next_sibling.reserve(capacity);
    impl->near.reserve(capacity);
    impl->stack.reserve(capacity);
    Impl* raw = impl.get();
    impl->nn.setDistanceFunction(
        [raw](const std::uint32_t& x, const std::uint32_t& y) { return raw->distance(x, y); });
    return std::unique_ptr<ViewpointTree>(new ViewpointTree(std::move(impl)));
  } catch (const std::exception&) {
    return Err{Status(StatusCode::kInternal, "OMPL state space set-up failed")};
  }
}

std::span<const TreeNode> ViewpointTree::nodes() const noexcept {
  return impl_->nodes;
}

void ViewpointTree::setYaw(std::uint32_t node, double yaw_rad) noexcept {
  if (node < impl_->nodes.size()) impl_->nodes[node].viewpoint.yaw_rad = yaw_rad;
}

std::size_t ViewpointTree::branch(std::uint32_t node, std::span<std::uint32_t> out) const noexcept {
  const auto& nodes = impl_->nodes;
  if (node >= nodes.size()) return 0;
  const std::size_t len = nodes[node].depth + 1;
  if (len > out.size()) return 0;
  std::uint32_t n = node;
  for (std::size_t i = len; i-- > 0;) {
    out[i] = n;
    n = nodes[n].parent;
  }
  return len;
}

Status ViewpointTree::grow(const Viewpoint& root, std::span<const Viewpoint> seed_branch,
                           const FreeSpace& free_space, Deadline deadline) noexcept {
  Impl& m = *impl_;
  stats_ = TreeStats{};
  try {
    m.nodes.clear();
    m.first_child.clear();
    m.next_sibling.clear();
    m.nn.clear();
    m.add(root, kNoParent);
    if (!free_space.point_free(root.p_W)) {
      return {StatusCode::kUnavailable, "current pose is not in observed free space"};
    }
    const auto max_nodes = static_cast<std::size_t>(m.config.max_nodes);

    // Turning in place: the current position with evenly spaced other yaws, so a vehicle
    // with little observed free space around it can still look around.
    const int turns = m.config.turn_candidates;
    for (int k = 1; k <= turns && m.nodes.size() < max_nodes; ++k) {
      const double yaw = wrapAngle(root.yaw_rad + 2.0 * std::numbers::pi * k / (turns + 1));
      // Leaves only: kept out of the nearest-neighbour structure, where they would tie
      // with the root at distance zero and make the tree depend on tie-breaking.
      (void)m.add({root.p_W, yaw}, 0, false);
    }

    // Receding horizon: the rest of the previous best branch, as long as it stays free.
    std::uint32_t last = 0;  // the chain starts at the root
    for (const Viewpoint& vp : seed_branch) {
      if (m.nodes.size() >= max_nodes) break;
      if (!free_space.point_free(vp.p_W) || !free_space.segment_free(m.nodes[last].viewpoint.p_W, vp.p_W))
        break;
      last = m.add(vp, last);
      ++stats_.seeded;
    }

    const double max_edge = m.config.max_edge_m;
    const double radius = m.config.rewire_radius_m;
    while (m.nodes.size() < max_nodes) {
      if (deadline.expired()) {
        stats_.deadline_hit = true;
        break;
      }
      m.sampler->sampleUniform(m.sample_state);
      ++stats_.samples;
      const auto* cs = m.sample_state->as<ob::CompoundState>();
      const double* v = cs->as<ob::RealVectorStateSpace::StateType>(0)->values;
      Viewpoint candidate{{v[0], v[1], v[2]}, cs->as<ob::SO2StateSpace::StateType>(1)->value};

      // Query through a scratch slot at the end of the node array (not yet a node).
      const auto scratch = static_cast<std::uint32_t>(m.nodes.size());
      m.nodes.push_back(TreeNode{candidate});
      const std::uint32_t nearest = m.nn.nearest(scratch);
      const Eigen::Vector3d from = m.nodes[nearest].viewpoint.p_W;
      const double dist = (candidate.p_W - from).norm();
      if (dist > max_edge) candidate.p_W = from + (candidate.p_W - from) * (max_edge / dist);
      m.nodes[scratch].viewpoint = candidate;

      if (!free_space.point_free(candidate.p_W)) {
        m.nodes.pop_back();
        ++stats_.rejected;
        continue;
      }
      std::uint32_t parent = kNoParent;
      double best_cost = 0.0;
      m.near.clear();
      if (m.config.rewire) {
        m.nn.nearestR(scratch, radius, m.near);
        for (const std::uint32_t n : m.near) {
          const double c = m.nodes[n].cost_m + m.distance(n, scratch);
          if ((parent == kNoParent || c < best_cost) &&
              free_space.segment_free(m.nodes[n].viewpoint.p_W, candidate.p_W)) {
            parent = n;
            best_cost = c;
          }
        }
      } else if (free_space.segment_free(from, candidate.p_W)) {
        parent = nearest;
      }
      m.nodes.pop_back();
      if (parent == kNoParent) {
        ++stats_.rejected;
        continue;
      }
      const std::uint32_t id = m.add(candidate, parent);

      // RRT* rewiring: neighbours reached more cheaply through the new node take it as parent.
      for (const std::uint32_t n : m.near) {
        if (n == parent || n == 0) continue;
        const double c = m.nodes[id].cost_m + m.distance(id, n);
        if (c + 1e-12 < m.nodes[n].cost_m &&
            free_space.segment_free(candidate.p_W, m.nodes[n].viewpoint.p_W)) {
          m.unlink(n);
          m.link(n, id);
          m.nodes[n].edge_m = m.distance(id, n);
          m.nodes[n].cost_m = c;
          m.nodes[n].depth = m.nodes[id].depth + 1;
          m.propagate(n);
          ++stats_.rewires;
        }
      }
    }
  } catch (const std::exception&) {
    return {StatusCode::kInternal, "tree growth failed inside OMPL"};
  }
  return Status::ok();
}

}  // namespace snbv::planning
