#pragma once
/// Map snapshot: every allocated block of both layers in one binary file, versioned and
/// checksummed, written atomically (temp file in the same directory, fsync, rename, fsync
/// of the directory), so that a crash leaves either the old or the new snapshot.
///
/// Format (little-endian), version 1:
///   header  : "SNBVMAP\0", u32 version, u32 header bytes (64), f64 voxel_size_m,
///             u32 block_voxels, u32 sizeof(TsdfVoxel), u32 sizeof(LabelVoxel), u32 0,
///             u64 block count, f64 truncation_m, u64 0
///   blocks  : i32 x, y, z, u32 0, u64 classes[2], TsdfVoxel[n³], LabelVoxel[n³]
///   trailer : u64 FNV-1a 64 of every byte before it
/// Not a hot path; no heap allocation (a fixed stack buffer), O(blocks).

#include "snbv/common/status.hpp"
#include "snbv/mapping/map.hpp"

namespace snbv::mapping {

inline constexpr std::uint32_t kSnapshotVersion = 1;

/// Writes `map` to `path` atomically. kIoError (with the old file untouched) on failure.
[[nodiscard]] Status saveSnapshot(const SemanticTsdfMap& map, const char* path) noexcept;

/// Replaces the contents of `map` with the snapshot at `path`. The whole file is checked
/// first (size, magic, version, geometry equal to `map`'s config, block count within the
/// pool, checksum); on any failure `map` is left untouched and the status says why:
/// kNotFound / kIoError (cannot read), kCorrupt (truncated, bad magic or checksum, or a
/// block whose contents mean nothing: a NaN/inf TSDF value or weight, a negative weight,
/// a distance outside the truncation band, a label or class-mask bit of no known class),
/// kInvalidArgument (other version, another voxel size / block size / truncation distance),
/// kResourceExhausted (more blocks than the pool holds). Only a file that passes all
/// these checks yet holds a duplicate block (a writer bug) leaves `map` cleared (kCorrupt).
[[nodiscard]] Status loadSnapshot(const char* path, SemanticTsdfMap& map) noexcept;

}  // namespace snbv::mapping
