#pragma once
/// Schema of scene files (config/scenes/*.yaml): every key with its unit, range and
/// meaning, plus the rules across keys (unique instance ids, COCO class names, targets
/// that name an existing object of their class, a start pose inside the room, a ground-truth
/// position inside the target's bounds). Load with config::loadFile(path, sceneSchema()).

#include "snbv/config/schema.hpp"
#include "snbv/sim_hil/scene_config.hpp"

namespace snbv::sim {
[[nodiscard]] const config::TypedSection<SceneConfig>& sceneSchema();
}  // namespace snbv::sim
