#pragma once
/// Pictures for a person to look at: depth colour-mapped, labels colour-coded, a top-down
/// overview of a scene, written as PNG (OpenCV imgcodecs, hidden in src/). Debug and
/// tooling only: these allocate.

#include <cstdint>
#include <string>
#include <vector>

#include "snbv/common/status.hpp"
#include "snbv/sim_hil/camera.hpp"
#include "snbv/sim_hil/scene.hpp"

namespace snbv::sim {

/// An 8-bit RGB image, row-major, 3 bytes per pixel.
struct RgbImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgb;
};

/// Depth [m] → colours (near: red/yellow, far: blue, no reading: black), 0..max_m.
[[nodiscard]] RgbImage colourDepth(const float* depth_m, int width_px, int height_px, double max_m);
/// Object index + 1 per pixel → a colour per class, shaded per instance (background grey,
/// no hit black).
[[nodiscard]] RgbImage colourObjects(const Scene& scene, const std::uint16_t* object, int width_px,
                                     int height_px);
/// Instance masks → a colour per mask (no mask: black).
[[nodiscard]] RgbImage colourMasks(const InstanceMasks& masks);
/// Top-down overview (see SimCamera::renderTopDown), classes coloured and shaded by height,
/// with the start pose (white arrow) and each target's ROI (red rectangle).
[[nodiscard]] RgbImage topDownOverview(const Scene& scene, const SimCamera& camera, double m_per_px);
/// Colour of a class (stable; background grey).
void classColour(ClassId id, std::uint8_t rgb[3]) noexcept;

/// Writes `image` as PNG. Fails with kIoError when it cannot.
[[nodiscard]] Status writePng(const std::string& path, const RgbImage& image);

}  // namespace snbv::sim
