#pragma once
/// Surface mesh of the occupancy layer (marching cubes on d_i = 0) with per-vertex class
/// colours from the labelled layer, and PLY export — the picture a person looks at.
/// Not a hot path: extraction allocates (the output vectors) and runs on the caller's
/// thread while nothing integrates.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "snbv/common/status.hpp"
#include "snbv/mapping/map.hpp"

namespace snbv::mapping {

struct Mesh {
  std::vector<Eigen::Vector3f> vertices_W;           ///< 3 per triangle (a triangle soup), m
  std::vector<ClassId> vertex_class;                 ///< c_i of the voxel nearest each vertex
  std::vector<std::array<std::uint8_t, 3>> colours;  ///< RGB of that class (classColour)
  [[nodiscard]] std::size_t triangleCount() const noexcept { return vertices_W.size() / 3; }
  /// Empties the mesh, keeping the vectors' capacity (a reused mesh stops allocating).
  void clear() noexcept;
};

/// Fixed colour of a class for visualisation: background grey, others spread in hue.
[[nodiscard]] std::array<std::uint8_t, 3> classColour(ClassId id) noexcept;

/// Marching cubes over every cube of 8 observed voxel centres (weight ≥ w_min) whose
/// distances change sign. O(allocated voxels). Returns the triangles, W frame.
[[nodiscard]] Mesh extractMesh(const SemanticTsdfMap& map);

/// The triangles of the cubes whose lowest corner lies in block `slot` (allocated),
/// appended to `mesh`: extractMesh() is this over every block, so a caller can build the
/// same mesh a few blocks at a time. O(n³) voxel look-ups; allocates only when `mesh`
/// outgrows its capacity.
void appendBlockMesh(const SemanticTsdfMap& map, std::uint32_t slot, Mesh& mesh);

/// Writes `mesh` as binary little-endian PLY (vertex x,y,z float + red,green,blue uchar;
/// faces of 3 indices). kIoError if the file cannot be written.
[[nodiscard]] Status writePly(const Mesh& mesh, const char* path) noexcept;

}  // namespace snbv::mapping
