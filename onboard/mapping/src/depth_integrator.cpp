// The fast integrator: projective over the frustum's blocks (nvblox's scheme, on one
// CPU core). Per frame: one pass over the pixels (counts + per-tile maximum depth), then
// for every block in the frustum's bounding box a cheap cull (frustum planes, then "the
// whole block lies more than τ behind every reading it projects to"), then every voxel
// centre of a surviving block is projected and updated from its pixel.
#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "integration_common.hpp"

namespace snbv::mapping {

namespace {
constexpr int kTileShift = 4;  // 16 × 16 pixel tiles
constexpr int kTile = 1 << kTileShift;
}  // namespace

struct DepthIntegrator::Scratch {
  int tiles_x_max = 0;
  int tiles_y_max = 0;
  std::unique_ptr<float[]> tile_max_m;        // max usable depth per tile, −1 when none
  std::unique_ptr<std::int32_t[]> tile_bits;  // the same as float bit patterns, 0 when none
};

Result<std::unique_ptr<DepthIntegrator>> DepthIntegrator::create(SemanticTsdfMap& map) {
  std::unique_ptr<DepthIntegrator> integrator(new DepthIntegrator(map));
  return integrator;
}

DepthIntegrator::DepthIntegrator(SemanticTsdfMap& map) : map_(map), scratch_(std::make_unique<Scratch>()) {
  const MappingConfig& c = map.config();
  scratch_->tiles_x_max = (c.max_image_width_px + kTile - 1) / kTile;
  scratch_->tiles_y_max = (c.max_image_height_px + kTile - 1) / kTile;
  const std::size_t tiles =
      static_cast<std::size_t>(scratch_->tiles_x_max) * static_cast<std::size_t>(scratch_->tiles_y_max);
  scratch_->tile_max_m = std::make_unique<float[]>(tiles);
  scratch_->tile_bits = std::make_unique<std::int32_t[]>(tiles);
}

DepthIntegrator::~DepthIntegrator() = default;

namespace {

struct Frame {
  const float* depth;
  const LabelImage* labels;
  int width;
  int height;
  float fx, fy, cx, cy;
  float u_max, v_max;  // projected centre must be < these (after +0.5) to hit a pixel
};

// Order in which a cube's voxels are visited: the innermost loop runs along the world
// axis closest to the optical axis, so consecutive voxels project to nearly the same
// pixel and the depth/label reads hit the same cache lines.
struct AxisOrder {
  int outer = 2, mid = 1, inner = 0;
};

// Integrates the S³ voxels of a cube inside a block of N³ voxels. q0: the cube's first
// voxel centre in C; steps[a]: one voxel step along W's axis a, in C; base: linear index
// (x fastest) of the cube's first voxel in the block. Returns the number of TSDF updates.
template <int N, int S>
std::uint64_t integrateCube(const Frame& f, const detail::UpdateParams& p, const float* q0,
                            const float* const* steps, int base, const AxisOrder& order, TsdfVoxel* tsdf,
                            LabelVoxel* lab, BlockHeader& h, FrameReport& report) noexcept {
  constexpr int kStride[3] = {1, N, N * N};
  const float* so = steps[order.outer];
  const float* sm = steps[order.mid];
  const float* si = steps[order.inner];
  const int io = kStride[order.outer], im = kStride[order.mid], ii = kStride[order.inner];
  std::uint64_t updates = 0;
  constexpr float kMinZ = 1e-4f;
  const float tau = p.tau;
  for (int a = 0; a < S; ++a) {
    for (int b = 0; b < S; ++b) {
      const float fa = static_cast<float>(a), fb = static_cast<float>(b);
      float x = q0[0] + fa * so[0] + fb * sm[0];
      float y = q0[1] + fa * so[1] + fb * sm[1];
      float z = q0[2] + fa * so[2] + fb * sm[2];
      int index = base + a * io + b * im;
      for (int c = 0; c < S; ++c, x += si[0], y += si[1], z += si[2], index += ii) {
        if (!(z > kMinZ)) continue;
        const float inv_z = 1.0f / z;
        const float xn = x * inv_z;
        const float yn = y * inv_z;
        const float uf = f.fx * xn + f.cx + 0.5f;
        const float vf = f.fy * yn + f.cy + 0.5f;
        if (!(uf >= 0.0f && vf >= 0.0f && uf < f.u_max && vf < f.v_max)) continue;
        const std::size_t pixel =
            static_cast<std::size_t>(static_cast<int>(vf)) * static_cast<std::size_t>(f.width) +
            static_cast<std::size_t>(static_cast<int>(uf));
        float d = f.depth[pixel];
        if (!detail::depthUsable(d, p)) {
          // A longer reading: free space up to max_range_m, no surface.
          if (!detail::depthClears(d, p) || z > p.max_range_m) continue;
          d = p.max_range_m + tau;  // sdf = τ for every voxel in front of max_range_m
        }
        const float dz_m = d - z;
        // Distance along this voxel's viewing ray: (z_surface − z_voxel) · |p| / z. Where
        // the z gap alone reaches τ the ray distance (≥ the gap) is clamped to τ anyway.
        const float sdf = dz_m >= tau ? tau : dz_m * std::sqrt(1.0f + xn * xn + yn * yn);
        if (sdf < -tau) continue;
        TsdfVoxel& v = tsdf[index];
        const float d_w = std::min(d, p.max_range_m);  // the clearing reading weighs as one at max_range_m
        if (!detail::updateTsdf(v, sdf, 1.0f / (d_w * d_w), p)) continue;
        ++updates;
        if (f.labels != nullptr && sdf < tau) {
          std::uint16_t instance = 0;
          ClassId cls = kBackgroundClass;
          if (detail::pixelLabel(f.labels, pixel, instance, cls, report)) {
            detail::updateLabel(lab[index], h, instance, cls);
            ++report.label_updates;
          }
        }
      }
    }
  }
  return updates;
}

// Conservative test: can any voxel centre of the box p_first + [0, span]·(sx, sy, sz)
// receive an update? False when the box is outside the frustum, or lies more than τ
// behind every reading of the pixels it projects to.
struct Culler {
  const Frame* f;
  const float* tile_max;
  int tiles_x;
  float frame_max;
  float tau;
  float z_far;
  float planes[4][3];

  bool mayUpdate(const float* p_first, const float* sx, const float* sy, const float* sz,
                 float span) const noexcept {
    const float half = 0.5f * span;
    const float c[3] = {p_first[0] + half * (sx[0] + sy[0] + sz[0]),
                        p_first[1] + half * (sx[1] + sy[1] + sz[1]),
                        p_first[2] + half * (sx[2] + sy[2] + sz[2])};
    const float step = std::sqrt(sx[0] * sx[0] + sx[1] * sx[1] + sx[2] * sx[2]);
    const float r = half * step * std::sqrt(3.0f) + 1e-4f;
    if (c[2] + r <= 0.0f || c[2] - r > z_far) return false;
    for (const auto& pl : planes) {
      if (pl[0] * c[0] + pl[1] * c[1] + pl[2] * c[2] < -r) return false;
    }
    float z_min = std::numeric_limits<float>::infinity();
    float u_lo = std::numeric_limits<float>::infinity(), u_hi = -u_lo, v_lo = u_lo, v_hi = -u_lo;
    bool all_in_front = true;
    for (int corner = 0; corner < 8; ++corner) {
      const float ax = (corner & 1) ? span : 0.0f;
      const float ay = (corner & 2) ? span : 0.0f;
      const float az = (corner & 4) ? span : 0.0f;
      const float px = p_first[0] + ax * sx[0] + ay * sy[0] + az * sz[0];
      const float py = p_first[1] + ax * sx[1] + ay * sy[1] + az * sz[1];
      const float pz = p_first[2] + ax * sx[2] + ay * sy[2] + az * sz[2];
      z_min = std::min(z_min, pz);
      if (pz <= 1e-4f) {
        all_in_front = false;
        continue;
      }
      const float u = f->fx * px / pz + f->cx, v = f->fy * py / pz + f->cy;
      u_lo = std::min(u_lo, u);
      u_hi = std::max(u_hi, u);
      v_lo = std::min(v_lo, v);
      v_hi = std::max(v_hi, v);
    }
    float d_max = frame_max;
    if (all_in_front) {
      // Centres project inside the corners' hull; ±1 pixel covers the rounding.
      const int iu0 = std::max(0, static_cast<int>(std::floor(u_lo + 0.5f)) - 1);
      const int iu1 = std::min(f->width - 1, static_cast<int>(std::floor(u_hi + 0.5f)) + 1);
      const int iv0 = std::max(0, static_cast<int>(std::floor(v_lo + 0.5f)) - 1);
      const int iv1 = std::min(f->height - 1, static_cast<int>(std::floor(v_hi + 0.5f)) + 1);
      if (iu0 > iu1 || iv0 > iv1) return false;
      d_max = -1.0f;
      for (int ty = iv0 >> kTileShift; ty <= (iv1 >> kTileShift); ++ty) {
        for (int tx = iu0 >> kTileShift; tx <= (iu1 >> kTileShift); ++tx) {
          d_max = std::max(d_max, tile_max[ty * tiles_x + tx]);
        }
      }
    }
    // sdf = (d − z)·|p|/z with |p|/z ≥ 1: z − d > τ implies sdf < −τ.
    return d_max >= 0.0f && z_min <= d_max + tau;
  }
};

// A block as cubes of 4³ voxels, each culled on its own.
template <int N>
std::uint64_t integrateBlock(const Frame& f, const Culler& cull, const detail::UpdateParams& p,
                             const float* p0, const float* const* steps, const AxisOrder& order,
                             TsdfVoxel* tsdf, LabelVoxel* lab, BlockHeader& h, FrameReport& report) noexcept {
  constexpr int kSub = 4;
  const float* dx = steps[0];
  const float* dy = steps[1];
  const float* dz = steps[2];
  std::uint64_t updates = 0;
  for (int k0 = 0; k0 < N; k0 += kSub) {
    for (int j0 = 0; j0 < N; j0 += kSub) {
      for (int i0 = 0; i0 < N; i0 += kSub) {
        const float fi = static_cast<float>(i0), fj = static_cast<float>(j0), fk = static_cast<float>(k0);
        const float q0[3] = {p0[0] + fi * dx[0] + fj * dy[0] + fk * dz[0],
                             p0[1] + fi * dx[1] + fj * dy[1] + fk * dz[1],
                             p0[2] + fi * dx[2] + fj * dy[2] + fk * dz[2]};
        if (!cull.mayUpdate(q0, dx, dy, dz, static_cast<float>(kSub - 1))) continue;
        updates +=
            integrateCube<N, kSub>(f, p, q0, steps, i0 + N * (j0 + N * k0), order, tsdf, lab, h, report);
      }
    }
  }
  return updates;
}

}  // namespace

Status DepthIntegrator::integrate(const DepthImage& depth, const LabelImage* labels) noexcept {
  const detail::FrameCheck check = detail::checkFrame(depth, labels, map_.config());
  if (check.reject != detail::Reject::kNone) {
    detail::countRejection(counters_, check.reject);
    return check.status;
  }
  last_ = {};
  map_.beginFrame();
  const std::uint32_t frame_no = map_.frameCounter();
  const detail::UpdateParams p = detail::makeParams(map_);
  const detail::CameraPose pose = detail::makePose(depth.T_W_C);
  const PinholeIntrinsics& k = depth.intrinsics;
  Frame f{};
  f.depth = depth.depth_m;
  f.labels = labels;
  f.width = k.width_px;
  f.height = k.height_px;
  f.fx = static_cast<float>(k.fx_px);
  f.fy = static_cast<float>(k.fy_px);
  f.cx = static_cast<float>(k.cx_px);
  f.cy = static_cast<float>(k.cy_px);
  f.u_max = static_cast<float>(k.width_px);
  f.v_max = static_cast<float>(k.height_px);

  // Pass 1: pixel counts and the maximum usable depth per tile.
  const int tiles_x = (f.width + kTile - 1) / kTile;
  const int tiles_y = (f.height + kTile - 1) / kTile;
  float* tile_max = scratch_->tile_max_m.get();
  float frame_max = -1.0f;
  std::uint64_t used = 0;
  // Usable depths are positive finite floats, whose bit patterns order like the values:
  // the per-tile maximum is an integer maximum (0 = no usable pixel), which vectorises.
  std::int32_t* tile_bits = scratch_->tile_bits.get();
  std::fill_n(tile_bits, tiles_x * tiles_y, 0);
  const float d_lo = p.min_range_m, d_hi = p.max_range_m, d_clear = p.clear_limit_m;
  for (int v = 0; v < f.height; ++v) {
    const float* row = f.depth + static_cast<std::size_t>(v) * static_cast<std::size_t>(f.width);
    std::int32_t* trow = tile_bits + (v >> kTileShift) * tiles_x;
    for (int u0 = 0; u0 < f.width; u0 += kTile) {
      const int count = std::min(kTile, f.width - u0);
      std::int32_t m = 0;
      int valid_here = 0;
      if (count == kTile) {
        for (int t = 0; t < kTile; ++t) {
          const float d = row[u0 + t];
          const int ok = static_cast<int>(d >= d_lo) & static_cast<int>(d <= d_hi);
          // A clearing reading reaches max_range_m: the tile's voxels up to it may change.
          const int clears = static_cast<int>(d > d_hi) & static_cast<int>(d <= d_clear);
          const std::int32_t bits = std::bit_cast<std::int32_t>(clears ? d_hi : d);
          m = std::max(m, (ok | clears) ? bits : 0);
          valid_here += ok;
        }
      } else {
        for (int t = 0; t < count; ++t) {
          const float d = row[u0 + t];
          const int ok = static_cast<int>(d >= d_lo) & static_cast<int>(d <= d_hi);
          const int clears = static_cast<int>(d > d_hi) & static_cast<int>(d <= d_clear);
          m = std::max(m, (ok | clears) ? std::bit_cast<std::int32_t>(clears ? d_hi : d) : 0);
          valid_here += ok;
        }
      }
      std::int32_t& t_bits = trow[u0 >> kTileShift];
      t_bits = std::max(t_bits, m);
      used += static_cast<std::uint64_t>(valid_here);
      if (valid_here != count) {
        for (int u = u0; u < u0 + count; ++u) {
          if (!detail::depthUsable(row[u], p)) detail::countPixel(row[u], p, last_);
        }
      }
    }
  }
  for (int t = 0; t < tiles_x * tiles_y; ++t) {
    tile_max[t] = tile_bits[t] == 0 ? -1.0f : std::bit_cast<float>(tile_bits[t]);
  }
  last_.pixels_used = used;
  for (int t = 0; t < tiles_x * tiles_y; ++t) frame_max = std::max(frame_max, tile_max[t]);

  Status result = Status::ok();
  if (frame_max > 0.0f) {
    const float* R = pose.R_CW;
    const float* t_CW = pose.t_CW;
    const float vs = map_.voxelSize();
    const float bs = map_.blockSize();
    const int n = map_.blockVoxels();
    const float tau = p.tau;
    // Frustum side planes through the camera centre, inward normals, for the image edges
    // u = −0.5, u = W − 0.5, v = −0.5, v = H − 0.5.
    const float a_l = (-0.5f - f.cx) / f.fx, a_r = (f.u_max - 0.5f - f.cx) / f.fx;
    const float b_t = (-0.5f - f.cy) / f.fy, b_b = (f.v_max - 0.5f - f.cy) / f.fy;
    Culler cull{&f,
                tile_max,
                tiles_x,
                frame_max,
                tau,
                0.0f,
                {{1.0f, 0.0f, -a_l}, {-1.0f, 0.0f, a_r}, {0.0f, 1.0f, -b_t}, {0.0f, -1.0f, b_b}}};
    for (auto& pl : cull.planes) {
      const float norm = std::sqrt(pl[0] * pl[0] + pl[1] * pl[1] + pl[2] * pl[2]);
      for (float& c : pl) c /= norm;
    }
    // World AABB of the frustum cut at the farthest reading + τ.
    const float z_far = frame_max + tau;
    cull.z_far = z_far;
    Eigen::Vector3f lo = pose.origin_W, hi = pose.origin_W;
    const float corner_x[2] = {a_l, a_r}, corner_y[2] = {b_t, b_b};
    for (float cxn : corner_x) {
      for (float cyn : corner_y) {
        // Points with z ≤ z_far along this edge ray, stretched by τ sideways for safety.
        const Eigen::Vector3f c_W =
            pose.R_WC * Eigen::Vector3f(cxn * z_far, cyn * z_far, z_far) + pose.origin_W;
        lo = lo.cwiseMin(c_W);
        hi = hi.cwiseMax(c_W);
      }
    }
    lo.array() -= tau;
    hi.array() += tau;
    const auto blockFloor = [bs](float x) { return static_cast<int>(std::floor(x / bs)); };
    const int bx0 = blockFloor(lo.x()), bx1 = blockFloor(hi.x());
    const int by0 = blockFloor(lo.y()), by1 = blockFloor(hi.y());
    const int bz0 = blockFloor(lo.z()), bz1 = blockFloor(hi.z());
    const float step_x[3] = {R[0] * vs, R[3] * vs, R[6] * vs};
    const float step_y[3] = {R[1] * vs, R[4] * vs, R[7] * vs};
    const float step_z[3] = {R[2] * vs, R[5] * vs, R[8] * vs};
    const float span = static_cast<float>(n - 1);
    const float* const steps[3] = {step_x, step_y, step_z};
    // Innermost loop along the world axis closest to the optical axis (row 2 of R_CW).
    AxisOrder order;
    {
      int best = 0;
      for (int a = 1; a < 3; ++a) {
        if (std::abs(R[6 + a]) > std::abs(R[6 + best])) best = a;
      }
      order.inner = best;
      order.mid = best == 0 ? 1 : 0;
      order.outer = 3 - best - order.mid;
    }

    for (int bz = bz0; bz <= bz1; ++bz) {
      for (int by = by0; by <= by1; ++by) {
        for (int bx = bx0; bx <= bx1; ++bx) {
          // First voxel centre of the block, in C.
          const float wx = static_cast<float>(bx) * bs + 0.5f * vs;
          const float wy = static_cast<float>(by) * bs + 0.5f * vs;
          const float wz = static_cast<float>(bz) * bs + 0.5f * vs;
          const float p0[3] = {R[0] * wx + R[1] * wy + R[2] * wz + t_CW[0],
                               R[3] * wx + R[4] * wy + R[5] * wz + t_CW[1],
                               R[6] * wx + R[7] * wy + R[8] * wz + t_CW[2]};
          if (!cull.mayUpdate(p0, step_x, step_y, step_z, span)) continue;

          bool created = false;
          const std::uint32_t slot = map_.allocateBlock({bx, by, bz}, pose.origin_W, &created);
          if (slot == kNoSlot) {
            ++last_.blocks_refused;
            continue;
          }
          BlockHeader& h = map_.header(slot);
          ++last_.blocks_visited;
          const std::uint64_t updates =
              n == 16 ? integrateBlock<16>(f, cull, p, p0, steps, order, map_.tsdfBlock(slot),
                                           map_.labelBlock(slot), h, last_)
                      : integrateBlock<8>(f, cull, p, p0, steps, order, map_.tsdfBlock(slot),
                                          map_.labelBlock(slot), h, last_);
          if (updates == 0) {
            // Culling is conservative; a new block that got nothing is given back.
            if (created) map_.releaseBlock(slot);
            continue;
          }
          h.last_update_frame = frame_no;
          last_.voxel_updates += updates;
          ++last_.blocks_touched;
        }
      }
    }
  }
  ++counters_.frames_integrated;
  detail::accumulate(counters_.pixels, last_);
  if (last_.blocks_refused > 0) {
    ++counters_.frames_partial;
    result = {StatusCode::kResourceExhausted, "mapping: block pool full, part of the frame not integrated"};
  }
  return result;
}

}  // namespace snbv::mapping
