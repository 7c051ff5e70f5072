#pragma once
#include "snbv/config/schema.hpp"
#include "snbv/perception/config.hpp"

namespace snbv {
[[nodiscard]] const config::TypedSection<CameraConfig>& cameraSchema();
[[nodiscard]] const config::TypedSection<DepthSegmentationConfig>& depthSegmentationSchema();
[[nodiscard]] const config::TypedSection<SemanticAssociationConfig>& semanticAssociationSchema();
[[nodiscard]] const config::TypedSection<PerceptionConfig>& perceptionSchema();
}  // namespace snbv
