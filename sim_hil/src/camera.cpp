// The simulated camera: Embree 3 ray casting (packets of coherent primary rays),
// RealSense-like depth noise, segmentation noise. Embree stays inside this file.
#include "snbv/sim_hil/camera.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace snbv::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
// One packet = a tile of kTileW × kTileH pixels.
constexpr int kTileW = 4, kTileH = 4, kLanes = kTileW * kTileH;
using RayHitPacket = RTCRayHit16;
inline void intersectPacket(const int* valid, RTCScene scene, RTCIntersectContext* context, RayHitPacket* rh) {
  rtcIntersect16(valid, scene, context, rh);
}
constexpr std::uint64_t kStreamDepthNoise = 1, kStreamMiss = 3, kStreamFlip = 4,
                        kStreamScore = 5, kStreamBorder = 6, kStreamFlipClass = 7;

std::uint64_t splitmix(std::uint64_t x) noexcept {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Hash of (seed, stream, index). Also the key of one (seed, stream, frame): per-pixel draws
/// are then one splitmix of key + pixel.
std::uint64_t hash3(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) noexcept {
  return splitmix(seed ^ splitmix(stream * 0x632BE59BD9B4E019ull ^ splitmix(index)));
}
std::uint64_t streamKey(std::uint64_t seed, std::uint64_t stream, std::uint64_t frame) noexcept {
  return hash3(seed, stream, frame);
}

/// Approximately standard normal from one 64-bit hash: the sum of four 16-bit uniforms
/// (Irwin-Hall), scaled to unit variance; exact mean 0 and variance 1, tails cut at ±3.46.
double normalOf(std::uint64_t h) noexcept {
  const double s = static_cast<double>(h & 0xFFFF) + static_cast<double>((h >> 16) & 0xFFFF) +
                   static_cast<double>((h >> 32) & 0xFFFF) + static_cast<double>(h >> 48);
  // Each term is uniform on {0..65535}: mean 32767.5, variance (65536² − 1)/12.
  constexpr double kMean = 4.0 * 32767.5;
  constexpr double kSigma = 37837.2;  // sqrt(4 · (65536² − 1) / 12)
  return (s - kMean) / kSigma;
}

/// One hash per depth pixel gives both of its draws: the low 16 bits a dropout uniform in
/// [0, 1) (steps of 1/65536), the high 48 bits four 12-bit uniforms summed (Irwin-Hall) to a
/// normal of exact mean 0 and variance 1, tails cut at ±3.46.
double dropoutUniformOf(std::uint64_t h) noexcept { return static_cast<double>(h & 0xFFFF) * 0x1.0p-16; }
double pixelNormalOf(std::uint64_t h) noexcept {
  const double s = static_cast<double>((h >> 16) & 0xFFF) + static_cast<double>((h >> 28) & 0xFFF) +
                   static_cast<double>((h >> 40) & 0xFFF) + static_cast<double>(h >> 52);
  constexpr double kMean = 4.0 * 2047.5;
  constexpr double kSigma = 2364.8331;  // sqrt(4 · (4096² − 1) / 12)
  return (s - kMean) / kSigma;
}

double hashNormal(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) noexcept {
  return normalOf(hash3(seed, stream, index));
}

void embreeError(void* user, RTCError, const char* str) {
  auto* message = static_cast<std::string*>(user);
  if (message->empty()) *message = str != nullptr ? str : "embree error";
}

}  // namespace

double hashUniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) noexcept {
  return static_cast<double>(hash3(seed, stream, index) >> 11) * 0x1.0p-53;
}

SimCameraConfig cameraConfigFor(const MissionConfig& mission, const CameraConfig& geometry) noexcept {
  SimCameraConfig c;
  c.geometry = geometry;
  c.label_range_m = geometry.max_range_m;
  c.noise = mission.noise;
  c.seed = static_cast<std::uint64_t>(mission.seed);
  return c;
}

PinholeIntrinsics intrinsicsFromFov(int width_px, int height_px, double hfov_deg, double vfov_deg) noexcept {
  PinholeIntrinsics k;
  k.width_px = width_px;
  k.height_px = height_px;
  k.fx_px = 0.5 * width_px / std::tan(0.5 * hfov_deg * kPi / 180.0);
  k.fy_px = 0.5 * height_px / std::tan(0.5 * vfov_deg * kPi / 180.0);
  k.cx_px = 0.5 * (width_px - 1);
  k.cy_px = 0.5 * (height_px - 1);
  return k;
}

Eigen::Isometry3d cameraMount(const Eigen::Vector3d& p_B_C, double pitch_down_deg) noexcept {
  Eigen::Matrix3d R0;  // columns: C's x (right) = −y_B, C's y (down) = −z_B, C's z (forward) = x_B
  R0 << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(pitch_down_deg * kPi / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix() * R0;
  T.translation() = p_B_C;
  return T;
}

struct SimCamera::Impl {
  const Scene* scene = nullptr;
  SimCameraConfig config;
  PinholeIntrinsics depth_k, rgb_k;
  std::string error;
  RTCDevice device = nullptr;
  RTCScene rtc_scene = nullptr;
  // Rays in packet order (tiles of 4×4 pixels, lanes past the image edge masked off):
  // directions in the camera frame with z = 1, so the hit distance t is z-depth.
  struct TileRays {
    std::vector<float> x, y, z, tfar, tmin, norm;  // tfar/tmin: range limits along the direction
    std::vector<std::uint32_t> pixel;
    std::vector<int> valid;
    std::size_t pixels = 0;
  };
  TileRays depth_rays, rgb_rays;
  bool rgb_from_depth = false;           // co-located RGB inside the depth frustum: reuse depth hits
  std::vector<std::uint32_t> rgb_lut;    // RGB pixel → depth pixel (or kNoPixel)
  static constexpr std::uint32_t kNoPixel = 0xFFFFFFFFu;
  std::vector<std::uint32_t> object_pixels;  // per object + 1: RGB pixel count (scratch)
  std::vector<std::uint8_t> object_mask;     // per object + 1: mask index (scratch)
  std::vector<std::uint32_t> candidates;     // objects that may become masks (scratch)
  std::vector<std::uint8_t> scratch_mask;    // previous border iteration (scratch)
  std::vector<float> incidence_dot, incidence_norm2;  // per depth pixel (scratch)
  SimCameraStats stats;

  ~Impl() {
    if (rtc_scene != nullptr) rtcReleaseScene(rtc_scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }

  static void directions(const PinholeIntrinsics& k, double min_range_m, double max_range_m, TileRays& r) {
    const int tiles_u = (k.width_px + kTileW - 1) / kTileW, tiles_v = (k.height_px + kTileH - 1) / kTileH;
    const auto n = static_cast<std::size_t>(tiles_u) * static_cast<std::size_t>(tiles_v) * static_cast<std::size_t>(kLanes);
    r.pixels = static_cast<std::size_t>(k.width_px) * static_cast<std::size_t>(k.height_px);
    for (auto* a : {&r.x, &r.y, &r.z, &r.tfar, &r.tmin, &r.norm}) a->assign(n, 0.0f);
    r.pixel.assign(n, 0);
    r.valid.assign(n, 0);
    std::size_t lane = 0;
    for (int tv = 0; tv < tiles_v; ++tv) {
      for (int tu = 0; tu < tiles_u; ++tu) {
        for (int j = 0; j < kLanes; ++j, ++lane) {
          const int u = tu * kTileW + j % kTileW, v = tv * kTileH + j / kTileW;
          if (u >= k.width_px || v >= k.height_px) continue;
          const Eigen::Vector3d d((u - k.cx_px) / k.fx_px, (v - k.cy_px) / k.fy_px, 1.0);
          r.x[lane] = static_cast<float>(d.x());
          r.y[lane] = static_cast<float>(d.y());
          r.z[lane] = 1.0f;
          r.norm[lane] = static_cast<float>(d.norm());
          r.tfar[lane] = static_cast<float>(max_range_m / d.norm());  // range limits are Euclidean
          r.tmin[lane] = static_cast<float>(min_range_m / d.norm());
          r.pixel[lane] = static_cast<std::uint32_t>(v * k.width_px + u);
          r.valid[lane] = -1;
        }
      }
    }
  }

  // Casts one image of rays from `origin` with directions R·dir and calls
  // sink(lane, pixel, t, object + 1, normal) per valid ray; t is NaN when nothing is hit.
  template <typename Sink>
  void cast(const TileRays& r, const Eigen::Vector3f& origin, const Eigen::Matrix3f& R, Sink&& sink) noexcept {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) RayHitPacket rh;
    alignas(64) int valid[kLanes];
    for (int j = 0; j < kLanes; ++j) {
      rh.ray.org_x[j] = origin.x();
      rh.ray.org_y[j] = origin.y();
      rh.ray.org_z[j] = origin.z();
      rh.ray.time[j] = 0.0f;
      rh.ray.mask[j] = 0xFFFFFFFFu;
      rh.ray.id[j] = 0;
      rh.ray.flags[j] = 0;
    }
    const float r00 = R(0, 0), r01 = R(0, 1), r02 = R(0, 2), r10 = R(1, 0), r11 = R(1, 1), r12 = R(1, 2),
                r20 = R(2, 0), r21 = R(2, 1), r22 = R(2, 2);
    const std::size_t lanes = r.x.size();
    for (std::size_t base = 0; base < lanes; base += kLanes) {
      const float* x = r.x.data() + base;
      const float* y = r.y.data() + base;
      const float* tf = r.tfar.data() + base;
      for (int j = 0; j < kLanes; ++j) {
        valid[j] = r.valid[base + static_cast<std::size_t>(j)];
        rh.ray.dir_x[j] = r00 * x[j] + r01 * y[j] + r02;
        rh.ray.dir_y[j] = r10 * x[j] + r11 * y[j] + r12;
        rh.ray.dir_z[j] = r20 * x[j] + r21 * y[j] + r22;
        rh.ray.tnear[j] = 0.0f;
        rh.ray.tfar[j] = tf[j];
        rh.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
      }
      intersectPacket(valid, rtc_scene, &context, &rh);
      for (int j = 0; j < kLanes; ++j) {
        if (valid[j] == 0) continue;
        const std::size_t lane = base + static_cast<std::size_t>(j);
        if (rh.hit.geomID[j] == RTC_INVALID_GEOMETRY_ID) {
          sink(lane, r.pixel[lane], std::numeric_limits<float>::quiet_NaN(), std::uint16_t{0}, rh, j);
          continue;
        }
        const std::uint32_t object = scene->triangle_object[rh.hit.primID[j]];
        sink(lane, r.pixel[lane], rh.ray.tfar[j], static_cast<std::uint16_t>(object + 1), rh, j);
      }
    }
  }

  void buildMasks(SimFrame& frame) noexcept;
};

SimCamera::SimCamera(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}
SimCamera::~SimCamera() = default;

Result<std::unique_ptr<SimCamera>, std::string> SimCamera::create(const Scene& scene, const SimCameraConfig& config) {
  const CameraConfig& g = config.geometry;
  if (g.depth_width_px < 1 || g.depth_height_px < 1 || config.rgb_width_px < 1 || config.rgb_height_px < 1) {
    return Err{std::string("camera resolution must be positive")};
  }
  if (scene.objects.size() >= 0xFFFF) return Err{std::string("too many objects for 16-bit object images")};
  if (scene.triangles.empty()) return Err{std::string("the scene has no triangles")};
  auto impl = std::make_unique<Impl>();
  impl->scene = &scene;
  impl->config = config;
  impl->depth_k = intrinsicsFromFov(g.depth_width_px, g.depth_height_px, g.depth_hfov_deg, g.depth_vfov_deg);
  impl->rgb_k = intrinsicsFromFov(config.rgb_width_px, config.rgb_height_px, g.rgb_hfov_deg, g.rgb_vfov_deg);
  Impl::directions(impl->depth_k, g.min_range_m, g.max_range_m, impl->depth_rays);
  // A co-located RGB camera whose frustum lies inside the depth frustum sees what the depth
  // rays hit: its labels come from the nearest depth ray instead of a second cast.
  impl->rgb_from_depth = config.T_C_RGB.isApprox(Eigen::Isometry3d::Identity(), 1e-12) &&
                         config.label_range_m == g.max_range_m && g.rgb_hfov_deg <= g.depth_hfov_deg &&
                         g.rgb_vfov_deg <= g.depth_vfov_deg;
  if (impl->rgb_from_depth) {
    const PinholeIntrinsics& rk = impl->rgb_k;
    const PinholeIntrinsics& dk = impl->depth_k;
    impl->rgb_lut.assign(static_cast<std::size_t>(rk.width_px) * static_cast<std::size_t>(rk.height_px), Impl::kNoPixel);
    for (int v = 0; v < rk.height_px; ++v) {
      for (int u = 0; u < rk.width_px; ++u) {
        const double x = (u - rk.cx_px) / rk.fx_px, y = (v - rk.cy_px) / rk.fy_px;
        const long du = std::lround(dk.fx_px * x + dk.cx_px), dv = std::lround(dk.fy_px * y + dk.cy_px);
        if (du < 0 || dv < 0 || du >= dk.width_px || dv >= dk.height_px) continue;
        impl->rgb_lut[static_cast<std::size_t>(v * rk.width_px + u)] = static_cast<std::uint32_t>(dv * dk.width_px + du);
      }
    }
  } else {
    Impl::directions(impl->rgb_k, 0.0, config.label_range_m, impl->rgb_rays);
  }

  // One thread: the SIL runs on one core per mission, and a single-threaded build is
  // deterministic.
  impl->device = rtcNewDevice("threads=1");
  if (impl->device == nullptr) return Err{std::string("cannot create the Embree device")};
  rtcSetDeviceErrorFunction(impl->device, embreeError, &impl->error);
  impl->rtc_scene = rtcNewScene(impl->device);
  rtcSetSceneBuildQuality(impl->rtc_scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geom = rtcNewGeometry(impl->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), scene.vertices_W.size()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), scene.triangles.size()));
  if (vertices == nullptr || indices == nullptr) {
    rtcReleaseGeometry(geom);
    return Err{"Embree: " + impl->error};
  }
  for (std::size_t i = 0; i < scene.vertices_W.size(); ++i) {
    for (int a = 0; a < 3; ++a) vertices[3 * i + static_cast<std::size_t>(a)] = scene.vertices_W[i][a];
  }
  for (std::size_t i = 0; i < scene.triangles.size(); ++i) {
    for (std::size_t a = 0; a < 3; ++a) indices[3 * i + a] = scene.triangles[i][a];
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl->rtc_scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl->rtc_scene);
  if (!impl->error.empty()) return Err{"Embree: " + impl->error};

  impl->incidence_dot.assign(impl->depth_rays.pixels, 1.0f);
  impl->incidence_norm2.assign(impl->depth_rays.pixels, 1.0f);
  impl->object_pixels.assign(scene.objects.size() + 1, 0);
  impl->object_mask.assign(scene.objects.size() + 1, kNoMask);
  impl->candidates.reserve(scene.objects.size());
  impl->scratch_mask.assign(static_cast<std::size_t>(config.rgb_width_px) * static_cast<std::size_t>(config.rgb_height_px),
                            kNoMask);
  return std::unique_ptr<SimCamera>(new SimCamera(std::move(impl)));
}

SimFrame SimCamera::makeFrame() const {
  SimFrame f;
  const std::size_t nd = impl_->depth_rays.pixels;
  const auto nr = static_cast<std::size_t>(impl_->rgb_k.width_px) * static_cast<std::size_t>(impl_->rgb_k.height_px);
  f.depth_m.assign(nd, 0.0f);
  f.depth_true_m.assign(nd, 0.0f);
  f.depth_object.assign(nd, 0);
  f.rgb_object.assign(nr, 0);
  f.mask_index.assign(nr, kNoMask);
  f.depth.intrinsics = impl_->depth_k;
  f.depth.depth_m = f.depth_m.data();
  f.masks.intrinsics = impl_->rgb_k;
  f.masks.mask_index = f.mask_index.data();
  f.masks.T_C_RGB = impl_->config.T_C_RGB;
  return f;
}

Status SimCamera::render(const Eigen::Isometry3d& T_W_C, TimePoint stamp, SimFrame& frame) noexcept {
  Impl& m = *impl_;
  const std::size_t nd = m.depth_rays.pixels;
  const std::size_t nr = static_cast<std::size_t>(m.rgb_k.width_px) * static_cast<std::size_t>(m.rgb_k.height_px);
  if (frame.depth_m.size() != nd || frame.rgb_object.size() != nr) {
    return {StatusCode::kInvalidArgument, "frame not made by this camera"};
  }
  const SimCameraConfig& c = m.config;
  const bool noisy = c.noise.depth == DepthNoise::kRealSense;
  const DepthNoiseParams& dn = c.depth_noise;
  const double cos_start = std::cos(dn.grazing_start_deg * kPi / 180.0);
  const double cos_end = std::cos(dn.grazing_end_deg * kPi / 180.0);
  const double inv_quantum = dn.quantum_m > 0.0 ? 1.0 / dn.quantum_m : 0.0;
  const std::uint64_t noise_key = streamKey(c.seed, kStreamDepthNoise, frame.frame_index);
  float* depth = frame.depth_m.data();
  float* truth = frame.depth_true_m.data();
  std::uint16_t* objects = frame.depth_object.data();
  const Impl::TileRays& dr = m.depth_rays;

  // Pass 1: cast; per pixel the hit distance, the object and (for the noise) the ray·normal
  // product and the product of their squared lengths: cos² of the incidence without a sqrt.
  float* inc_dot = m.incidence_dot.data();
  float* inc_norm2 = m.incidence_norm2.data();
  m.cast(dr, T_W_C.translation().cast<float>(), T_W_C.linear().cast<float>(),
         [&](std::size_t lane, std::uint32_t i, float t, std::uint16_t object, const RayHitPacket& rh, int j) {
           objects[i] = object;
           if (std::isnan(t)) {  // beyond range or nothing there
             truth[i] = 0.0f;
             depth[i] = 0.0f;
             return;
           }
           truth[i] = t;
           depth[i] = t < dr.tmin[lane] ? 0.0f : t;
           if (!noisy) return;
           const float dx = rh.ray.dir_x[j], dy = rh.ray.dir_y[j], dz = rh.ray.dir_z[j];
           const float nx = rh.hit.Ng_x[j], ny = rh.hit.Ng_y[j], nz = rh.hit.Ng_z[j];
           inc_dot[i] = dx * nx + dy * ny + dz * nz;
           inc_norm2[i] = (dx * dx + dy * dy + dz * dz) * (nx * nx + ny * ny + nz * nz);
         });

  // Pass 2: noise, in pixel order.
  if (noisy) {
    const auto cos2_start = static_cast<float>(cos_start * cos_start);
    for (std::size_t i = 0; i < nd; ++i) {
      const float t = depth[i];
      if (t == 0.0f) continue;
      // Dropouts: isolated ones everywhere, and more the more grazing the incidence.
      double p_drop = dn.dropout_probability;
      if (inc_dot[i] * inc_dot[i] < cos2_start * inc_norm2[i]) {
        const double ci = std::abs(inc_dot[i]) / std::sqrt(static_cast<double>(inc_norm2[i]) + 1e-30);
        p_drop += ci <= cos_end ? 1.0 : (cos_start - ci) / (cos_start - cos_end);
      }
      const std::uint64_t h = splitmix(noise_key + i);
      if (p_drop > 0.0 && dropoutUniformOf(h) < p_drop) {
        depth[i] = 0.0f;
        continue;
      }
      const double z = t;
      const double sigma = dn.sigma0_m + dn.sigma_per_z2_1pm * z * z;
      double zn = z + sigma * pixelNormalOf(h);
      if (inv_quantum > 0.0 && zn > 0.0) {
        zn = static_cast<double>(static_cast<std::int64_t>(zn * inv_quantum + 0.5)) * dn.quantum_m;
      }
      depth[i] = zn > 0.0 ? static_cast<float>(zn) : 0.0f;
    }
  }

  std::uint16_t* rgb = frame.rgb_object.data();
  if (m.rgb_from_depth) {
    const std::uint32_t* lut = m.rgb_lut.data();
    for (std::size_t i = 0; i < nr; ++i) rgb[i] = lut[i] == Impl::kNoPixel ? std::uint16_t{0} : objects[lut[i]];
  } else {
    const Eigen::Isometry3d T_W_RGB = T_W_C * c.T_C_RGB;
    m.cast(m.rgb_rays, T_W_RGB.translation().cast<float>(), T_W_RGB.linear().cast<float>(),
           [&](std::size_t, std::uint32_t i, float, std::uint16_t object, const RayHitPacket&, int) { rgb[i] = object; });
  }

  frame.depth.stamp = stamp;
  frame.depth.T_W_C = T_W_C;
  frame.depth.depth_m = frame.depth_m.data();
  frame.masks.stamp = stamp;
  frame.masks.mask_index = frame.mask_index.data();
  m.buildMasks(frame);
  ++m.stats.frames;
  m.stats.depth_rays += nd;
  m.stats.rgb_rays += m.rgb_from_depth ? 0u : nr;
  return Status::ok();
}

void SimCamera::Impl::buildMasks(SimFrame& frame) noexcept {
  const SimCameraConfig& c = config;
  const bool realistic = c.noise.segmentation == SegmentationNoise::kRealistic;
  const SegmentationNoiseParams& sn = c.segmentation_noise;
  const std::uint64_t f = frame.frame_index;
  std::fill(object_pixels.begin(), object_pixels.end(), 0u);
  for (const std::uint16_t o : frame.rgb_object) ++object_pixels[o];

  candidates.clear();
  const auto min_area = static_cast<std::uint32_t>(realistic ? std::max(1, sn.min_area_px) : 1);
  for (std::uint32_t o = 1; o < object_pixels.size(); ++o) {
    const SceneObject& obj = scene->objects[o - 1];
    if (object_pixels[o] < min_area || obj.class_id == kBackgroundClass) continue;
    if (realistic && hashUniform(c.seed, kStreamMiss, f * 65536u + o) < sn.miss_probability) continue;
    candidates.push_back(o);
  }
  // The largest masks first (a detector keeps its best detections); ties by object.
  std::sort(candidates.begin(), candidates.end(), [&](std::uint32_t a, std::uint32_t b) {
    return object_pixels[a] != object_pixels[b] ? object_pixels[a] > object_pixels[b] : a < b;
  });
  if (candidates.size() > static_cast<std::size_t>(InstanceMasks::kMaxMasks)) {
    ++stats.masks_truncated;
    candidates.resize(InstanceMasks::kMaxMasks);
  }
  std::fill(object_mask.begin(), object_mask.end(), kNoMask);
  int border[InstanceMasks::kMaxMasks] = {};
  int max_border = 0;
  InstanceMasks& masks = frame.masks;
  masks.mask_count = static_cast<int>(candidates.size());
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const std::uint32_t o = candidates[k];
    const SceneObject& obj = scene->objects[o - 1];
    object_mask[o] = static_cast<std::uint8_t>(k);
    frame.mask_instance[k] = obj.instance_id;
    InstanceDetection& det = masks.detections[k];
    det.class_id = obj.class_id;
    det.score = 1.0f;
    if (realistic) {
      const std::uint64_t key = f * 65536u + o;
      if (hashUniform(c.seed, kStreamFlip, key) < sn.flip_probability) {
        // Any other COCO class, uniformly.
        const auto other = 1 + static_cast<int>(hashUniform(c.seed, kStreamFlipClass, key) * (kClassCount - 2));
        det.class_id = static_cast<ClassId>(other >= obj.class_id ? other + 1 : other);
      }
      det.score = static_cast<float>(
          std::clamp(sn.score_mean + sn.score_sigma * hashNormal(c.seed, kStreamScore, key), 0.05, 1.0));
      const int span = 2 * sn.border_px + 1;
      border[k] = std::min(sn.border_px, static_cast<int>(hashUniform(c.seed, kStreamBorder, key) * span) - sn.border_px);
      max_border = std::max(max_border, std::abs(border[k]));
    }
  }
  const int w = rgb_k.width_px, h = rgb_k.height_px;
  int u_lo = w, u_hi = -1, v_lo = h, v_hi = -1;  // bounds of every mask, for the border passes
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const auto i = static_cast<std::size_t>(v) * static_cast<std::size_t>(w) + static_cast<std::size_t>(u);
      const std::uint8_t mi = object_mask[frame.rgb_object[i]];
      frame.mask_index[i] = mi;
      if (mi != kNoMask) {
        u_lo = std::min(u_lo, u);
        u_hi = std::max(u_hi, u);
        v_lo = std::min(v_lo, v);
        v_hi = std::max(v_hi, v);
      }
    }
  }
  if (u_hi < 0) return;
  u_lo = std::max(0, u_lo - max_border);
  v_lo = std::max(0, v_lo - max_border);
  u_hi = std::min(w - 1, u_hi + max_border);
  v_hi = std::min(h - 1, v_hi + max_border);

  // Borders: one pixel per pass, 4-neighbourhood; erosion into no-mask, dilation only into
  // pixels no mask covers.
  for (int step = 1; step <= max_border; ++step) {
    std::copy(frame.mask_index.begin(), frame.mask_index.end(), scratch_mask.begin());
    const std::uint8_t* in = scratch_mask.data();
    std::uint8_t* out = frame.mask_index.data();
    for (int v = v_lo; v <= v_hi; ++v) {
      for (int u = u_lo; u <= u_hi; ++u) {
        const auto i = static_cast<std::size_t>(v) * static_cast<std::size_t>(w) + static_cast<std::size_t>(u);
        const std::uint8_t self = in[i];
        const std::uint8_t nb[4] = {u > 0 ? in[i - 1] : self, u + 1 < w ? in[i + 1] : self,
                                    v > 0 ? in[i - static_cast<std::size_t>(w)] : self,
                                    v + 1 < h ? in[i + static_cast<std::size_t>(w)] : self};
        if (self != kNoMask) {
          if (border[self] <= -step && (nb[0] != self || nb[1] != self || nb[2] != self || nb[3] != self)) {
            out[i] = kNoMask;
          }
        } else {
          for (const std::uint8_t n : nb) {
            if (n != kNoMask && border[n] >= step) {
              out[i] = n;
              break;
            }
          }
        }
      }
    }
  }
}

void SimCamera::renderTopDown(double m_per_px, std::vector<float>& height_m, std::vector<std::uint16_t>& object,
                              int& width_px, int& height_px) const {
  const Impl& m = *impl_;
  const Eigen::AlignedBox3d& room = m.scene->room_W;
  width_px = std::max(1, static_cast<int>(std::ceil(room.sizes().x() / m_per_px)));
  height_px = std::max(1, static_cast<int>(std::ceil(room.sizes().y() / m_per_px)));
  const auto n = static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px);
  height_m.assign(n, std::numeric_limits<float>::quiet_NaN());
  object.assign(n, 0);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  // From above the ceiling, passing through it, so that walls reaching the ceiling are seen.
  const float top = static_cast<float>(room.max().z() + 1.0);
  for (int r = 0; r < height_px; ++r) {
    for (int col = 0; col < width_px; ++col) {
      float tnear = 0.0f;
      for (int bounce = 0; bounce < 4; ++bounce) {
        RTCRayHit rh{};
        rh.ray.org_x = static_cast<float>(room.min().x() + (col + 0.5) * m_per_px);
        rh.ray.org_y = static_cast<float>(room.max().y() - (r + 0.5) * m_per_px);  // north up
        rh.ray.org_z = top;
        rh.ray.dir_z = -1.0f;
        rh.ray.tnear = tnear;
        rh.ray.tfar = top - static_cast<float>(room.min().z()) + 1.0f;
        rh.ray.mask = 0xFFFFFFFFu;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(m.rtc_scene, &context, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) break;
        const std::uint32_t hit_object = m.scene->triangle_object[rh.hit.primID];
        if (m.scene->objects[hit_object].name == "ceiling") {
          tnear = rh.ray.tfar + 1e-4f;
          continue;
        }
        const auto i = static_cast<std::size_t>(r) * static_cast<std::size_t>(width_px) + static_cast<std::size_t>(col);
        height_m[i] = top - rh.ray.tfar;
        object[i] = static_cast<std::uint16_t>(hit_object + 1);
        break;
      }
    }
  }
}

const PinholeIntrinsics& SimCamera::depthIntrinsics() const noexcept { return impl_->depth_k; }
const PinholeIntrinsics& SimCamera::rgbIntrinsics() const noexcept { return impl_->rgb_k; }
const SimCameraConfig& SimCamera::config() const noexcept { return impl_->config; }
const SimCameraStats& SimCamera::stats() const noexcept { return impl_->stats; }

}  // namespace snbv::sim
