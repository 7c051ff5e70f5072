#pragma once
/// What the mission plots need from the scene (privileged, SIL only: plots, never the
/// onboard side): the room, each object's top-down footprint and the targets' ground truth,
/// as one JSON object (DIR/scene.json of a mission; tools/plot_mission.py reads it).

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "snbv/perception/config.hpp"
#include "snbv/sim_hil/scene.hpp"

namespace snbv::sim {

/// Convex hull (counter-clockwise, no repeated first point) of points in the plane.
/// Andrew's monotone chain, O(n log n); fewer than 3 distinct points give them back as they are.
[[nodiscard]] std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);

/// Top-down footprint of one primitive in W (x, y) [m]: the hull of its outline projected
/// on the floor (exact for boxes, 24-gon for round shapes). Mesh parts have no primitive:
/// sceneJson takes the hull of their triangles.
[[nodiscard]] std::vector<Eigen::Vector2d> footprint(const ScenePrimitive& prim);

/// The scene as JSON:
///   {"name", "room": {"min": [x,y,z], "max": [x,y,z]}, "start": {"p": [x,y,z], "yaw_rad"},
///    "camera": {"rgb_hfov_deg", "rgb_vfov_deg", "depth_hfov_deg", "depth_vfov_deg", "max_range_m"},
///    "objects": [{"name", "class", "instance", "shell", "z_min", "z_max",
///                 "parts": [{"z": [z_min, z_max], "xy": [[x,y], ...]}, ...]}],
///    "targets": [{"class", "instance", "object", "p": [x,y,z], "roi_min": [...], "roi_max": [...]}]}
/// `shell` marks the room's walls (floor and ceiling are left out). `targets`: the mission's
/// targets in order. Units m, rad, deg as named. Start-up/teardown only (allocates).
[[nodiscard]] std::string sceneJson(const Scene& scene, std::span<const TargetTruth> targets,
                                    const CameraConfig& camera);

}  // namespace snbv::sim
