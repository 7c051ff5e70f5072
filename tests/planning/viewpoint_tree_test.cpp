#include "snbv/planning/viewpoint_tree.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace snbv::planning;

namespace {

snbv::RrtConfig treeConfig(std::int64_t nodes, bool rewire, std::int64_t seed = 1) {
  snbv::RrtConfig c;
  c.max_nodes = nodes;
  c.max_edge_m = 1.0;
  c.rewire_radius_m = 1.5;
  c.rewire = rewire;
  c.seed = seed;
  c.turn_candidates = 0;
  return c;
}

snbv::BoundsConfig box() {
  snbv::BoundsConfig b;
  b.min_m = {-5.0, -5.0, 0.5};
  b.max_m = {5.0, 5.0, 2.5};
  return b;
}

// A wall at x ∈ [1, 1.5] with a door at |y| < 0.8, everything else free.
bool inWall(const Eigen::Vector3d& p) {
  return p.x() > 1.0 && p.x() < 1.5 && std::fabs(p.y()) > 0.8;
}

FreeSpace wallWorld() {
  FreeSpace fs;
  fs.point_free = [](const Eigen::Vector3d& p) { return !inWall(p); };
  fs.segment_free = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const int steps = static_cast<int>(std::ceil((b - a).norm() / 0.02)) + 1;
    for (int i = 0; i <= steps; ++i) {
      if (inWall(a + (b - a) * (static_cast<double>(i) / steps))) return false;
    }
    return true;
  };
  return fs;
}

const Viewpoint kRoot{{0.0, 0.0, 1.0}, 0.0};

}  // namespace

TEST(ViewpointTree, GrowsAValidTreeInFreeSpace) {
  auto tree = ViewpointTree::create(treeConfig(300, true), box());
  ASSERT_TRUE(tree);
  ASSERT_TRUE((*tree)->grow(kRoot, {}, wallWorld(), snbv::Deadline::never()).isOk());
  const auto nodes = (*tree)->nodes();
  ASSERT_EQ(nodes.size(), 300u);
  EXPECT_EQ(nodes[0].parent, kNoParent);
  EXPECT_GT((*tree)->stats().rewires, 0u);
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    const TreeNode& n = nodes[i];
    ASSERT_NE(n.parent, kNoParent);
    const TreeNode& p = nodes[n.parent];
    EXPECT_FALSE(inWall(n.viewpoint.p_W));
    EXPECT_LE(n.edge_m, 1.5 + 1e-9);  // steering ≤ max_edge_m, rewired edges ≤ rewire_radius_m
    EXPECT_NEAR(n.edge_m, (n.viewpoint.p_W - p.viewpoint.p_W).norm(), 1e-9);
    EXPECT_NEAR(n.cost_m, p.cost_m + n.edge_m, 1e-9);  // costs stay consistent after rewiring
    EXPECT_EQ(n.depth, p.depth + 1);
    EXPECT_TRUE(wallWorld().segment_free(p.viewpoint.p_W, n.viewpoint.p_W));
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(n.viewpoint.p_W[a], box().min_m[static_cast<std::size_t>(a)]);
      EXPECT_LE(n.viewpoint.p_W[a], box().max_m[static_cast<std::size_t>(a)]);
    }
  }
  // Nodes behind the wall exist (through the door).
  bool behind = false;
  for (const auto& n : nodes) behind = behind || n.viewpoint.p_W.x() > 2.0;
  EXPECT_TRUE(behind);
}

TEST(ViewpointTree, BranchRunsFromTheRoot) {
  auto tree = ViewpointTree::create(treeConfig(100, true), box());
  ASSERT_TRUE(tree);
  ASSERT_TRUE((*tree)->grow(kRoot, {}, wallWorld(), snbv::Deadline::never()).isOk());
  std::vector<std::uint32_t> path(100);
  const std::uint32_t leaf = 99;
  const std::size_t len = (*tree)->branch(leaf, path);
  ASSERT_GT(len, 1u);
  EXPECT_EQ(path[0], 0u);
  EXPECT_EQ(path[len - 1], leaf);
  for (std::size_t i = 1; i < len; ++i) EXPECT_EQ((*tree)->nodes()[path[i]].parent, path[i - 1]);
}

TEST(ViewpointTree, SameSeedSameTreeOtherSeedOtherTree) {
  auto a = ViewpointTree::create(treeConfig(80, true, 5), box());
  auto b = ViewpointTree::create(treeConfig(80, true, 5), box());
  auto c = ViewpointTree::create(treeConfig(80, true, 6), box());
  ASSERT_TRUE(a && b && c);
  for (auto* t : {&a, &b, &c})
    ASSERT_TRUE((**t)->grow(kRoot, {}, wallWorld(), snbv::Deadline::never()).isOk());
  bool all_same = true;
  bool any_diff = false;
  for (std::size_t i = 0; i < 80; ++i) {
    all_same = all_same && (*a)->nodes()[i].viewpoint.p_W == (*b)->nodes()[i].viewpoint.p_W &&
               (*a)->nodes()[i].parent == (*b)->nodes()[i].parent;
    any_diff = any_diff || (*a)->nodes()[i].viewpoint.p_W != (*c)->nodes()[i].viewpoint.p_W;
  }
  EXPECT_TRUE(all_same);
  EXPECT_TRUE(any_diff);
}

TEST(ViewpointTree, PlainRrtDoesNotRewire) {
  auto tree = ViewpointTree::create(treeConfig(150, false), box());
  ASSERT_TRUE(tree);
  ASSERT_TRUE((*tree)->grow(kRoot, {}, wallWorld(), snbv::Deadline::never()).isOk());
  EXPECT_EQ((*tree)->stats().rewires, 0u);
  EXPECT_EQ((*tree)->nodes().size(), 150u);
}

TEST(ViewpointTree, RrtStarPathsAreShorterThanRrt) {
  auto star = ViewpointTree::create(treeConfig(400, true, 3), box());
  auto plain = ViewpointTree::create(treeConfig(400, false, 3), box());
  ASSERT_TRUE(star && plain);
  ASSERT_TRUE((*star)->grow(kRoot, {}, wallWorld(), snbv::Deadline::never()).isOk());
  ASSERT_TRUE((*plain)->grow(kRoot, {}, wallWorld(), snbv::Deadline::never()).isOk());
  // Mean detour (path cost over straight-line distance) is smaller with rewiring.
  const auto detour = [](std::span<const TreeNode> nodes) {
    double sum = 0.0;
    for (std::size_t i = 1; i < nodes.size(); ++i) {
      sum += nodes[i].cost_m / std::max(1e-9, (nodes[i].viewpoint.p_W - nodes[0].viewpoint.p_W).norm());
    }
    return sum / static_cast<double>(nodes.size() - 1);
  };
  EXPECT_LT(detour((*star)->nodes()), detour((*plain)->nodes()));
}

TEST(ViewpointTree, SeedBranchComesFirstAndStopsWhereBlocked) {
  auto tree = ViewpointTree::create(treeConfig(50, true), box());
  ASSERT_TRUE(tree);
  const std::vector<Viewpoint> seed{{{0.5, 0.0, 1.0}, 0.3}, {{0.9, 0.0, 1.0}, 0.6}, {{1.2, 2.0, 1.0}, 0.9}};
  ASSERT_TRUE((*tree)->grow(kRoot, seed, wallWorld(), snbv::Deadline::never()).isOk());
  const auto nodes = (*tree)->nodes();
  EXPECT_EQ((*tree)->stats().seeded, 2u);  // the third is inside the wall
  EXPECT_EQ(nodes[1].viewpoint.p_W, seed[0].p_W);
  EXPECT_EQ(nodes[1].parent, 0u);
  EXPECT_EQ(nodes[2].viewpoint.p_W, seed[1].p_W);
  EXPECT_DOUBLE_EQ(nodes[2].viewpoint.yaw_rad, 0.6);
}

TEST(ViewpointTree, ExpiredDeadlineReturnsBestSoFar) {
  snbv::ManualClock clock;
  auto tree = ViewpointTree::create(treeConfig(300, true), box());
  ASSERT_TRUE(tree);
  const auto deadline = snbv::Deadline(clock, clock.now());  // already expired
  ASSERT_TRUE((*tree)->grow(kRoot, {}, wallWorld(), deadline).isOk());
  EXPECT_TRUE((*tree)->stats().deadline_hit);
  EXPECT_EQ((*tree)->nodes().size(), 1u);  // just the root: still a valid answer (hold)
}

TEST(ViewpointTree, RootNotFreeIsReported) {
  auto tree = ViewpointTree::create(treeConfig(50, true), box());
  ASSERT_TRUE(tree);
  const Viewpoint in_wall{{1.2, 3.0, 1.0}, 0.0};
  EXPECT_EQ((*tree)->grow(in_wall, {}, wallWorld(), snbv::Deadline::never()).code(),
            snbv::StatusCode::kUnavailable);
}

TEST(ViewpointTree, TurnCandidatesAtTheRoot) {
  auto cfg = treeConfig(50, true);
  cfg.turn_candidates = 3;
  auto tree = ViewpointTree::create(cfg, box());
  ASSERT_TRUE(tree);
  ASSERT_TRUE((*tree)->grow(kRoot, {}, wallWorld(), snbv::Deadline::never()).isOk());
  const auto nodes = (*tree)->nodes();
  for (std::size_t k = 1; k <= 3; ++k) {
    EXPECT_EQ(nodes[k].viewpoint.p_W, kRoot.p_W);
    EXPECT_EQ(nodes[k].parent, 0u);
    EXPECT_NEAR(std::fabs(wrapAngle(nodes[k].viewpoint.yaw_rad - kRoot.yaw_rad)),
                k == 2 ? 3.14159265 : 1.5707963, 1e-6);
  }
}

TEST(ViewpointTree, RejectsBadConfig) {
  auto bad = box();
  bad.max_m[2] = bad.min_m[2];
  EXPECT_FALSE(ViewpointTree::create(treeConfig(50, true), bad));
  EXPECT_FALSE(ViewpointTree::create(treeConfig(1, true), box()));
}
