#include "snbv/sim_hil/images.hpp"

#include <algorithm>
#include <cmath>

#include "snbv/common/colour.hpp"

namespace snbv::sim {

namespace {

void hsv(double h, double s, double v, std::uint8_t out[3]) {
  const auto c = hsvToRgb(h, s, v);
  std::copy(c.begin(), c.end(), out);
}

RgbImage blank(int w, int h) {
  RgbImage img;
  img.width_px = w;
  img.height_px = h;
  img.rgb.assign(3u * static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  return img;
}

void put(RgbImage& img, int x, int y, const std::uint8_t c[3]) {
  if (x < 0 || y < 0 || x >= img.width_px || y >= img.height_px) return;
  const auto i = 3u * (static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width_px) +
                       static_cast<std::size_t>(x));
  img.rgb[i] = c[0];
  img.rgb[i + 1] = c[1];
  img.rgb[i + 2] = c[2];
}

}  // namespace

void classColour(ClassId id, std::uint8_t rgb[3]) noexcept {
  if (id == kBackgroundClass) {
    rgb[0] = rgb[1] = rgb[2] = 150;
    return;
  }
  if (id == 1) {  // person: always a strong red, it is what we look for most
    rgb[0] = 230;
    rgb[1] = 30;
    rgb[2] = 30;
    return;
  }
  hsv(0.618034 * id + 0.1, 0.75, 0.95, rgb);
}

RgbImage colourDepth(const float* depth_m, int w, int h, double max_m) {
  RgbImage img = blank(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float d =
          depth_m[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
      if (!(d > 0.0f) || !std::isfinite(d)) continue;
      std::uint8_t c[3];
      // Near red → yellow → green → cyan → far blue.
      hsv(0.66 * std::clamp(static_cast<double>(d) / max_m, 0.0, 1.0), 0.9, 1.0, c);
      put(img, x, y, c);
    }
  }
  return img;
}

RgbImage colourObjects(const Scene& scene, const std::uint16_t* object, int w, int h) {
  RgbImage img = blank(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint16_t o =
          object[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
      if (o == 0) continue;
      const SceneObject& obj = scene.objects[o - 1u];
      std::uint8_t c[3];
      classColour(obj.class_id, c);
      if (obj.class_id == kBackgroundClass) {
        const std::uint8_t g = static_cast<std::uint8_t>(90 + (o * 37) % 90);
        c[0] = c[1] = c[2] = g;
      } else {
        const double shade = 0.75 + 0.25 * ((obj.instance_id * 7) % 5) / 4.0;
        for (int k = 0; k < 3; ++k) c[k] = static_cast<std::uint8_t>(c[k] * shade);
      }
      put(img, x, y, c);
    }
  }
  return img;
}

RgbImage colourMasks(const InstanceMasks& masks) {
  const int w = masks.intrinsics.width_px, h = masks.intrinsics.height_px;
  RgbImage img = blank(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint8_t m = masks.mask_index[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                                              static_cast<std::size_t>(x)];
      if (m == kNoMask || m >= masks.mask_count) continue;
      std::uint8_t c[3];
      classColour(masks.detections[m].class_id, c);
      const double shade = 0.5 + 0.5 * masks.detections[m].score;
      for (int k = 0; k < 3; ++k) c[k] = static_cast<std::uint8_t>(c[k] * shade);
      put(img, x, y, c);
    }
  }
  return img;
}

RgbImage topDownOverview(const Scene& scene, const SimCamera& camera, double m_per_px) {
  std::vector<float> height;
  std::vector<std::uint16_t> object;
  int w = 0, h = 0;
  camera.renderTopDown(m_per_px, height, object, w, h);
  RgbImage img = colourObjects(scene, object.data(), w, h);
  const double top = scene.room_W.max().z();
  for (std::size_t i = 0; i < height.size(); ++i) {
    if (std::isnan(height[i])) continue;
    const double shade =
        0.45 + 0.55 * std::clamp(static_cast<double>(height[i]) / std::min(top, 2.5), 0.0, 1.0);
    for (std::size_t k = 0; k < 3; ++k)
      img.rgb[3 * i + k] = static_cast<std::uint8_t>(img.rgb[3 * i + k] * shade);
  }
  auto toPx = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector2i(static_cast<int>((p.x() - scene.room_W.min().x()) / m_per_px),
                           static_cast<int>((scene.room_W.max().y() - p.y()) / m_per_px));
  };
  const std::uint8_t red[3] = {255, 0, 0}, white[3] = {255, 255, 255};
  for (const auto& t : scene.truth) {
    const Eigen::Vector2i a = toPx(t.roi_W.min()), b = toPx(t.roi_W.max());
    for (int x = std::min(a.x(), b.x()); x <= std::max(a.x(), b.x()); ++x) {
      put(img, x, a.y(), red);
      put(img, x, b.y(), red);
    }
    for (int y = std::min(a.y(), b.y()); y <= std::max(a.y(), b.y()); ++y) {
      put(img, a.x(), y, red);
      put(img, b.x(), y, red);
    }
  }
  // Start pose: a disc and a heading line of 0.8 m.
  const Eigen::Vector2i s = toPx(scene.start_p_W);
  const int r = std::max(2, static_cast<int>(0.12 / m_per_px));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (dx * dx + dy * dy <= r * r) put(img, s.x() + dx, s.y() + dy, white);
    }
  }
  const int len = static_cast<int>(0.8 / m_per_px);
  for (int k = 0; k <= len; ++k) {
    put(img, s.x() + static_cast<int>(k * std::cos(scene.start_yaw_rad)),
        s.y() - static_cast<int>(k * std::sin(scene.start_yaw_rad)), white);
  }
  return img;
}

}  // namespace snbv::sim
