#pragma once
// Analytic geometry of the scene primitives, shared by the schema checks, the tessellator,
// the voxeliser and the collision monitor. Internal to sim_hil.

#include <Eigen/Geometry>

#include "snbv/sim_hil/scene_config.hpp"

namespace snbv::sim::detail {

inline constexpr double kDegToRad = 0.017453292519943295;

/// R = Rz(yaw)·Ry(pitch)·Rx(roll) from [roll, pitch, yaw] in degrees.
inline Eigen::Matrix3d rotationRpyDeg(const std::array<double, 3>& rpy_deg) {
  return (Eigen::AngleAxisd(rpy_deg[2] * kDegToRad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy_deg[1] * kDegToRad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy_deg[0] * kDegToRad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

inline Eigen::Isometry3d poseOf(const std::array<double, 3>& p_m, const std::array<double, 3>& rpy_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotationRpyDeg(rpy_deg);
  T.translation() = Eigen::Vector3d(p_m[0], p_m[1], p_m[2]);
  return T;
}

/// Half extents of a primitive's box in its own frame (not meaningful for meshes).
inline Eigen::Vector3d localHalfExtents(const PartConfig& p) {
  switch (p.shape) {
    case Shape::kBox: return 0.5 * Eigen::Vector3d(p.size_m[0], p.size_m[1], p.size_m[2]);
    case Shape::kCylinder: return {p.radius_m, p.radius_m, 0.5 * p.length_m};
    case Shape::kSphere: return Eigen::Vector3d::Constant(p.radius_m);
    case Shape::kCapsule: return {p.radius_m, p.radius_m, 0.5 * p.length_m + p.radius_m};
    case Shape::kMesh: return Eigen::Vector3d::Zero();
  }
  return Eigen::Vector3d::Zero();
}

/// World bounds of a primitive posed by T_W_P (conservative: the rotated local box).
inline Eigen::AlignedBox3d primitiveBounds(const PartConfig& p, const Eigen::Isometry3d& T_W_P) {
  const Eigen::Vector3d h = localHalfExtents(p);
  const Eigen::Vector3d e = T_W_P.linear().cwiseAbs() * h;
  return {T_W_P.translation() - e, T_W_P.translation() + e};
}

/// Signed distance from a point in the primitive's frame to its surface (negative inside).
inline double signedDistanceLocal(const PartConfig& p, const Eigen::Vector3d& x) {
  switch (p.shape) {
    case Shape::kBox: {
      const Eigen::Vector3d q = x.cwiseAbs() - localHalfExtents(p);
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case Shape::kCylinder: {
      const double dr = std::hypot(x.x(), x.y()) - p.radius_m;
      const double dz = std::abs(x.z()) - 0.5 * p.length_m;
      return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0)) + std::min(std::max(dr, dz), 0.0);
    }
    case Shape::kSphere: return x.norm() - p.radius_m;
    case Shape::kCapsule: {
      const double h = 0.5 * p.length_m;
      const double z = std::clamp(x.z(), -h, h);
      return (x - Eigen::Vector3d(0.0, 0.0, z)).norm() - p.radius_m;
    }
    case Shape::kMesh: return 1e9;
  }
  return 1e9;
}

}  // namespace snbv::sim::detail
