// The simulated camera: Embree 3 ray casting (packets of 4×4 coherent primary rays, the room
// shell met analytically), RealSense-like depth noise drawn as the packets come back,
// segmentation noise. Embree stays inside this file.
#include "snbv/sim_hil/camera.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace snbv::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
// One packet = a tile of kTileW × kTileH pixels.
constexpr int kTileW = 4, kTileH = 4, kLanes = kTileW * kTileH;
using RayHitPacket = RTCRayHit16;
inline void intersectPacket(const int* valid, RTCScene scene, RTCIntersectContext* context,
                            RayHitPacket* rh) {
  rtcIntersect16(valid, scene, context, rh);
}
constexpr std::uint64_t kStreamDepthNoise = 1, kStreamMiss = 3, kStreamFlip = 4, kStreamScore = 5,
                        kStreamBorder = 6, kStreamFlipClass = 7;

std::uint64_t splitmix(std::uint64_t x) noexcept {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Hash of (seed, stream, index). Also the key of one (seed, stream, frame): per-pixel draws
/// are then hashes of key and pixel (DepthNoiseModel).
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

double hashNormal(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) noexcept {
  return normalOf(hash3(seed, stream, index));
}

// Four float / int lanes (GCC and Clang vector extensions: SSE2 on x86-64, NEON on AArch64),
// for the per-lane loops the compiler would not vectorise on its own. Comparisons give
// all-ones / all-zeros lane masks.
using F4 = float __attribute__((vector_size(16)));
using I4 = std::int32_t __attribute__((vector_size(16)));
using U4 = std::uint32_t __attribute__((vector_size(16)));
inline F4 splat4(float v) noexcept {
  return F4{v, v, v, v};
}
inline I4 splatI4(std::int32_t v) noexcept {
  return I4{v, v, v, v};
}
inline F4 load4(const float* p) noexcept {
  F4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <typename T>
inline I4 loadI4(const T* p) noexcept {
  static_assert(sizeof(T) == 4);
  I4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store4(float* p, F4 v) noexcept {
  std::memcpy(p, &v, sizeof v);
}
template <typename T>
inline void storeI4(T* p, I4 v) noexcept {
  static_assert(sizeof(T) == 4);
  std::memcpy(p, &v, sizeof v);
}
inline F4 select4(I4 mask, F4 a, F4 b) noexcept {
  return std::bit_cast<F4>((std::bit_cast<I4>(a) & mask) | (std::bit_cast<I4>(b) & ~mask));
}
inline I4 selectI4(I4 mask, I4 a, I4 b) noexcept {
  return (a & mask) | (b & ~mask);
}
inline bool any4(I4 mask) noexcept {
  std::uint64_t half[2];
  std::memcpy(half, &mask, sizeof half);
  return (half[0] | half[1]) != 0;
}

/// murmur3's 32-bit finaliser: a bijection with full avalanche.
inline U4 fmix32(U4 x) noexcept {
  x ^= x >> 16;
  x *= 0x85EBCA6Bu;
  x ^= x >> 13;
  x *= 0xC2B2AE35u;
  x ^= x >> 16;
  return x;
}

/// The RealSense-like depth noise, four pixels at a time. Counter-based: per pixel i two
/// 32-bit hashes h_a = fmix32(i·φ + key_a), h_b = fmix32(i·φ + key_b) of the frame's key give
/// 64 bits: 16 for a dropout uniform in [0, 1) (steps of 1/65536) and four 12-bit uniforms
/// summed (Irwin-Hall) to a normal of exact mean 0 and variance 1, tails cut at ±3.46.
struct DepthNoiseModel {
  DepthNoiseModel(const DepthNoiseParams& p, std::uint64_t frame_key) noexcept
      : dropout(static_cast<float>(p.dropout_probability)),
        sigma0_m(static_cast<float>(p.sigma0_m)),
        sigma_per_z2_1pm(static_cast<float>(p.sigma_per_z2_1pm)),
        inv_quantum(p.quantum_m > 0.0 ? static_cast<float>(1.0 / p.quantum_m) : 0.0f),
        cos_start(static_cast<float>(std::cos(p.grazing_start_deg * kPi / 180.0))),
        cos_end(static_cast<float>(std::cos(p.grazing_end_deg * kPi / 180.0))),
        inv_ramp(1.0f / (cos_start - cos_end)),
        cos2_start(cos_start * cos_start),
        key_a(static_cast<std::uint32_t>(frame_key)),
        key_b(static_cast<std::uint32_t>(frame_key >> 32)) {}

  /// Readings of pixels first_pixel + 0..3 with true z-depths t [m] (NaN or below min_t: no
  /// reading) hit at incidence cos = |dot| / sqrt(norm2): 0 (dropout) or z + σ(z)·N(0, 1),
  /// σ(z) = σ0 + k·z², quantised (round half up) and positive.
  [[nodiscard]] F4 apply(F4 t, F4 min_t, F4 dot, F4 norm2, std::uint32_t first_pixel) const noexcept {
    const F4 zero = splat4(0.0f);
    const U4 i = U4{first_pixel, first_pixel + 1, first_pixel + 2, first_pixel + 3};
    const U4 ha = fmix32(i * 0x9E3779B1u + key_a), hb = fmix32(i * 0x9E3779B1u + key_b);
    const U4 sum =
        ((ha >> 16) & 0xFFFu) + (hb & 0xFFFu) + ((hb >> 12) & 0xFFFu) + ((hb >> 24) | ((ha >> 28) << 8));
    const F4 normal = (__builtin_convertvector(std::bit_cast<I4>(sum), F4) - 8190.0f) * (1.0f / 2364.8331f);
    // Dropouts: isolated ones everywhere, and more the more grazing the incidence (cos²
    // compared first, so the square root is taken only near grazing).
    F4 p_drop = splat4(dropout);
    const I4 grazing = dot * dot < cos2_start * norm2;
    if (any4(grazing)) {
      alignas(16) float ramp[4], d[4], n2[4];
      std::memcpy(d, &dot, sizeof d);
      std::memcpy(n2, &norm2, sizeof n2);
      for (int l = 0; l < 4; ++l) {
        const float ci = std::abs(d[l]) / std::sqrt(n2[l] + 1e-30f);
        ramp[l] = grazing[l] == 0 ? 0.0f : ci <= cos_end ? 1.0f : (cos_start - ci) * inv_ramp;
      }
      p_drop += load4(ramp);
    }
    const I4 drop = __builtin_convertvector(std::bit_cast<I4>(ha & 0xFFFFu), F4) < p_drop * 65536.0f;
    F4 z = t + (sigma0_m + sigma_per_z2_1pm * t * t) * normal;
    if (inv_quantum > 0.0f) {
      // z ≥ 0 rounds half up by truncation; a negative z truncates to a non-positive value.
      z = __builtin_convertvector(__builtin_convertvector(z * inv_quantum + 0.5f, I4), F4) / inv_quantum;
    }
    return select4((t >= min_t) & ~drop & (z > zero), z, zero);
  }

  float dropout, sigma0_m, sigma_per_z2_1pm, inv_quantum, cos_start, cos_end, inv_ramp, cos2_start;
  std::uint32_t key_a, key_b;
};

/// Writes one packet's lanes (a kTileW × kTileH tile in lane order) into a row-major image of
/// w × h pixels at (u0, v0); lanes past the image's edge are dropped.
template <typename T>
[[gnu::always_inline]] inline void storeTile(const T* lanes, T* image, int w, int h, int u0,
                                             int v0) noexcept {
  const int rows = std::min(kTileH, h - v0);
  const std::size_t row0 =
      static_cast<std::size_t>(v0) * static_cast<std::size_t>(w) + static_cast<std::size_t>(u0);
  if (u0 + kTileW <= w) {
    for (int r = 0; r < rows; ++r) {
      std::memcpy(image + row0 + static_cast<std::size_t>(r) * static_cast<std::size_t>(w),
                  lanes + r * kTileW, sizeof(T) * kTileW);
    }
    return;
  }
  for (int r = 0; r < rows; ++r) {
    for (int col = 0; col < w - u0; ++col) {
      image[row0 + static_cast<std::size_t>(r) * static_cast<std::size_t>(w) +
            static_cast<std::size_t>(col)] = lanes[r * kTileW + col];
    }
  }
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
  c.label_range_m = std::max(c.sensor_range_m, geometry.max_range_m);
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
  T.linear() =
      Eigen::AngleAxisd(pitch_down_deg * kPi / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix() * R0;
  T.translation() = p_B_C;
  return T;
}

struct SimCamera::Impl {
  const Scene* scene = nullptr;
  SimCameraConfig config;
  PinholeIntrinsics depth_k, rgb_k;
  std::string error;
  RTCDevice device = nullptr;
  // Two BVHs over the same triangles: every triangle (a camera outside the room, the top-down
  // view), and every triangle but the room shell's (a camera inside the room, which meets the
  // shell's inner box analytically: the shell's few huge triangles overlap every BVH node
  // and cost a third of the traversal).
  RTCScene full_scene = nullptr;
  RTCScene object_scene = nullptr;
  std::vector<std::uint32_t> full_object, object_object;  // per Embree primitive: scene object
  bool analytic_room = false;
  std::array<float, 3> room_lo{}, room_hi{};  // inner box of the room [m]
  std::array<std::uint16_t, 6> face_label{};  // object + 1 per inner face; 0: open
  // Rays in packet order (tiles of 4×4 pixels, lanes past the image edge masked off):
  // directions in the camera frame with z = 1, so the hit distance t is z-depth.
  struct TileRays {
    std::vector<float> x, y, range_t, min_t;  // range limits along the direction, in t
    std::vector<int> valid;
    std::size_t pixels = 0;
    std::size_t tiles_u = 1;
    int width_px = 0, height_px = 0;
  };
  TileRays depth_rays, rgb_rays;
  // What one packet hit, per lane.
  struct TileHits {
    alignas(64) float t[kLanes];      // hit distance along the direction (z-depth); NaN: nothing
    alignas(64) float dot[kLanes];    // direction · geometric normal (with kIncidence only)
    alignas(64) float norm2[kLanes];  // |direction|² · |normal|² (with kIncidence only)
    std::uint16_t label[kLanes];      // object + 1; 0: nothing
  };
  bool rgb_from_depth = false;         // co-located RGB inside the depth frustum: reuse depth hits
  std::vector<std::uint32_t> rgb_lut;  // RGB pixel → depth pixel (or kNoPixel)
  static constexpr std::uint32_t kNoPixel = 0xFFFFFFFFu;
  std::vector<std::uint32_t> object_pixels;  // per object + 1: RGB pixel count (scratch)
  std::vector<std::uint8_t> object_mask;     // per object + 1: mask index (scratch)
  std::vector<std::uint32_t> candidates;     // objects that may become masks (scratch)
  std::vector<std::uint8_t> scratch_mask;    // previous border iteration (scratch)
  SimCameraStats stats;

  ~Impl() {
    if (object_scene != nullptr) rtcReleaseScene(object_scene);
    if (full_scene != nullptr) rtcReleaseScene(full_scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }

  static void directions(const PinholeIntrinsics& k, double min_range_m, double max_range_m, TileRays& r) {
    const int tiles_u = (k.width_px + kTileW - 1) / kTileW, tiles_v = (k.height_px + kTileH - 1) / kTileH;
    const auto n = static_cast<std::size_t>(tiles_u) * static_cast<std::size_t>(tiles_v) *
                   static_cast<std::size_t>(kLanes);
    r.pixels = static_cast<std::size_t>(k.width_px) * static_cast<std::size_t>(k.height_px);
    r.tiles_u = static_cast<std::size_t>(tiles_u);
    r.width_px = k.width_px;
    r.height_px = k.height_px;
    for (auto* a : {&r.x, &r.y, &r.range_t, &r.min_t}) a->assign(n, 0.0f);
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
          r.range_t[lane] = static_cast<float>(max_range_m / d.norm());  // range limits are Euclidean
          r.min_t[lane] = static_cast<float>(min_range_m / d.norm());
          r.valid[lane] = -1;
        }
      }
    }
  }

  // Builds one BVH of the triangles `keep` selects (every scene triangle when null).
  [[nodiscard]] RTCScene buildBvh(const std::vector<std::uint32_t>* keep,
                                  std::vector<std::uint32_t>& prim_object) {
    const Scene& s = *scene;
    RTCScene bvh = rtcNewScene(device);
    if (bvh == nullptr) return nullptr;
    // SAH with spatial splits: the best tree for a static scene rendered thousands of times.
    rtcSetSceneBuildQuality(bvh, RTC_BUILD_QUALITY_HIGH);
    const std::size_t n = keep != nullptr ? keep->size() : s.triangles.size();
    prim_object.resize(n);
    if (n > 0) {
      RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
          geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), s.vertices_W.size()));
      auto* indices = static_cast<unsigned*>(
          rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), n));
      if (vertices == nullptr || indices == nullptr) {
        rtcReleaseGeometry(geom);
        rtcReleaseScene(bvh);
        return nullptr;
      }
      for (std::size_t i = 0; i < s.vertices_W.size(); ++i) {
        for (int a = 0; a < 3; ++a) vertices[3 * i + static_cast<std::size_t>(a)] = s.vertices_W[i][a];
      }
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t t = keep != nullptr ? (*keep)[i] : i;
        for (std::size_t a = 0; a < 3; ++a) indices[3 * i + a] = s.triangles[t][a];
        prim_object[i] = s.triangle_object[t];
      }
      rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_HIGH);
      rtcCommitGeometry(geom);
      rtcAttachGeometry(bvh, geom);
      rtcReleaseGeometry(geom);
    }
    rtcCommitScene(bvh);
    return bvh;
  }

  // Casts one image of rays from `o` with directions R·dir, one 4×4 packet at a time, and
  // calls sink(first lane, u0, v0, hits) per packet (u0, v0: the tile's first pixel). With
  // kIncidence the hits carry the incidence. The per-lane loops are branch-free so that they
  // vectorise.
  template <bool kIncidence, typename Sink>
  void cast(const TileRays& r, const Eigen::Vector3f& o, const Eigen::Matrix3f& R, Sink&& sink) noexcept {
    const bool inside = analytic_room && o.x() > room_lo[0] && o.y() > room_lo[1] && o.z() > room_lo[2] &&
                        o.x() < room_hi[0] && o.y() < room_hi[1] && o.z() < room_hi[2];
    RTCScene bvh = inside ? object_scene : full_scene;
    const std::uint32_t* prim_object = inside ? object_object.data() : full_object.data();
    const bool any_triangle = !(inside ? object_object : full_object).empty();
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    constexpr float kInf = std::numeric_limits<float>::infinity();
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    alignas(64) RayHitPacket rh;
    alignas(64) int valid[kLanes];
    alignas(64) float t_room[kLanes], nx_room[kLanes], ny_room[kLanes], nz_room[kLanes];
    alignas(64) std::int32_t face[kLanes];
    TileHits hits;
    for (int j = 0; j < kLanes; ++j) {
      rh.ray.org_x[j] = o.x();
      rh.ray.org_y[j] = o.y();
      rh.ray.org_z[j] = o.z();
      rh.ray.time[j] = 0.0f;
      rh.ray.mask[j] = 0xFFFFFFFFu;
      rh.ray.id[j] = 0;
      rh.ray.flags[j] = 0;
      t_room[j] = kInf;
      nx_room[j] = ny_room[j] = nz_room[j] = 0.0f;
      face[j] = 0;
      hits.dot[j] = 1.0f;
      hits.norm2[j] = 1.0f;
    }
    const float r00 = R(0, 0), r01 = R(0, 1), r02 = R(0, 2), r10 = R(1, 0), r11 = R(1, 1), r12 = R(1, 2),
                r20 = R(2, 0), r21 = R(2, 1), r22 = R(2, 2);
    // The room's inner faces relative to the origin; an open face adds +inf (no hit).
    const float hx = room_hi[0] - o.x(), hy = room_hi[1] - o.y(), hz = room_hi[2] - o.z();
    const float lx = room_lo[0] - o.x(), ly = room_lo[1] - o.y(), lz = room_lo[2] - o.z();
    float open[6];
    for (std::size_t f = 0; f < 6; ++f) open[f] = face_label[f] == 0 ? kInf : 0.0f;
    const std::size_t lanes = r.x.size();
    const F4 inf4 = splat4(kInf), zero4 = splat4(0.0f), one4 = splat4(1.0f);
    const I4 invalid4 = splatI4(static_cast<std::int32_t>(RTC_INVALID_GEOMETRY_ID));
    for (std::size_t base = 0, tile = 0; base < lanes; base += kLanes, ++tile) {
      const float* x = r.x.data() + base;
      const float* y = r.y.data() + base;
      const float* range = r.range_t.data() + base;
      std::memcpy(valid, r.valid.data() + base, sizeof valid);
      for (int q = 0; q < kLanes; q += 4) {
        const F4 xq = load4(x + q), yq = load4(y + q);
        const F4 dx = r00 * xq + r01 * yq + r02, dy = r10 * xq + r11 * yq + r12,
                 dz = r20 * xq + r21 * yq + r22;
        store4(rh.ray.dir_x + q, dx);
        store4(rh.ray.dir_y + q, dy);
        store4(rh.ray.dir_z + q, dz);
        store4(rh.ray.tnear + q, zero4);
        storeI4(rh.hit.geomID + q, invalid4);
        F4 tf = load4(range + q);
        if (inside) {
          // Exit of the room's inner box: the nearest of the three faces the direction points at.
          const I4 px = dx > zero4, py = dy > zero4, pz = dz > zero4;
          const F4 tx = select4(dx == zero4, inf4, select4(px, splat4(hx), splat4(lx)) / dx);
          const F4 ty = select4(dy == zero4, inf4, select4(py, splat4(hy), splat4(ly)) / dy);
          const F4 tz = select4(dz == zero4, inf4, select4(pz, splat4(hz), splat4(lz)) / dz);
          const I4 xf = (tx <= ty) & (tx <= tz);
          const I4 yf = ~xf & (ty <= tz);
          const I4 zf = ~xf & ~yf;
          const F4 pen = select4(xf, select4(px, splat4(open[1]), splat4(open[0])),
                                 select4(yf, select4(py, splat4(open[3]), splat4(open[2])),
                                         select4(pz, splat4(open[5]), splat4(open[4]))));
          const F4 t = select4(xf, tx, select4(yf, ty, tz)) + pen;
          const I4 f = selectI4(
              xf, selectI4(px, splatI4(1), splatI4(0)),
              selectI4(yf, selectI4(py, splatI4(3), splatI4(2)), selectI4(pz, splatI4(5), splatI4(4))));
          storeI4(face + q, f);
          store4(t_room + q, t);
          store4(nx_room + q, select4(xf, one4, zero4));
          store4(ny_room + q, select4(yf, one4, zero4));
          store4(nz_room + q, select4(zf, one4, zero4));
          tf = select4(t < tf, t, tf);  // std::min(tf, t)
        }
        store4(rh.ray.tfar + q, tf);
      }
      if (any_triangle) intersectPacket(valid, bvh, &context, &rh);
      for (int q = 0; q < kLanes; q += 4) {
        const I4 hit = loadI4(rh.hit.geomID + q) != invalid4;
        const F4 tr = load4(t_room + q);
        const I4 room_hit = tr <= load4(range + q);  // only inside: the room shell's inner face
        store4(hits.t + q, select4(hit, load4(rh.ray.tfar + q), select4(room_hit, tr, splat4(kNaN))));
        if constexpr (kIncidence) {
          const F4 dx = load4(rh.ray.dir_x + q), dy = load4(rh.ray.dir_y + q), dz = load4(rh.ray.dir_z + q);
          const F4 nx = select4(hit, load4(rh.hit.Ng_x + q), load4(nx_room + q));
          const F4 ny = select4(hit, load4(rh.hit.Ng_y + q), load4(ny_room + q));
          const F4 nz = select4(hit, load4(rh.hit.Ng_z + q), load4(nz_room + q));
          store4(hits.dot + q, dx * nx + dy * ny + dz * nz);
          store4(hits.norm2 + q, (dx * dx + dy * dy + dz * dz) * (nx * nx + ny * ny + nz * nz));
        }
      }
      for (int j = 0; j < kLanes; ++j) {
        const bool hit = rh.hit.geomID[j] != RTC_INVALID_GEOMETRY_ID;
        hits.label[j] = hit ? static_cast<std::uint16_t>(prim_object[rh.hit.primID[j]] + 1)
                        : t_room[j] <= range[j] ? face_label[static_cast<std::size_t>(face[j])]
                                                : std::uint16_t{0};
      }
      const auto tu = static_cast<int>(tile % r.tiles_u), tv = static_cast<int>(tile / r.tiles_u);
      sink(base, tu * kTileW, tv * kTileH, static_cast<const TileHits&>(hits));
    }
  }

  void buildMasks(SimFrame& frame) noexcept;
};

SimCamera::SimCamera(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}
SimCamera::~SimCamera() = default;

Result<std::unique_ptr<SimCamera>, std::string> SimCamera::create(const Scene& scene,
                                                                  const SimCameraConfig& config) {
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
  const double depth_range_m = std::max(config.sensor_range_m, g.max_range_m);
  Impl::directions(impl->depth_k, g.min_range_m, depth_range_m, impl->depth_rays);
  // A co-located RGB camera whose frustum lies inside the depth frustum sees what the depth
  // rays hit: its labels come from the nearest depth ray instead of a second cast.
  impl->rgb_from_depth = config.T_C_RGB.isApprox(Eigen::Isometry3d::Identity(), 1e-12) &&
                         config.label_range_m == depth_range_m && g.rgb_hfov_deg <= g.depth_hfov_deg &&
                         g.rgb_vfov_deg <= g.depth_vfov_deg;
  if (impl->rgb_from_depth) {
    const PinholeIntrinsics& rk = impl->rgb_k;
    const PinholeIntrinsics& dk = impl->depth_k;
    impl->rgb_lut.assign(static_cast<std::size_t>(rk.width_px) * static_cast<std::size_t>(rk.height_px),
                         Impl::kNoPixel);
    for (int v = 0; v < rk.height_px; ++v) {
      for (int u = 0; u < rk.width_px; ++u) {
        const double x = (u - rk.cx_px) / rk.fx_px, y = (v - rk.cy_px) / rk.fy_px;
        const long du = std::lround(dk.fx_px * x + dk.cx_px), dv = std::lround(dk.fy_px * y + dk.cy_px);
        if (du < 0 || dv < 0 || du >= dk.width_px || dv >= dk.height_px) continue;
        impl->rgb_lut[static_cast<std::size_t>(v * rk.width_px + u)] =
            static_cast<std::uint32_t>(dv * dk.width_px + du);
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
  impl->full_scene = impl->buildBvh(nullptr, impl->full_object);
  if (impl->full_scene == nullptr || !impl->error.empty()) return Err{"Embree: " + impl->error};
  // The analytic room needs the shell scene.cpp builds: objects [0, room_shell_objects) with
  // one object per inner face of room_W.
  const bool shell =
      scene.room_shell_objects > 0 && scene.room_shell_objects <= scene.objects.size() &&
      std::all_of(scene.room_face_object.begin(), scene.room_face_object.end(),
                  [&](std::uint32_t o) { return o == Scene::kNoObject || o < scene.room_shell_objects; });
  if (config.analytic_room && shell) {
    std::vector<std::uint32_t> keep;
    keep.reserve(scene.triangles.size());
    for (std::uint32_t t = 0; t < scene.triangles.size(); ++t) {
      if (scene.triangle_object[t] >= scene.room_shell_objects) keep.push_back(t);
    }
    impl->object_scene = impl->buildBvh(&keep, impl->object_object);
    if (impl->object_scene == nullptr || !impl->error.empty()) return Err{"Embree: " + impl->error};
    for (int a = 0; a < 3; ++a) {
      impl->room_lo[static_cast<std::size_t>(a)] = static_cast<float>(scene.room_W.min()[a]);
      impl->room_hi[static_cast<std::size_t>(a)] = static_cast<float>(scene.room_W.max()[a]);
    }
    for (std::size_t f = 0; f < 6; ++f) {
      const std::uint32_t o = scene.room_face_object[f];
      impl->face_label[f] = o == Scene::kNoObject ? std::uint16_t{0} : static_cast<std::uint16_t>(o + 1);
    }
    impl->analytic_room = true;
  }

  impl->object_pixels.assign(scene.objects.size() + 1, 0);
  impl->object_mask.assign(scene.objects.size() + 1, kNoMask);
  impl->candidates.reserve(scene.objects.size());
  impl->scratch_mask.assign(
      static_cast<std::size_t>(config.rgb_width_px) * static_cast<std::size_t>(config.rgb_height_px),
      kNoMask);
  return std::unique_ptr<SimCamera>(new SimCamera(std::move(impl)));
}

SimFrame SimCamera::makeFrame() const {
  SimFrame f;
  const std::size_t nd = impl_->depth_rays.pixels;
  const auto nr =
      static_cast<std::size_t>(impl_->rgb_k.width_px) * static_cast<std::size_t>(impl_->rgb_k.height_px);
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
  const std::size_t nr =
      static_cast<std::size_t>(m.rgb_k.width_px) * static_cast<std::size_t>(m.rgb_k.height_px);
  if (frame.depth_m.size() != nd || frame.depth_true_m.size() != nd || frame.depth_object.size() != nd ||
      frame.rgb_object.size() != nr || frame.mask_index.size() != nr) {
    return {StatusCode::kInvalidArgument, "frame not made by this camera"};
  }
  const SimCameraConfig& c = m.config;
  float* depth = frame.depth_m.data();
  float* truth = frame.depth_true_m.data();
  std::uint16_t* objects = frame.depth_object.data();
  const Impl::TileRays& dr = m.depth_rays;
  const Eigen::Vector3f o_W = T_W_C.translation().cast<float>();
  const Eigen::Matrix3f R_W_C = T_W_C.linear().cast<float>();

  // Depth: one pass, the noise drawn as each packet comes back. Per tile row of four lanes:
  // the true depth (NaN: beyond range or nothing there → 0) and the reading.
  const int w = dr.width_px, h = dr.height_px;
  static_assert(kTileW == 4, "one group of four lanes per tile row");
  const auto depthSink = [&](auto&& reading) noexcept {
    return [&, reading](std::size_t base, int u0, int v0, const Impl::TileHits& hits) noexcept {
      alignas(64) float dep[kLanes], tru[kLanes];
      const float* min_t = dr.min_t.data() + base;
      for (int q = 0; q < kLanes; q += 4) {
        const F4 t = load4(hits.t + q);
        store4(tru + q, select4(t == t, t, splat4(0.0f)));
        const auto first = static_cast<std::uint32_t>((v0 + q / kTileW) * w + u0);
        store4(dep + q, reading(t, load4(min_t + q), hits, q, first));
      }
      storeTile(dep, depth, w, h, u0, v0);
      storeTile(tru, truth, w, h, u0, v0);
      storeTile(hits.label, objects, w, h, u0, v0);
    };
  };
  if (c.noise.depth == DepthNoise::kRealSense) {
    const DepthNoiseModel noise(c.depth_noise, streamKey(c.seed, kStreamDepthNoise, frame.frame_index));
    m.cast<true>(
        dr, o_W, R_W_C,
        depthSink([&noise](F4 t, F4 min_t, const Impl::TileHits& hits, int q, std::uint32_t first) noexcept {
          return noise.apply(t, min_t, load4(hits.dot + q), load4(hits.norm2 + q), first);
        }));
  } else {
    m.cast<false>(dr, o_W, R_W_C,
                  depthSink([](F4 t, F4 min_t, const Impl::TileHits&, int, std::uint32_t) noexcept {
                    return select4(t >= min_t, t, splat4(0.0f));
                  }));
  }

  std::uint16_t* rgb = frame.rgb_object.data();
  if (m.rgb_from_depth) {
    const std::uint32_t* lut = m.rgb_lut.data();
    for (std::size_t i = 0; i < nr; ++i)
      rgb[i] = lut[i] == Impl::kNoPixel ? std::uint16_t{0} : objects[lut[i]];
  } else {
    const Eigen::Isometry3d T_W_RGB = T_W_C * c.T_C_RGB;
    const Impl::TileRays& rr = m.rgb_rays;
    m.cast<false>(rr, T_W_RGB.translation().cast<float>(), T_W_RGB.linear().cast<float>(),
                  [&](std::size_t, int u0, int v0, const Impl::TileHits& hits) noexcept {
                    storeTile(hits.label, rgb, rr.width_px, rr.height_px, u0, v0);
                  });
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
  {  // Counted by runs: neighbouring pixels mostly see the same object.
    std::uint16_t run_object = 0;
    std::uint32_t run = 0;
    for (const std::uint16_t o : frame.rgb_object) {
      if (o != run_object) {
        object_pixels[run_object] += run;
        run_object = o;
        run = 0;
      }
      ++run;
    }
    object_pixels[run_object] += run;
  }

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
        const auto other =
            1 + static_cast<int>(hashUniform(c.seed, kStreamFlipClass, key) * (kClassCount - 2));
        det.class_id = static_cast<ClassId>(other >= obj.class_id ? other + 1 : other);
      }
      det.score = static_cast<float>(
          std::clamp(sn.score_mean + sn.score_sigma * hashNormal(c.seed, kStreamScore, key), 0.05, 1.0));
      const int span = 2 * sn.border_px + 1;
      border[k] = std::min(sn.border_px,
                           static_cast<int>(hashUniform(c.seed, kStreamBorder, key) * span) - sn.border_px);
      max_border = std::max(max_border, std::abs(border[k]));
    }
  }
  const int w = rgb_k.width_px, h = rgb_k.height_px;
  const auto W = static_cast<std::size_t>(w);
  int u_lo = w, u_hi = -1, v_lo = h, v_hi = -1;  // bounds of every mask, for the border passes
  for (int v = 0; v < h; ++v) {
    const std::uint16_t* objects = frame.rgb_object.data() + static_cast<std::size_t>(v) * W;
    std::uint8_t* row = frame.mask_index.data() + static_cast<std::size_t>(v) * W;
    std::uint8_t all = kNoMask;  // kNoMask = 0xFF: the AND of a row stays 0xFF only without masks
    for (std::size_t u = 0; u < W; ++u) {
      const std::uint8_t mi = object_mask[objects[u]];
      row[u] = mi;
      all = static_cast<std::uint8_t>(all & mi);
    }
    if (all == kNoMask || max_border == 0) continue;
    int first = 0, last = w - 1;
    while (row[first] == kNoMask) ++first;
    while (row[last] == kNoMask) --last;
    u_lo = std::min(u_lo, first);
    u_hi = std::max(u_hi, last);
    v_lo = std::min(v_lo, v);
    v_hi = v;
  }
  if (u_hi < 0) return;
  u_lo = std::max(0, u_lo - max_border);
  v_lo = std::max(0, v_lo - max_border);
  u_hi = std::min(w - 1, u_hi + max_border);
  v_hi = std::min(h - 1, v_hi + max_border);

  // Borders: one pixel per pass, 4-neighbourhood; erosion into no-mask, dilation only into
  // pixels no mask covers. A pixel whose four neighbours equal it never changes: interior
  // runs of 8 such pixels are skipped with five 8-byte compares.
  const auto load8 = [](const std::uint8_t* p) noexcept {
    std::uint64_t x;
    std::memcpy(&x, p, sizeof x);
    return x;
  };
  const int copy_lo = std::max(0, v_lo - 1), copy_hi = std::min(h - 1, v_hi + 1);
  for (int step = 1; step <= max_border; ++step) {
    const std::size_t first_copied = static_cast<std::size_t>(copy_lo) * W;
    std::memcpy(scratch_mask.data() + first_copied, frame.mask_index.data() + first_copied,
                static_cast<std::size_t>(copy_hi - copy_lo + 1) * W);
    const std::uint8_t* in = scratch_mask.data();
    std::uint8_t* out = frame.mask_index.data();
    for (int v = v_lo; v <= v_hi; ++v) {
      const bool inner_row = v > 0 && v + 1 < h;
      for (int u = u_lo; u <= u_hi; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * W + static_cast<std::size_t>(u);
        if (inner_row && u > 0 && u + 9 <= w) {
          const std::uint64_t here = load8(in + i);
          if (here == load8(in + i - 1) && here == load8(in + i + 1) && here == load8(in + i - W) &&
              here == load8(in + i + W)) {
            u += 7;
            continue;
          }
        }
        const std::uint8_t self = in[i];
        const std::uint8_t nb[4] = {u > 0 ? in[i - 1] : self, u + 1 < w ? in[i + 1] : self,
                                    v > 0 ? in[i - W] : self, v + 1 < h ? in[i + W] : self};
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

void SimCamera::renderTopDown(double m_per_px, std::vector<float>& height_m,
                              std::vector<std::uint16_t>& object, int& width_px, int& height_px) const {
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
        rtcIntersect1(m.full_scene, &context, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) break;
        const std::uint32_t hit_object = m.scene->triangle_object[rh.hit.primID];
        if (m.scene->objects[hit_object].name == "ceiling") {
          tnear = rh.ray.tfar + 1e-4f;
          continue;
        }
        const auto i =
            static_cast<std::size_t>(r) * static_cast<std::size_t>(width_px) + static_cast<std::size_t>(col);
        height_m[i] = top - rh.ray.tfar;
        object[i] = static_cast<std::uint16_t>(hit_object + 1);
        break;
      }
    }
  }
}

const PinholeIntrinsics& SimCamera::depthIntrinsics() const noexcept {
  return impl_->depth_k;
}
const PinholeIntrinsics& SimCamera::rgbIntrinsics() const noexcept {
  return impl_->rgb_k;
}
const SimCameraConfig& SimCamera::config() const noexcept {
  return impl_->config;
}
const SimCameraStats& SimCamera::stats() const noexcept {
  return impl_->stats;
}

}  // namespace snbv::sim
