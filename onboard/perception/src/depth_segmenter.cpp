// The only translation unit of snbv_perception that includes OpenCV.
#include "snbv/perception/depth_segmenter.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "snbv/perception/frame_checks.hpp"

namespace snbv {

namespace {

constexpr std::uint8_t kDepthEdge = 1;
constexpr std::uint8_t kConcaveEdge = 2;

/// Neighbouring readings belong to different surfaces (Furrer et al. 2018's depth
/// discontinuity): the jump exceeds `ratio` of the nearer depth.
inline bool depthJump(float za, float zb, float ratio) noexcept {
  return std::abs(za - zb) > ratio * std::min(za, zb);
}

struct Vec3 {
  float x, y, z;
};
inline Vec3 sub(const float* a, const float* b) noexcept { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 sub(const Vec3& a, const float* b) noexcept { return {a.x - b[0], a.y - b[1], a.z - b[2]}; }
inline Vec3 cross(const Vec3& a, const Vec3& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float dot(const Vec3& a, const float* b) noexcept { return a.x * b[0] + a.y * b[1] + a.z * b[2]; }
inline float dot(const Vec3& a, float x, float y, float z) noexcept { return a.x * x + a.y * y + a.z * z; }
inline float dot3(const float* a, const float* b) noexcept { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

struct DepthSegmenter::Impl {
  Impl(const CameraConfig& camera_config, const DepthSegmentationConfig& seg_config)
      : camera(camera_config),
        config(seg_config),
        w(camera_config.depth_width_px),
        h(camera_config.depth_height_px),
        z(h, w, CV_32F, cv::Scalar(0)),
        points(h, w, CV_32FC3, cv::Scalar(0, 0, 0)),
        normals(h, w, CV_32FC3, cv::Scalar(0, 0, 0)),
        smoothed(h, w, CV_32FC3, cv::Scalar(0, 0, 0)),
        scratch(h, w, CV_32FC3, cv::Scalar(0, 0, 0)),
        edges(h, w, CV_8U, cv::Scalar(0)),
        free_mask(h, w, CV_8U, cv::Scalar(0)),
        components(h, w, CV_32S, cv::Scalar(0)),
        segment(h, w, CV_32S, cv::Scalar(0)),
        // A 4-connected labelling of w×h pixels has at most ⌈w·h/2⌉ components + background.
        area(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) / 2 + 2, 0),
        remap(area.size(), 0),
        ray_x(static_cast<std::size_t>(w), 0.0f),
        ray_y(static_cast<std::size_t>(h), 0.0f),
        cos_concave(static_cast<float>(std::cos(seg_config.concave_edge_angle_deg * std::numbers::pi / 180.0))) {
    assert(w >= 16 && h >= 16);
    assert(config.normal_smoothing_px % 2 == 1);
  }

  void run(const DepthImage& depth);
  void cleanDepth(const float* in);
  void backProject(const PinholeIntrinsics& k);
  void markDepthEdges();
  void computeNormals();
  void smoothNormals();
  void markConcaveEdges();
  void label();
  void grow();

  [[nodiscard]] std::size_t idx(int u, int v) const noexcept {
    return static_cast<std::size_t>(v) * static_cast<std::size_t>(w) + static_cast<std::size_t>(u);
  }

  CameraConfig camera;
  DepthSegmentationConfig config;
  int w;
  int h;
  cv::Mat z;           // CV_32F, 0 where invalid
  cv::Mat points;      // CV_32FC3, p = z · K⁻¹ (u, v, 1), camera frame C (m)
  cv::Mat normals;     // CV_32FC3, raw unit normals (0 where undefined)
  cv::Mat smoothed;    // CV_32FC3, box-averaged, renormalised
  cv::Mat scratch;     // CV_32FC3, the horizontal pass of the average
  cv::Mat edges;       // CV_8U, kDepthEdge | kConcaveEdge
  cv::Mat free_mask;   // CV_8U, 255 = valid and no edge (connected-components input)
  cv::Mat components;  // CV_32S, OpenCV's component labels
  cv::Mat segment;     // CV_32S, final segment ids
  std::vector<std::int32_t> area;
  std::vector<std::int32_t> remap;
  std::vector<float> ray_x;
  std::vector<float> ray_y;
  float cos_concave;
  const float* final_normals = nullptr;
  int segment_count = 0;
  bool has_result = false;
  SegmentationFrameStats frame;
  SegmentationStats stats;
};

void DepthSegmenter::Impl::cleanDepth(const float* in) {
  auto* out = z.ptr<float>();
  const auto min_z = static_cast<float>(camera.min_range_m);
  const auto max_z = static_cast<float>(camera.max_range_m);
  std::uint32_t invalid = 0;
  const std::size_t n = idx(0, h);
  for (std::size_t i = 0; i < n; ++i) {
    const float d = in[i];
    // NaN fails every comparison; +Inf fails d <= max_z.
    const bool ok = d > 0.0f && d >= min_z && d <= max_z;
    out[i] = ok ? d : 0.0f;
    invalid += ok ? 0u : 1u;
  }
  frame.invalid_depth_px = invalid;
}

void DepthSegmenter::Impl::backProject(const PinholeIntrinsics& k) {
  for (int u = 0; u < w; ++u) ray_x[static_cast<std::size_t>(u)] = static_cast<float>((u - k.cx_px) / k.fx_px);
  for (int v = 0; v < h; ++v) ray_y[static_cast<std::size_t>(v)] = static_cast<float>((v - k.cy_px) / k.fy_px);
  const auto* zp = z.ptr<float>();
  auto* p = points.ptr<float>();
  for (int v = 0; v < h; ++v) {
    const float ry = ray_y[static_cast<std::size_t>(v)];
    for (int u = 0; u < w; ++u) {
      const std::size_t i = idx(u, v);
      const float d = zp[i];
      p[3 * i + 0] = ray_x[static_cast<std::size_t>(u)] * d;
      p[3 * i + 1] = ry * d;
      p[3 * i + 2] = d;
    }
  }
}

void DepthSegmenter::Impl::markDepthEdges() {
  const auto* zp = z.ptr<float>();
  auto* e = edges.ptr<std::uint8_t>();
  std::fill(e, e + idx(0, h), std::uint8_t{0});
  const auto r = static_cast<float>(config.depth_discontinuity_ratio);
  // Each unordered pair once: right, down-left, down, down-right; both sides get marked.
  constexpr int kDu[4] = {1, -1, 0, 1};
  constexpr int kDv[4] = {0, 1, 1, 1};
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = idx(u, v);
      const float zi = zp[i];
      if (zi == 0.0f) continue;
      for (int k = 0; k < 4; ++k) {
        const int uj = u + kDu[k];
        const int vj = v + kDv[k];
        if (uj < 0 || uj >= w || vj >= h) continue;
        const std::size_t j = idx(uj, vj);
        const float zj = zp[j];
        if (zj != 0.0f && depthJump(zi, zj, r)) {
          e[i] = kDepthEdge;
          e[j] = kDepthEdge;
        }
      }
    }
  }
  std::uint32_t count = 0;
  for (std::size_t i = 0; i < idx(0, h); ++i) count += e[i] != 0 ? 1u : 0u;
  frame.depth_edge_px = count;
}

void DepthSegmenter::Impl::computeNormals() {
  const auto* zp = z.ptr<float>();
  const auto* p = points.ptr<float>();
  auto* n = normals.ptr<float>();
  const int s = config.normal_step_px;
  const float r = static_cast<float>(config.depth_discontinuity_ratio) * static_cast<float>(s);
  auto usable = [&](int u, int v, float zi) {
    if (u < 0 || u >= w || v < 0 || v >= h) return false;
    const float zj = zp[idx(u, v)];
    return zj != 0.0f && !depthJump(zi, zj, r);
  };
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = idx(u, v);
      float* ni = n + 3 * i;
      ni[0] = ni[1] = ni[2] = 0.0f;
      const float zi = zp[i];
      if (zi == 0.0f) continue;
      // Central differences where both sides lie on the same surface, one-sided at edges.
      const bool right = usable(u + s, v, zi);
      const bool left = usable(u - s, v, zi);
      const bool down = usable(u, v + s, zi);
      const bool up = usable(u, v - s, zi);
      if (!(right || left) || !(down || up)) continue;
      const float* pr = p + 3 * (right ? idx(u + s, v) : i);
      const float* pl = p + 3 * (left ? idx(u - s, v) : i);
      const float* pd = p + 3 * (down ? idx(u, v + s) : i);
      const float* pu = p + 3 * (up ? idx(u, v - s) : i);
      const Vec3 du = sub(pr, pl);
      const Vec3 dv = sub(pd, pu);
      Vec3 c = cross(dv, du);  // points towards the camera for x right, y down, z forward
      const float len = std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z);
      if (!(len > 0.0f)) continue;
      const float sign = dot(c, p + 3 * i) > 0.0f ? -1.0f : 1.0f;
      ni[0] = sign * c.x / len;
      ni[1] = sign * c.y / len;
      ni[2] = sign * c.z / len;
    }
  }
}

void DepthSegmenter::Impl::smoothNormals() {
  const int k = config.normal_smoothing_px;
  if (k <= 1) {
    final_normals = normals.ptr<float>();
    return;
  }
  // Separable box average that never mixes surfaces: a neighbour at distance d counts only
  // when it lies on the same surface as the centre (no depth jump at step d). A plain box
  // filter would blend normals across depth edges and fake concave folds beside them.
  const int radius = k / 2;
  const auto* zp = z.ptr<float>();
  const auto r = static_cast<float>(config.depth_discontinuity_ratio);
  auto pass = [&](const float* src, float* dst, int step_u, int step_v) {
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const std::size_t i = idx(u, v);
        float* di = dst + 3 * i;
        di[0] = di[1] = di[2] = 0.0f;
        const float zi = zp[i];
        if (zi == 0.0f) continue;
        for (int d = -radius; d <= radius; ++d) {
          const int uj = u + d * step_u;
          const int vj = v + d * step_v;
          if (uj < 0 || uj >= w || vj < 0 || vj >= h) continue;
          const std::size_t j = idx(uj, vj);
          const float zj = zp[j];
          if (zj == 0.0f || depthJump(zi, zj, r * static_cast<float>(std::abs(d)))) continue;
          di[0] += src[3 * j + 0];
          di[1] += src[3 * j + 1];
          di[2] += src[3 * j + 2];
        }
      }
    }
  };
  pass(normals.ptr<float>(), scratch.ptr<float>(), 1, 0);
  pass(scratch.ptr<float>(), smoothed.ptr<float>(), 0, 1);
  const auto* raw = normals.ptr<float>();
  auto* sm = smoothed.ptr<float>();
  for (std::size_t i = 0; i < idx(0, h); ++i) {
    float* si = sm + 3 * i;
    const float* ri = raw + 3 * i;
    const float len = std::sqrt(dot3(si, si));
    const bool defined = (ri[0] != 0.0f || ri[1] != 0.0f || ri[2] != 0.0f) && len > 1e-6f;
    const float inv = defined ? 1.0f / len : 0.0f;
    si[0] *= inv;
    si[1] *= inv;
    si[2] *= inv;
  }
  final_normals = sm;
}

void DepthSegmenter::Impl::markConcaveEdges() {
  const auto* zp = z.ptr<float>();
  const auto* p = points.ptr<float>();
  const float* n = final_normals;
  auto* e = edges.ptr<std::uint8_t>();
  const int s = config.convexity_step_px;
  const float r = static_cast<float>(config.depth_discontinuity_ratio) * static_cast<float>(s);
  const auto tol = static_cast<float>(config.concavity_tolerance);
  constexpr int kDu[8] = {1, 1, 0, -1, -1, -1, 0, 1};
  constexpr int kDv[8] = {0, 1, 1, 1, 0, -1, -1, -1};
  std::uint32_t count = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = idx(u, v);
      const float zi = zp[i];
      if (zi == 0.0f || e[i] != 0) continue;
      const float* ni = n + 3 * i;
      if (ni[0] == 0.0f && ni[1] == 0.0f && ni[2] == 0.0f) continue;
      const float* pi = p + 3 * i;
      for (int k = 0; k < 8; ++k) {
        const int uj = u + s * kDu[k];
        const int vj = v + s * kDv[k];
        if (uj < 0 || uj >= w || vj < 0 || vj >= h) continue;
        const std::size_t j = idx(uj, vj);
        const float zj = zp[j];
        if (zj == 0.0f || depthJump(zi, zj, r)) continue;
        const float* nj = n + 3 * j;
        if (nj[0] == 0.0f && nj[1] == 0.0f && nj[2] == 0.0f) continue;
        const Vec3 d = sub(p + 3 * j, pi);
        const Vec3 dn = sub(Vec3{nj[0], nj[1], nj[2]}, ni);
        const float d_len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
        const float dn_len = std::sqrt(dn.x * dn.x + dn.y * dn.y + dn.z * dn.z);
        // Convexity as in Furrer et al. 2018 / Stein et al. 2014: the fold between i and j
        // is concave when the normals turn towards each other, (n_j − n_i)·(p_j − p_i) < 0;
        // there the normals' agreement n_i·n_j is the convexity measure. This form is
        // symmetric in i, j and keeps its sign when smoothing blends normals across a fold.
        if (dot(dn, d.x, d.y, d.z) < -tol * d_len * dn_len && dot3(ni, nj) < cos_concave) {
          e[i] = kConcaveEdge;
          ++count;
          break;
        }
      }
    }
  }
  frame.concave_edge_px = count;
}

void DepthSegmenter::Impl::label() {
  const auto* zp = z.ptr<float>();
  const auto* e = edges.ptr<std::uint8_t>();
  auto* f = free_mask.ptr<std::uint8_t>();
  const std::size_t n = idx(0, h);
  for (std::size_t i = 0; i < n; ++i) f[i] = (zp[i] != 0.0f && e[i] == 0) ? 255 : 0;
  const int labels = cv::connectedComponents(free_mask, components, 4, CV_32S);
  assert(labels >= 1 && static_cast<std::size_t>(labels) <= area.size());
  const auto* c = components.ptr<std::int32_t>();
  std::fill(area.begin(), area.begin() + labels, 0);
  for (std::size_t i = 0; i < n; ++i) ++area[static_cast<std::size_t>(c[i])];
  int next = 0;
  frame.segments_small = 0;
  frame.segments_over_capacity = 0;
  remap[0] = kNoSegment;
  for (int l = 1; l < labels; ++l) {
    const auto li = static_cast<std::size_t>(l);
    if (area[li] < config.min_segment_px) {
      remap[li] = kNoSegment;
      ++frame.segments_small;
    } else if (next >= config.max_segments) {
      remap[li] = kNoSegment;
      ++frame.segments_over_capacity;
    } else {
      remap[li] = ++next;
    }
  }
  auto* s = segment.ptr<std::int32_t>();
  for (std::size_t i = 0; i < n; ++i) s[i] = remap[static_cast<std::size_t>(c[i])];
  segment_count = next;
}

void DepthSegmenter::Impl::grow() {
  const auto* zp = z.ptr<float>();
  auto* s = segment.ptr<std::int32_t>();
  const auto r = static_cast<float>(config.depth_discontinuity_ratio);
  const std::size_t n = idx(0, h);
  std::uint32_t grown = 0;
  for (int pass = 0; pass < config.edge_growth_passes; ++pass) {
    std::uint32_t changed = 0;
    // Pixels taken in this pass are stored negated, so growth advances one pixel per pass
    // from every side alike (no bias towards the scan direction).
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const std::size_t i = idx(u, v);
        const float zi = zp[i];
        if (zi == 0.0f || s[i] != kNoSegment) continue;
        std::int32_t best = kNoSegment;
        float best_dz = std::numeric_limits<float>::infinity();
        auto consider = [&](std::size_t j) {
          if (s[j] <= kNoSegment) return;
          const float zj = zp[j];
          const float dz = std::abs(zi - zj);
          if (!depthJump(zi, zj, r) && dz < best_dz) {
            best_dz = dz;
            best = s[j];
          }
        };
        if (u > 0) consider(i - 1);
        if (u + 1 < w) consider(i + 1);
        if (v > 0) consider(i - static_cast<std::size_t>(w));
        if (v + 1 < h) consider(i + static_cast<std::size_t>(w));
        if (best != kNoSegment) {
          s[i] = -best;
          ++changed;
        }
      }
    }
    if (changed == 0) break;
    for (std::size_t i = 0; i < n; ++i) s[i] = s[i] < 0 ? -s[i] : s[i];
    grown += changed;
  }
  std::uint32_t unsegmented = 0;
  for (std::size_t i = 0; i < n; ++i) unsegmented += (zp[i] != 0.0f && s[i] == kNoSegment) ? 1u : 0u;
  frame.grown_px = grown;
  frame.unsegmented_valid_px = unsegmented;
}

void DepthSegmenter::Impl::run(const DepthImage& depth) {
  frame = SegmentationFrameStats{};
  cleanDepth(depth.depth_m);
  backProject(depth.intrinsics);
  markDepthEdges();
  computeNormals();
  smoothNormals();
  markConcaveEdges();
  label();
  grow();
  frame.segments = static_cast<std::uint32_t>(segment_count);
}

int setOpenCvThreads(int threads) noexcept {
  try {
    const int previous = cv::getNumThreads();
    cv::setNumThreads(threads);
    return previous;
  } catch (...) {
    return -1;
  }
}

DepthSegmenter::DepthSegmenter(const CameraConfig& camera, const DepthSegmentationConfig& config)
    : impl_(std::make_unique<Impl>(camera, config)) {}

DepthSegmenter::~DepthSegmenter() = default;

Status DepthSegmenter::segment(const DepthImage& depth) noexcept {
  Impl& m = *impl_;
  if (depth.depth_m == nullptr) {
    ++m.stats.rejected_frames;
    return {StatusCode::kInvalidArgument, "depth image has no data"};
  }
  if (const Status s = checkIntrinsics(depth.intrinsics, m.w, m.h); !s.isOk()) {
    ++m.stats.rejected_frames;
    return s;
  }
  try {
    m.run(depth);
  } catch (...) {  // cv::Exception or std::bad_alloc from inside OpenCV
    ++m.stats.internal_errors;
    m.has_result = false;
    m.segment_count = 0;
    return {StatusCode::kInternal, "depth segmentation failed inside OpenCV"};
  }
  m.has_result = true;
  ++m.stats.frames;
  m.stats.invalid_depth_px += m.frame.invalid_depth_px;
  m.stats.segments_over_capacity += m.frame.segments_over_capacity;
  return Status::ok();
}

SegmentImage DepthSegmenter::segments() const noexcept {
  const Impl& m = *impl_;
  if (!m.has_result) return SegmentImage{m.w, m.h, nullptr, nullptr, 0};
  return SegmentImage{m.w, m.h, m.segment.ptr<std::int32_t>(), m.z.ptr<float>(), m.segment_count};
}

const SegmentationFrameStats& DepthSegmenter::lastFrame() const noexcept { return impl_->frame; }
const SegmentationStats& DepthSegmenter::stats() const noexcept { return impl_->stats; }
const float* DepthSegmenter::normals() const noexcept {
  return impl_->final_normals != nullptr ? impl_->final_normals : impl_->normals.ptr<float>();
}
int DepthSegmenter::widthPx() const noexcept { return impl_->w; }
int DepthSegmenter::heightPx() const noexcept { return impl_->h; }

}  // namespace snbv
