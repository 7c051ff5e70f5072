#pragma once
// Loading what a SIL run flies, in one place for `snbv_sil mission` and `snbv_sil world`:
// the mission file, its command-line overrides, the onboard configuration it names and the
// scene (config/scenes/<scene>.yaml, next to the missions folder). Start-up only.

#include <filesystem>
#include <string>

#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/sim_hil/mission_schema.hpp"
#include "snbv/sim_hil/scene.hpp"

/// Command-line overrides of mission keys; an empty string keeps the file's value.
struct MissionOverrides {
  std::string planner;
  std::string seed;
  std::string duration;
};

/// A loaded and checked mission with everything it names.
struct MissionSetup {
  snbv::sim::MissionConfig mission;
  snbv::OnboardConfig onboard;
  snbv::sim::Scene scene;
  std::filesystem::path onboard_path;  ///< the onboard file, normalised
  std::filesystem::path scene_path;    ///< the scene file, normalised
  std::string scenes_dir;              ///< the scene folder, normalised
  std::string targets;                 ///< the mission's targets, joined with " -> "
};

/// Loads `mission_path`, applies `overrides` through the mission schema (so they are checked
/// exactly like the file), loads the onboard file (with `planner_file`, the mission planner's
/// file config/planner/<planner>.yaml beside it first, see snbv::loadOnboardConfig) and the
/// scene, checks that the scene's targets are the mission's, in order, and applies the
/// mission's planner to the onboard configuration (snbv::sim::applyPlanner). Returns 0 and
/// fills `*out`, or prints one line to stderr and returns the exit status: 2 for an invalid
/// file, 64 for an invalid override. Blocking file I/O; start-up only.
[[nodiscard]] int loadMissionSetup(const std::string& mission_path, const MissionOverrides& overrides,
                                   bool planner_file, MissionSetup* out);
