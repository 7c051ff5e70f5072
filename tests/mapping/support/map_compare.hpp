#pragma once
// Test support: voxel-by-voxel comparison of two maps over the union of their blocks.

#include <cstdint>

#include "snbv/mapping/map.hpp"

namespace snbv::mapping::testing {

struct MapComparison {
  std::uint64_t known_both = 0;       ///< observed (not UNKNOWN) in both maps
  std::uint64_t state_agree = 0;      ///< of those, same state
  std::uint64_t distance_within = 0;  ///< of those, |d_a − d_b| ≤ one voxel
  std::uint64_t only_a = 0;           ///< observed in a only
  std::uint64_t only_b = 0;
  float max_distance_error_m = 0.0f;
  std::uint64_t confusion[3][3] = {};  ///< [state in a][state in b], over voxels known in either
  std::uint64_t front_both = 0;        ///< observed in both, and a's distance ≥ 0 (in front of the surface)
  std::uint64_t front_agree = 0;       ///< of those, same state
  std::uint64_t labelled_both = 0;     ///< both have label observations
  std::uint64_t label_agree = 0;       ///< same instance
  [[nodiscard]] double stateAgreement() const {
    return known_both ? double(state_agree) / double(known_both) : 1.0;
  }
  [[nodiscard]] double distanceAgreement() const {
    return known_both ? double(distance_within) / double(known_both) : 1.0;
  }
  [[nodiscard]] double unionAgreement() const {
    const double u = double(known_both + only_a + only_b);
    return u > 0 ? double(state_agree) / u : 1.0;
  }
  [[nodiscard]] double frontAgreement() const {
    return front_both ? double(front_agree) / double(front_both) : 1.0;
  }
  [[nodiscard]] double labelAgreement() const {
    return labelled_both ? double(label_agree) / double(labelled_both) : 1.0;
  }
};

MapComparison compareMaps(const SemanticTsdfMap& a, const SemanticTsdfMap& b);

}  // namespace snbv::mapping::testing
