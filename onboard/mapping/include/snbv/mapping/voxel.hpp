#pragma once
/// Voxels of the two layers (paper §3.3) and the one function that decides a voxel's
/// state. Plain data, no allocation.
///
/// m_o (occupancy TSDF layer): distance d_i (m, signed, + in front of the surface, clamped
/// to ±τ) and weight w_i (voxblox weighting). m_l (labelled layer): instance label l_i,
/// semantic class c_i, and the counts behind the label confidence l_ci = count / observations.

#include <cstdint>

#include "snbv/msgs/coco.hpp"

namespace snbv::mapping {

struct TsdfVoxel {
  float distance_m = 0.0f;  ///< d_i: signed distance to the surface along the viewing ray, m
  float weight = 0.0f;      ///< w_i: sum of the voxblox weights of the updates (1/z², drop-off)
};

/// Instance label reserved for "no instance" (background); the same value as
/// msgs' kNoInstance, which perception writes for RGB pixels without an instance.
inline constexpr std::uint16_t kUnlabelled = 0;

struct LabelVoxel {
  std::uint16_t instance = kUnlabelled;  ///< l_i: global instance id (0 = background / none)
  ClassId class_id = kBackgroundClass;   ///< c_i: semantic class of l_i
  std::uint8_t reserved = 0;
  std::uint16_t label_count = 0;   ///< net votes for l_i (voxblox++: +1 agree, −1 disagree)
  std::uint16_t observations = 0;  ///< label observations of this voxel (RGB-seen updates)

  /// l_ci = label_count / observations, in [0, 1]; 0 for a voxel never labelled.
  [[nodiscard]] float confidence() const noexcept {
    return observations == 0 ? 0.0f : static_cast<float>(label_count) / static_cast<float>(observations);
  }
};

enum class VoxelState : std::uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

/// The two numbers the state depends on (from MappingConfig: min_weight, and
/// occupied_band_voxels × voxel_size_m).
struct StateThresholds {
  float min_weight = 1e-4f;         ///< w_min
  float occupied_band_m = 0.1f;     ///< |d| below this is OCCUPIED
  bool behind_is_occupied = false;  ///< also d ≤ −band is OCCUPIED (MappingConfig::occupied_behind_surface)
};

/// THE state rule, used by every query, the planner's gains and the metrics:
/// w < w_min → UNKNOWN; |d| < band → OCCUPIED (with behind_is_occupied: d < band →
/// OCCUPIED, i.e. the observed layer behind the surface too); otherwise FREE. O(1).
[[nodiscard]] inline constexpr VoxelState voxelState(const TsdfVoxel& v, const StateThresholds& t) noexcept {
  if (!(v.weight >= t.min_weight)) return VoxelState::kUnknown;
  if (t.behind_is_occupied)
    return v.distance_m < t.occupied_band_m ? VoxelState::kOccupied : VoxelState::kFree;
  const float d = v.distance_m < 0.0f ? -v.distance_m : v.distance_m;
  return d < t.occupied_band_m ? VoxelState::kOccupied : VoxelState::kFree;
}

[[nodiscard]] const char* toString(VoxelState s) noexcept;

}  // namespace snbv::mapping
