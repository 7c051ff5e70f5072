#pragma once
/// The semantic classes: COCO's 80 "thing" classes (as Mask R-CNN reports them) plus
/// background. Class ids are dense: 0 = background, 1..80 in COCO's order. Names are
/// COCO's own ("person", "refrigerator", "sink", "dining table", …).

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace snbv {

using ClassId = std::uint8_t;
inline constexpr ClassId kBackgroundClass = 0;
inline constexpr std::size_t kClassCount = 81;  ///< background + 80 COCO classes

/// All class names indexed by ClassId ("background" first).
[[nodiscard]] std::span<const std::string_view> classNames() noexcept;
/// Name of a class id; "background" for 0, empty for an id out of range.
[[nodiscard]] std::string_view className(ClassId id) noexcept;
/// Id of a COCO class name; nullopt for a name COCO does not have.
[[nodiscard]] std::optional<ClassId> classId(std::string_view name) noexcept;

}  // namespace snbv
