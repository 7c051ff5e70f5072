// The rules across modules that make a valid configuration one that runs (budget.hpp).
#include "snbv/service/budget.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "snbv/mapping/map.hpp"
#include "snbv/planning/nbv_planner.hpp"

namespace snbv {

namespace {

constexpr double kMiB = 1024.0 * 1024.0;

std::string mib(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f MiB", bytes / kMiB);
  return buf;
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g s", s);
  return buf;
}

std::string hertz(double hz) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g Hz", hz);
  return buf;
}

/// What the memory message says, whichever key it names.
std::string memoryProblem(const OnboardServiceConfig& c, const MemoryBudget& b) {
  return "needs " + mib(b.total_bytes) + " (map pool " + mib(b.map_pool_bytes) +
         " from mapping.pool_blocks " + std::to_string(c.mapping.pool_blocks) + ", planning grids " +
         mib(b.planning_grid_bytes) + " from planning.bounds, frames " + mib(b.frame_bytes) +
         " from the camera's depth size, mesh copy " + mib(b.mesh_bytes) + ", " + mib(kUnsizedHeadroomBytes) +
         " not sized by config), above service.memory_max_mib " + std::to_string(c.service.memory_max_mib) +
         " MiB";
}

enum class Part { kMap, kPlanning, kFrames, kMesh };

/// The check for one part: fails when the total is above the ceiling and this part is
/// the largest (so that the message names the key most worth changing).
std::string memoryCheck(const OnboardServiceConfig& c, Part part) {
  const MemoryBudget b = memoryBudget(c);
  if (b.total_bytes <= b.ceiling_bytes) return {};
  const std::array<double, 4> parts{b.map_pool_bytes, b.planning_grid_bytes, b.frame_bytes, b.mesh_bytes};
  const auto largest = static_cast<std::size_t>(std::max_element(parts.begin(), parts.end()) - parts.begin());
  return largest == static_cast<std::size_t>(part) ? memoryProblem(c, b) : std::string();
}

/// The interval of the setpoint stream: the control thread's period when it has one.
double controlInterval(const OnboardServiceConfig& c) {
  const double period = c.service.threads.control.period_s;
  return period > 0.0 ? period : 1.0 / c.link.setpoint_rate_hz;
}

std::string controlRateCheck(const OnboardServiceConfig& c) {
  const double period = c.service.threads.control.period_s;
  const double setpoint_s = 1.0 / c.link.setpoint_rate_hz;
  if (period > setpoint_s * (1.0 + 1e-9)) {
    return "the control period " + seconds(period) + " is longer than the setpoint period " +
           seconds(setpoint_s) + " (link.setpoint_rate_hz " + hertz(c.link.setpoint_rate_hz) +
           "): setpoints would come late";
  }
  if (controlInterval(c) >= kAutopilotVelocityTimeout_s) {
    return "setpoints every " + seconds(controlInterval(c)) +
           ": the autopilot drops velocity targets after " + seconds(kAutopilotVelocityTimeout_s);
  }
  return {};
}

std::string autopilotTimeoutCheck(const OnboardServiceConfig& c) {
  // The link is serviced once per control cycle: a stream timeout shorter than two
  // cycles would call the link lost between two reads of a healthy stream.
  const double interval = controlInterval(c);
  if (c.link.autopilot_timeout_s < 2.0 * interval) {
    return "the autopilot stream timeout " + seconds(c.link.autopilot_timeout_s) +
           " is shorter than two control cycles (" + seconds(2.0 * interval) + ")";
  }
  return {};
}

std::string frameSizeCheck(const OnboardServiceConfig& c) {
  const CameraConfig& k = c.perception.camera;
  if (k.depth_width_px > c.mapping.max_image_width_px || k.depth_height_px > c.mapping.max_image_height_px) {
    return std::to_string(k.depth_width_px) + "x" + std::to_string(k.depth_height_px) +
           " depth frames exceed mapping.max_image_width_px x max_image_height_px (" +
           std::to_string(c.mapping.max_image_width_px) + "x" +
           std::to_string(c.mapping.max_image_height_px) + "): the map would refuse every frame";
  }
  return {};
}

bool writableDir(const std::string& dir, std::string& why) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) {
    why = std::string("cannot be examined (") + std::strerror(errno) + ")";
    return false;
  }
  if (!S_ISDIR(st.st_mode)) {
    why = "is not a directory";
    return false;
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    why = std::string("is not writable (") + std::strerror(errno) + ")";
    return false;
  }
  return true;
}

}  // namespace

std::string stateDirProblem(const std::string& dir) {
  std::string why;
  struct stat st {};
  if (::stat(dir.c_str(), &st) == 0 || errno != ENOENT) {
    return writableDir(dir, why) ? std::string() : dir + " " + why;
  }
  // Missing: it is made at start, so the nearest existing ancestor must take it.
  std::string path = dir;
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  std::filesystem::path p(path);
  for (;;) {
    std::filesystem::path parent = p.parent_path();
    if (parent.empty()) parent = ".";
    const std::string s = parent.string();
    if (::stat(s.c_str(), &st) == 0 || errno != ENOENT || parent == p) {
      return writableDir(s, why) ? std::string()
                                 : dir + " does not exist and cannot be made: " + s + " " + why;
    }
    p = parent;
  }
}

MemoryBudget memoryBudget(const OnboardServiceConfig& c) noexcept {
  MemoryBudget b;
  b.map_pool_bytes = mapping::SemanticTsdfMap::memoryBytes(c.mapping);
  b.planning_grid_bytes =
      planning::NbvPlanner::gridBytes(c.planning, c.perception.camera, c.mapping.voxel_size_m);
  const double depth_px =
      static_cast<double>(c.perception.camera.depth_width_px) * c.perception.camera.depth_height_px;
  const double rgb_px = static_cast<double>(c.service.rgb_max_width_px) * c.service.rgb_max_height_px;
  const double slots = std::max(c.service.frame_queue_depth, 1) + 1.0;
  b.frame_bytes = slots * (depth_px * sizeof(float) + rgb_px) + depth_px * kPerceptionBytesPerDepthPixel;
  const double n = c.mapping.block_voxels;
  b.mesh_bytes = static_cast<double>(c.service.mesh_period_s > 0.0 ? c.service.mesh_max_blocks : 0) * n * n *
                 n * static_cast<double>(sizeof(mapping::TsdfVoxel) + sizeof(mapping::LabelVoxel));
  b.total_bytes =
      b.map_pool_bytes + b.planning_grid_bytes + b.frame_bytes + b.mesh_bytes + kUnsizedHeadroomBytes;
  b.ceiling_bytes = static_cast<double>(c.service.memory_max_mib) * kMiB;
  return b;
}

const std::vector<BudgetRule>& budgetRules() {
  static const std::vector<BudgetRule> rules = [] {
    const std::string ceiling = "everything config sizes below service.memory_max_mib (the unit's MemoryMax)";
    using C = OnboardServiceConfig;
    return std::vector<BudgetRule>{
        {"perception.camera.depth_width_px",
         "depth frames within mapping.max_image_width_px x max_image_height_px", frameSizeCheck},
        {"mapping.pool_blocks", ceiling, [](const C& c) { return memoryCheck(c, Part::kMap); }},
        {"planning.bounds", ceiling, [](const C& c) { return memoryCheck(c, Part::kPlanning); }},
        {"perception.camera.depth_width_px", ceiling,
         [](const C& c) { return memoryCheck(c, Part::kFrames); }},
        {"service.mesh_max_blocks", ceiling, [](const C& c) { return memoryCheck(c, Part::kMesh); }},
        {"service.threads.control.period_s",
         "a control period at most 1 / link.setpoint_rate_hz (0: the setpoint rate), below the autopilot's 3 "
         "s "
         "velocity-target timeout",
         controlRateCheck},
        {"link.autopilot_timeout_s", "at least two control cycles", autopilotTimeoutCheck},
        {"service.state_dir",
         "an existing writable directory, or one that can be made (its parent is writable)",
         [](const C& c) { return stateDirProblem(c.service.state_dir); }},
    };
  }();
  return rules;
}

}  // namespace snbv
