// The only translation unit of snbv_perception that includes OpenCV.
#include "snbv/perception/depth_segmenter.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "snbv/perception/frame_checks.hpp"

namespace snbv {

// Hot loops mark their buffer pointers __restrict (GCC/Clang): the buffers never overlap,
// and without it every uint8_t store would force the compiler to reload the float inputs.

namespace {

constexpr std::uint8_t kDepthEdge = 1;  // markDepthEdges() relies on the value 1
constexpr std::uint8_t kConcaveEdge = 2;

/// Neighbouring readings belong to different surfaces (Furrer et al. 2018's depth
/// discontinuity): the jump exceeds `ratio` of the nearer depth.
inline bool depthJump(float za, float zb, float ratio) noexcept {
  return std::abs(za - zb) > ratio * std::min(za, zb);
}

struct Vec3 {
  float x, y, z;
};
inline Vec3 sub(const float* a, const float* b) noexcept {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Vec3 sub(const Vec3& a, const float* b) noexcept {
  return {a.x - b[0], a.y - b[1], a.z - b[2]};
}
inline Vec3 cross(const Vec3& a, const Vec3& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float dot(const Vec3& a, const float* b) noexcept {
  return a.x * b[0] + a.y * b[1] + a.z * b[2];
}
inline float dot(const Vec3& a, float x, float y, float z) noexcept {
  return a.x * x + a.y * y + a.z * z;
}
inline float dot3(const float* a, const float* b) noexcept {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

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
        pending(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0u),
        scratch_index(pending.size(), 0u),
        line_prefix(3 * (static_cast<std::size_t>(std::max(w, h)) + 1), 0.0f),
        line_run_start(static_cast<std::size_t>(std::max(w, h)), 0),
        ray_x(static_cast<std::size_t>(w), 0.0f),
        ray_y(static_cast<std::size_t>(h), 0.0f),
        cos_concave(
            static_cast<float>(std::cos(seg_config.concave_edge_angle_deg * std::numbers::pi / 180.0))) {
    assert(w >= 16 && h >= 16);
    assert(config.normal_smoothing_px % 2 == 1);
  }

  void run(const DepthImage& depth);
  void cleanDepth(const float* in);
  void backProject(const PinholeIntrinsics& k);
  void markDepthEdges();
  void computeNormals();
  void smoothNormals();
  void verticalPass(int radius);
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
  std::vector<std::uint32_t> pending;        // grow(): valid pixels still without a segment
  std::vector<std::uint32_t> scratch_index;  // grow(): pixels taken in the current pass
  std::vector<float> line_prefix;            // smoothNormals(): prefix sums along one line
  std::vector<std::int32_t> line_run_start;  // smoothNormals(): first pixel of each one's run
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
  for (int u = 0; u < w; ++u)
    ray_x[static_cast<std::size_t>(u)] = static_cast<float>((u - k.cx_px) / k.fx_px);
  for (int v = 0; v < h; ++v)
    ray_y[static_cast<std::size_t>(v)] = static_cast<float>((v - k.cy_px) / k.fy_px);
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
  const std::size_t n = idx(0, h);
  std::fill(e, e + n, std::uint8_t{0});
  const auto r = static_cast<float>(config.depth_discontinuity_ratio);
  // Segments are 4-connected components, so marking both pixels of every 4-adjacent pair
  // across a jump cuts every path: the four axis directions suffice. One pass per
  // direction over the range where the neighbour exists; each pass marks only the centre,
  // so iterations are independent and the branch-free body vectorises.
  const int kDu[4] = {1, -1, 0, 0};
  const int kDv[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const std::ptrdiff_t offset = static_cast<std::ptrdiff_t>(kDv[k]) * w + kDu[k];
    const int u0 = std::max(0, -kDu[k]);
    const int u1 = std::min(w, w - kDu[k]);
    const int v0 = std::max(0, -kDv[k]);
    const int v1 = std::min(h, h - kDv[k]);
    for (int v = v0; v < v1; ++v) {
      const float* __restrict zr = zp + idx(0, v);
      const float* __restrict zn = zr + offset;
      std::uint8_t* __restrict er = e + idx(0, v);
      for (int u = u0; u < u1; ++u) {
        const float zi = zr[u];
        const float zj = zn[u];
        const bool jump = (zi != 0.0f) & (zj != 0.0f) & (std::abs(zi - zj) > r * std::min(zi, zj));
        er[u] |= static_cast<std::uint8_t>(jump);  // kDepthEdge == 1
      }
    }
  }
  std::uint32_t count = 0;
  for (std::size_t i = 0; i < n; ++i) count += e[i];  // kDepthEdge == 1
  frame.depth_edge_px = count;
}

void DepthSegmenter::Impl::computeNormals() {
  const float* __restrict zp = z.ptr<float>();
  const float* __restrict p = points.ptr<float>();
  float* __restrict n = normals.ptr<float>();
  const int s = config.normal_step_px;
  const float r = static_cast<float>(config.depth_discontinuity_ratio) * static_cast<float>(s);
  const auto row = static_cast<std::ptrdiff_t>(w) * s;
  // Neighbour at `offset` is on the centre's surface (caller checked it is in the image).
  auto same = [&](std::size_t i, std::ptrdiff_t offset, float zi) {
    const float zj = zp[static_cast<std::ptrdiff_t>(i) + offset];
    return zj != 0.0f && !depthJump(zi, zj, r);
  };
  for (int v = 0; v < h; ++v) {
    const bool has_up = v >= s;
    const bool has_down = v + s < h;
    for (int u = 0; u < w; ++u) {
      const std::size_t i = idx(u, v);
      float* ni = n + 3 * i;
      ni[0] = ni[1] = ni[2] = 0.0f;
      const float zi = zp[i];
      if (zi == 0.0f) continue;
      // Central differences where both sides lie on the same surface, one-sided at edges.
      const bool right = u + s < w && same(i, s, zi);
      const bool left = u >= s && same(i, -s, zi);
      const bool down = has_down && same(i, row, zi);
      const bool up = has_up && same(i, -row, zi);
      if (!(right || left) || !(down || up)) continue;
      const float* pi = p + 3 * i;
      const float* pr = right ? pi + 3 * s : pi;
      const float* pl = left ? pi - 3 * s : pi;
      const float* pd = down ? pi + 3 * row : pi;
      const float* pu = up ? pi - 3 * row : pi;
      const Vec3 du = sub(pr, pl);
      const Vec3 dv = sub(pd, pu);
      const Vec3 c = cross(dv, du);  // points towards the camera for x right, y down, z forward
      const float len2 = c.x * c.x + c.y * c.y + c.z * c.z;
      if (!(len2 > 0.0f)) continue;
      // Orient towards the camera: n·p < 0.
      const float inv = (dot(c, pi) > 0.0f ? -1.0f : 1.0f) / std::sqrt(len2);
      ni[0] = c.x * inv;
      ni[1] = c.y * inv;
      ni[2] = c.z * inv;
    }
  }
}

void DepthSegmenter::Impl::smoothNormals() {
  const int k = config.normal_smoothing_px;
  if (k <= 1) {
    final_normals = normals.ptr<float>();
    return;
  }
  // Separable box average that never mixes surfaces: along each row, then each column,
  // the window is clipped to the run of valid pixels without a depth jump between
  // neighbours, and summed from prefix sums (O(1) per pixel). A plain box filter would
  // blend normals across depth edges and fake concave folds beside them.
  const int radius = k / 2;
  const auto* zp = z.ptr<float>();
  const auto r = static_cast<float>(config.depth_discontinuity_ratio);
  auto pass = [&](const float* src, float* dst, std::ptrdiff_t stride, int lines, int len,
                  std::ptrdiff_t line_step) {
    float* prefix = line_prefix.data();
    std::int32_t* run_start = line_run_start.data();
    for (int line = 0; line < lines; ++line) {
      const std::ptrdiff_t base = line * line_step;
      prefix[0] = prefix[1] = prefix[2] = 0.0f;
      float prev_z = 0.0f;
      for (int a = 0; a < len; ++a) {
        const std::ptrdiff_t i = base + a * stride;
        const float zi = zp[i];
        const bool joins = a > 0 && zi != 0.0f && prev_z != 0.0f && !depthJump(zi, prev_z, r);
        run_start[a] = joins ? run_start[a - 1] : a;
        prev_z = zi;
        const auto pa = static_cast<std::size_t>(3 * a);
        prefix[pa + 3] = prefix[pa + 0] + src[3 * i + 0];
        prefix[pa + 4] = prefix[pa + 1] + src[3 * i + 1];
        prefix[pa + 5] = prefix[pa + 2] + src[3 * i + 2];
      }
      // Walk backwards so each pixel knows where its run ends.
      int run_end = len - 1;
      for (int a = len - 1; a >= 0; --a) {
        if (a + 1 < len && run_start[a + 1] != run_start[a]) run_end = a;
        const std::ptrdiff_t i = base + a * stride;
        float* di = dst + 3 * i;
        if (zp[i] == 0.0f) {
          di[0] = di[1] = di[2] = 0.0f;
          continue;
        }
        const auto lo = static_cast<std::size_t>(3 * std::max(a - radius, static_cast<int>(run_start[a])));
        const auto hi = static_cast<std::size_t>(3 * (std::min(a + radius, run_end) + 1));
        di[0] = prefix[hi + 0] - prefix[lo + 0];
        di[1] = prefix[hi + 1] - prefix[lo + 1];
        di[2] = prefix[hi + 2] - prefix[lo + 2];
      }
    }
  };
  pass(normals.ptr<float>(), scratch.ptr<float>(), 1, h, w, w);
  verticalPass(radius);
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

void DepthSegmenter::Impl::verticalPass(int radius) {
  // The column pass of smoothNormals(), in row order (cache-friendly): `scratch` is turned
  // into per-column prefix sums in place, `components` (free until label()) holds each
  // pixel's run start, a line buffer each column's run end.
  const auto* zp = z.ptr<float>();
  const auto r = static_cast<float>(config.depth_discontinuity_ratio);
  float* prefix = scratch.ptr<float>();
  auto* run_start = components.ptr<std::int32_t>();
  const auto W = static_cast<std::size_t>(w);
  for (int v = 0; v < h; ++v) {
    const std::size_t row = idx(0, v);
    for (std::size_t u = 0; u < W; ++u) {
      const std::size_t i = row + u;
      const float zi = zp[i];
      const bool joins = v > 0 && zi != 0.0f && zp[i - W] != 0.0f && !depthJump(zi, zp[i - W], r);
      run_start[i] = joins ? run_start[i - W] : v;
      if (v > 0) {
        prefix[3 * i + 0] += prefix[3 * (i - W) + 0];
        prefix[3 * i + 1] += prefix[3 * (i - W) + 1];
        prefix[3 * i + 2] += prefix[3 * (i - W) + 2];
      }
    }
  }
  std::int32_t* run_end = line_run_start.data();  // reused: one entry per column
  float* out = smoothed.ptr<float>();
  for (int v = h - 1; v >= 0; --v) {
    const std::size_t row = idx(0, v);
    for (std::size_t u = 0; u < W; ++u) {
      const std::size_t i = row + u;
      if (v == h - 1 || run_start[i + W] != run_start[i]) run_end[u] = v;
      float* di = out + 3 * i;
      if (zp[i] == 0.0f) {
        di[0] = di[1] = di[2] = 0.0f;
        continue;
      }
      const int lo = std::max(v - radius, static_cast<int>(run_start[i]));
      const int hi = std::min(v + radius, static_cast<int>(run_end[u]));
      const float* ph = prefix + 3 * (idx(0, hi) + u);
      if (lo == 0) {
        di[0] = ph[0];
        di[1] = ph[1];
        di[2] = ph[2];
      } else {
        const float* pl = prefix + 3 * (idx(0, lo - 1) + u);
        di[0] = ph[0] - pl[0];
        di[1] = ph[1] - pl[1];
        di[2] = ph[2] - pl[2];
      }
    }
  }
}

void DepthSegmenter::Impl::markConcaveEdges() {
  const float* __restrict zp = z.ptr<float>();
  const float* __restrict p = points.ptr<float>();
  const float* __restrict n = final_normals;
  std::uint8_t* __restrict e = edges.ptr<std::uint8_t>();
  const int s = config.convexity_step_px;
  const float r = static_cast<float>(config.depth_discontinuity_ratio) * static_cast<float>(s);
  const auto tol = static_cast<float>(config.concavity_tolerance);
  // The test is symmetric in i and j, so each pair is visited once and both get marked.
  // A fold is a line: it crosses rows or columns, so pairs along the two axes (right,
  // down) find it; together with 4-connected components that is enough to cut along it.
  const int kDu[2] = {s, 0};
  const int kDv[2] = {0, s};
  for (int k = 0; k < 2; ++k) {
    const int du = kDu[k];
    const int dv = kDv[k];
    const std::ptrdiff_t offset = static_cast<std::ptrdiff_t>(dv) * w + du;
    const int u0 = std::max(0, -du);
    const int u1 = std::min(w, w - du);
    for (int v = 0; v + dv < h; ++v) {
      for (int u = u0; u < u1; ++u) {
        const std::size_t i = idx(u, v);
        const auto j = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) + offset);
        const float zi = zp[i];
        const float zj = zp[j];
        if (zi == 0.0f || zj == 0.0f) continue;
        const float* ni = n + 3 * i;
        const float* nj = n + 3 * j;
        // Cheapest rejection first: on smooth surfaces the normals agree.
        if (!(dot3(ni, nj) < cos_concave)) continue;
        if ((ni[0] == 0.0f && ni[1] == 0.0f && ni[2] == 0.0f) ||
            (nj[0] == 0.0f && nj[1] == 0.0f && nj[2] == 0.0f)) {
          continue;
        }
        if ((e[i] | e[j]) & kDepthEdge) continue;
        if (depthJump(zi, zj, r)) continue;
        const Vec3 d = sub(p + 3 * j, p + 3 * i);
        const Vec3 dn = sub(Vec3{nj[0], nj[1], nj[2]}, ni);
        const float d_len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
        const float dn_len = std::sqrt(dn.x * dn.x + dn.y * dn.y + dn.z * dn.z);
        // Convexity as in Furrer et al. 2018 / Stein et al. 2014: the fold between i and j
        // is concave when the normals turn towards each other, (n_j − n_i)·(p_j − p_i) < 0;
        // there the normals' agreement n_i·n_j is the convexity measure. This form is
        // symmetric in i, j and keeps its sign when smoothing blends normals across a fold.
        if (dot(dn, d.x, d.y, d.z) < -tol * d_len * dn_len) {
          e[i] = kConcaveEdge;
          e[j] = kConcaveEdge;
        }
      }
    }
  }
  std::uint32_t count = 0;
  for (std::size_t i = 0; i < idx(0, h); ++i) count += e[i] == kConcaveEdge ? 1u : 0u;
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
  // Only valid pixels without a segment take part: list them once.
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (zp[i] != 0.0f && s[i] == kNoSegment) pending[count++] = static_cast<std::uint32_t>(i);
  }
  std::uint32_t grown = 0;
  for (int pass = 0; pass < config.edge_growth_passes && count > 0; ++pass) {
    // Pixels taken in this pass are stored negated, so growth advances one pixel per pass
    // from every side alike (no bias towards the scan direction).
    std::size_t kept = 0;
    std::size_t taken = count;
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t i = pending[k];
      const int u = static_cast<int>(i % static_cast<std::size_t>(w));
      const int v = static_cast<int>(i / static_cast<std::size_t>(w));
      const float zi = zp[i];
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
        // Taken pixels collect at the end of the list, the rest stay at the front.
        scratch_index[--taken] = static_cast<std::uint32_t>(i);
      } else {
        pending[kept++] = static_cast<std::uint32_t>(i);
      }
    }
    if (taken == count) break;
    for (std::size_t k = taken; k < count; ++k) s[scratch_index[k]] = -s[scratch_index[k]];
    grown += static_cast<std::uint32_t>(count - taken);
    count = kept;
  }
  frame.grown_px = grown;
  frame.unsegmented_valid_px = static_cast<std::uint32_t>(count);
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

const SegmentationFrameStats& DepthSegmenter::lastFrame() const noexcept {
  return impl_->frame;
}
const SegmentationStats& DepthSegmenter::stats() const noexcept {
  return impl_->stats;
}
const float* DepthSegmenter::normals() const noexcept {
  return impl_->final_normals != nullptr ? impl_->final_normals : impl_->normals.ptr<float>();
}
std::size_t DepthSegmenter::bufferBytes() const noexcept {
  const Impl& m = *impl_;
  std::size_t bytes = 0;
  for (const cv::Mat* mat : {&m.z, &m.points, &m.normals, &m.smoothed, &m.scratch, &m.edges, &m.free_mask,
                             &m.components, &m.segment}) {
    bytes += mat->total() * mat->elemSize();
  }
  bytes += (m.area.size() + m.remap.size()) * sizeof(std::int32_t);
  bytes += (m.pending.size() + m.scratch_index.size()) * sizeof(std::uint32_t);
  bytes += m.line_prefix.size() * sizeof(float) + m.line_run_start.size() * sizeof(std::int32_t);
  bytes += (m.ray_x.size() + m.ray_y.size()) * sizeof(float);
  return bytes;
}

int DepthSegmenter::widthPx() const noexcept {
  return impl_->w;
}
int DepthSegmenter::heightPx() const noexcept {
  return impl_->h;
}

}  // namespace snbv
