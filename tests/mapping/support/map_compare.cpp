#include "map_compare.hpp"

#include <cmath>

namespace snbv::mapping::testing {

namespace {
void visit(const SemanticTsdfMap& a, const SemanticTsdfMap& b, bool a_is_first, MapComparison& c) {
  const int n = a.blockVoxels();
  const TsdfVoxel unknown{};
  const LabelVoxel unlabelled{};
  a.forEachBlock([&](std::uint32_t slot) {
    const GridIndex bi = a.header(slot).index;
    const std::uint32_t other = b.findBlock(bi);
    if (!a_is_first && other != kNoSlot) return;  // counted in the first pass
    const TsdfVoxel* ta = a.tsdfBlock(slot);
    const LabelVoxel* la = a.labelBlock(slot);
    for (int i = 0; i < n * n * n; ++i) {
      const TsdfVoxel& va = ta[i];
      const TsdfVoxel& vb = other != kNoSlot ? b.tsdfBlock(other)[i] : unknown;
      const LabelVoxel& lb = other != kNoSlot ? b.labelBlock(other)[i] : unlabelled;
      const VoxelState sa = a.stateOf(va), sb = b.stateOf(vb);
      const bool ka = sa != VoxelState::kUnknown, kb = sb != VoxelState::kUnknown;
      if (ka || kb) {
        if (a_is_first)
          ++c.confusion[int(sa)][int(sb)];
        else
          ++c.confusion[int(sb)][int(sa)];
      }
      if (ka && kb) {
        ++c.known_both;
        c.state_agree += sa == sb;
        const float d_first = a_is_first ? va.distance_m : vb.distance_m;
        if (d_first >= 0.0f) {
          ++c.front_both;
          c.front_agree += sa == sb;
        }
        const float e = std::abs(va.distance_m - vb.distance_m);
        c.distance_within += e <= a.voxelSize();
        if (e > c.max_distance_error_m) c.max_distance_error_m = e;
        if (la[i].observations > 0 && lb.observations > 0) {
          ++c.labelled_both;
          c.label_agree += la[i].instance == lb.instance;
        }
      } else if (ka) {
        (a_is_first ? c.only_a : c.only_b) += 1;
      } else if (kb) {
        (a_is_first ? c.only_b : c.only_a) += 1;
      }
    }
  });
}
}  // namespace

MapComparison compareMaps(const SemanticTsdfMap& a, const SemanticTsdfMap& b) {
  MapComparison c;
  visit(a, b, true, c);
  visit(b, a, false, c);
  return c;
}

}  // namespace snbv::mapping::testing
