#include "snbv/perception/semantic_labeler.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "snbv/perception/frame_checks.hpp"

namespace snbv {

namespace {
constexpr std::size_t kMaxMasks = static_cast<std::size_t>(InstanceMasks::kMaxMasks);
}  // namespace

LabelFrame::LabelFrame(int width_px, int height_px)
    : width_(width_px),
      height_(height_px),
      instance_(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px), kNotSeenByRgb),
      class_(instance_.size(), kBackgroundClass) {}

SemanticLabeler::SemanticLabeler(const PerceptionConfig& config)
    : config_(config),
      width_(config.camera.depth_width_px),
      height_(config.camera.depth_height_px),
      segmenter_(config.camera, config.segmentation),
      table_(config.association.instance_capacity),
      pixel_mask_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), kPixelOutsideRgb),
      overlap_((static_cast<std::size_t>(config.segmentation.max_segments) + 1) * kMaxMasks, 0u),
      segment_px_(static_cast<std::size_t>(config.segmentation.max_segments) + 1, 0u),
      segment_rgb_px_(segment_px_.size(), 0u),
      segment_mask_(segment_px_.size(), std::int16_t{-1}),
      instance_taken_(static_cast<std::size_t>(config.association.instance_capacity) + 1, 0u) {
  mask_instance_.fill(kNoInstance);
}

std::size_t SemanticLabeler::bufferBytes() const noexcept {
  return segmenter_.bufferBytes() + table_.bufferBytes() + pixel_mask_.size() +
         overlap_.size() * sizeof(std::uint32_t) + segment_px_.size() * sizeof(std::uint32_t) +
         segment_rgb_px_.size() * sizeof(std::uint32_t) + segment_mask_.size() * sizeof(std::int16_t) +
         instance_taken_.size() * sizeof(std::uint32_t) + sizeof(candidates_);
}

int SemanticLabeler::segmentMask(int segment) const noexcept {
  if (segment < 1 || segment > segment_count_) return -1;
  return segment_mask_[static_cast<std::size_t>(segment)];
}

InstanceId SemanticLabeler::maskInstance(int mask) const noexcept {
  if (mask < 0 || mask >= mask_count_) return kNoInstance;
  return mask_instance_[static_cast<std::size_t>(mask)];
}

Status SemanticLabeler::validate(const DepthImage& depth, const InstanceMasks& masks,
                                 const LabelFrame& out) noexcept {
  if (depth.depth_m == nullptr) {
    ++stats_.rejected_depth;
    return {StatusCode::kInvalidArgument, "depth image has no data"};
  }
  if (const Status s = checkIntrinsics(depth.intrinsics, width_, height_); !s.isOk()) {
    ++stats_.rejected_depth;
    return s;
  }
  if (const Status s = checkPose(depth.T_W_C); !s.isOk()) {
    ++stats_.rejected_pose;
    return s;
  }
  if (const Status s = checkPose(masks.T_C_RGB); !s.isOk()) {
    ++stats_.rejected_pose;
    return s;
  }
  if (const Status s = checkIntrinsics(masks.intrinsics, 0, 0); !s.isOk()) {
    ++stats_.rejected_masks;
    return s;
  }
  if (masks.mask_count < 0 || masks.mask_count > InstanceMasks::kMaxMasks) {
    ++stats_.rejected_masks;
    return {StatusCode::kInvalidArgument, "mask_count outside [0, kMaxMasks]"};
  }
  if (masks.mask_index == nullptr) {
    ++stats_.rejected_masks;
    return {StatusCode::kInvalidArgument, "instance masks have no mask_index data"};
  }
  const double skew_s = std::abs(toSeconds(masks.stamp - depth.stamp));
  if (!(skew_s <= config_.max_rgb_depth_skew_s)) {
    ++stats_.rejected_stamp;
    return {StatusCode::kInvalidArgument, "instance masks and depth image are from different times"};
  }
  if (out.widthPx() != width_ || out.heightPx() != height_) {
    ++stats_.rejected_output;
    return {StatusCode::kInvalidArgument, "label frame differs from the configured depth size"};
  }
  return Status::ok();
}

void SemanticLabeler::classifyMasks(const InstanceMasks& masks) noexcept {
  mask_count_ = masks.mask_count;
  mask_usable_.fill(false);
  mask_region_px_.fill(0u);
  mask_instance_.fill(kNoInstance);
  for (auto& c : candidates_) c.fill(Candidate{});
  const auto min_score = static_cast<float>(config_.min_mask_score);
  for (int m = 0; m < mask_count_; ++m) {
    const InstanceDetection& d = masks.detections[m];
    if (d.class_id >= kClassCount) {
      ++frame_.masks_unknown_class;  // maps to background
    } else if (!(d.score >= 0.0f && d.score <= 1.0f)) {
      ++frame_.masks_bad_score;
    } else if (d.score < min_score) {
      ++frame_.masks_low_score;
    } else {
      mask_usable_[static_cast<std::size_t>(m)] = true;
      ++frame_.masks_usable;
    }
  }
}

void SemanticLabeler::registerPixels(const DepthImage& depth, const InstanceMasks& masks) noexcept {
  const SegmentImage seg = segmenter_.segments();
  const PinholeIntrinsics& kd = depth.intrinsics;
  const PinholeIntrinsics& kr = masks.intrinsics;
  // p_RGB = T_RGB_C · p_C with T_RGB_C = T_C_RGB⁻¹ (rotation checked orthonormal).
  const Eigen::Matrix3d R_RGB_C = masks.T_C_RGB.linear().transpose();
  const Eigen::Vector3d t_RGB_C = -R_RGB_C * masks.T_C_RGB.translation();
  const Eigen::Matrix3f R = R_RGB_C.cast<float>();
  const Eigen::Vector3f t = t_RGB_C.cast<float>();
  const auto fx = static_cast<float>(kr.fx_px);
  const auto fy = static_cast<float>(kr.fy_px);
  const auto cx = static_cast<float>(kr.cx_px);
  const auto cy = static_cast<float>(kr.cy_px);
  const auto max_u = static_cast<float>(kr.width_px) - 0.5f;
  const auto max_v = static_cast<float>(kr.height_px) - 0.5f;
  const std::size_t segments = static_cast<std::size_t>(segment_count_) + 1;
  std::fill(segment_px_.begin(), segment_px_.begin() + static_cast<std::ptrdiff_t>(segments), 0u);
  std::fill(segment_rgb_px_.begin(), segment_rgb_px_.begin() + static_cast<std::ptrdiff_t>(segments), 0u);
  std::fill(overlap_.begin(), overlap_.begin() + static_cast<std::ptrdiff_t>(segments * kMaxMasks), 0u);
  std::uint32_t bad_index = 0;
  std::uint32_t outside = 0;
  // p_RGB = z · (R·ray) + t with ray = ((u − cx)/fx, (v − cy)/fy, 1): R·ray is affine in
  // u along a row, so per pixel it costs three multiply-adds.
  const Eigen::Vector3f col_u = R.col(0) / static_cast<float>(kd.fx_px);
  const auto W = static_cast<std::size_t>(width_);
  const auto rgb_w = static_cast<std::size_t>(kr.width_px);
  for (int v = 0; v < height_; ++v) {
    const auto ry = static_cast<float>((v - kd.cy_px) / kd.fy_px);
    // R·ray at u = 0 of this row.
    const Eigen::Vector3f row0 =
        R.col(0) * static_cast<float>(-kd.cx_px / kd.fx_px) + R.col(1) * ry + R.col(2);
    const std::size_t base = static_cast<std::size_t>(v) * W;
    for (std::size_t u = 0; u < W; ++u) {
      const std::size_t i = base + u;
      const std::int32_t s = seg.segment[i];
      if (s == kNoSegment) {
        pixel_mask_[i] = kPixelOutsideRgb;
        continue;
      }
      const float z = seg.depth_m[i];
      const float uf = static_cast<float>(u);
      const float px = z * (row0.x() + uf * col_u.x()) + t.x();
      const float py = z * (row0.y() + uf * col_u.y()) + t.y();
      const float pz = z * (row0.z() + uf * col_u.z()) + t.z();
      const auto si = static_cast<std::size_t>(s);
      ++segment_px_[si];
      std::uint8_t code = kPixelOutsideRgb;
      if (pz > 0.0f) {
        // Pixel (0, 0) is centred on the first pixel: nearest pixel = round(u).
        const float inv_z = 1.0f / pz;
        const float ur = fx * px * inv_z + cx;
        const float vr = fy * py * inv_z + cy;
        if (ur >= -0.5f && ur < max_u && vr >= -0.5f && vr < max_v) {
          const auto ui = static_cast<std::size_t>(ur + 0.5f);  // ≥ 0: truncation is floor
          const auto vi = static_cast<std::size_t>(vr + 0.5f);
          const std::uint8_t m = masks.mask_index[vi * rgb_w + ui];
          code = kPixelNoMask;
          if (m != kNoMask) {
            if (m >= mask_count_) {
              ++bad_index;
            } else if (mask_usable_[m]) {
              code = m;
              ++overlap_[si * kMaxMasks + m];
            }
          }
          ++segment_rgb_px_[si];
        }
      }
      if (code == kPixelOutsideRgb) ++outside;
      pixel_mask_[i] = code;
    }
  }
  frame_.mask_px_bad_index = bad_index;
  frame_.not_seen_by_rgb_px = outside;
}

void SemanticLabeler::associateSegments(int segment_count) noexcept {
  const auto min_fraction = static_cast<float>(config_.association.min_overlap_fraction);
  segment_mask_[0] = -1;
  for (int s = 1; s <= segment_count; ++s) {
    const auto si = static_cast<std::size_t>(s);
    segment_mask_[si] = -1;
    const std::uint32_t seen = segment_rgb_px_[si];
    if (seen == 0) continue;
    const std::uint32_t* row = &overlap_[si * kMaxMasks];
    int best = -1;
    std::uint32_t best_count = 0;
    for (int m = 0; m < mask_count_; ++m) {
      if (row[m] > best_count) {
        best_count = row[m];
        best = m;
      }
    }
    if (best >= 0 && static_cast<float>(best_count) >= min_fraction * static_cast<float>(seen)) {
      segment_mask_[si] = static_cast<std::int16_t>(best);
      mask_region_px_[static_cast<std::size_t>(best)] += segment_px_[si];
    }
  }
}

void SemanticLabeler::matchInstances(const InstanceMasks& masks, const std::uint16_t* predicted) noexcept {
  ++frame_number_;
  if (frame_number_ == 0) {  // wrapped: forget old marks
    std::fill(instance_taken_.begin(), instance_taken_.end(), 0u);
    frame_number_ = 1;
  }
  // Candidates: per mask, the predicted global instances under its segments' pixels.
  if (predicted != nullptr) {
    const SegmentImage seg = segmenter_.segments();
    const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    for (std::size_t i = 0; i < n; ++i) {
      const std::int32_t s = seg.segment[i];
      if (s == kNoSegment) continue;
      const std::int16_t m = segment_mask_[static_cast<std::size_t>(s)];
      if (m < 0) continue;
      const InstanceId g = predicted[i];
      if (!table_.contains(g)) continue;
      auto& list = candidates_[static_cast<std::size_t>(m)];
      bool placed = false;
      for (auto& c : list) {
        if (c.id == g || c.id == kNoInstance) {
          c.id = g;
          ++c.count;
          placed = true;
          break;
        }
      }
      if (!placed) ++frame_.map_candidates_dropped;
    }
  }
  // Greedy by overlap: the strongest (mask, instance) pair first; each mask and each
  // instance at most once per frame.
  struct Pair {
    std::uint32_t count;
    std::uint8_t mask;
    InstanceId id;
  };
  std::array<Pair, kMaxMasks * kMapCandidatesPerMask> pairs{};
  std::size_t pair_count = 0;
  const auto min_fraction = static_cast<float>(config_.association.min_map_overlap_fraction);
  for (int m = 0; m < mask_count_; ++m) {
    const auto mi = static_cast<std::size_t>(m);
    for (const Candidate& c : candidates_[mi]) {
      if (c.id == kNoInstance) break;
      if (static_cast<float>(c.count) >= min_fraction * static_cast<float>(mask_region_px_[mi])) {
        pairs[pair_count++] = Pair{c.count, static_cast<std::uint8_t>(m), c.id};
      }
    }
  }
  std::sort(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(pair_count),
            [](const Pair& a, const Pair& b) {
              if (a.count != b.count) return a.count > b.count;
              if (a.mask != b.mask) return a.mask < b.mask;
              return a.id < b.id;
            });
  for (std::size_t k = 0; k < pair_count; ++k) {
    const Pair& p = pairs[k];
    if (mask_instance_[p.mask] != kNoInstance || instance_taken_[p.id] == frame_number_) continue;
    mask_instance_[p.mask] = p.id;
    instance_taken_[p.id] = frame_number_;
    if (table_.vote(p.id, masks.detections[p.mask].class_id).isOk()) ++frame_.instances_continued;
  }
  for (int m = 0; m < mask_count_; ++m) {
    const auto mi = static_cast<std::size_t>(m);
    if (!mask_usable_[mi]) continue;
    if (mask_region_px_[mi] == 0) {
      ++frame_.masks_unmatched;
      continue;
    }
    if (mask_instance_[mi] != kNoInstance) continue;
    const InstanceId g = table_.create(masks.detections[m].class_id);
    if (g == kNoInstance) {
      ++frame_.instance_table_full;  // its segments stay background this frame
      continue;
    }
    mask_instance_[mi] = g;
    instance_taken_[g] = frame_number_;
    ++frame_.instances_created;
  }
}

void SemanticLabeler::writeOutput(LabelFrame& out) noexcept {
  const SegmentImage seg = segmenter_.segments();
  std::uint16_t* instance = out.instance();
  ClassId* cls = out.classId();
  // Class per mask once, rather than per pixel.
  std::array<ClassId, kMaxMasks> mask_class{};
  for (std::size_t m = 0; m < kMaxMasks; ++m) mask_class[m] = table_.classOf(mask_instance_[m]);
  std::uint32_t labelled = 0;
  const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t s = seg.segment[i];
    if (s == kNoSegment || pixel_mask_[i] == kPixelOutsideRgb) {
      instance[i] = kNotSeenByRgb;
      cls[i] = kBackgroundClass;
      continue;
    }
    const std::int16_t m = segment_mask_[static_cast<std::size_t>(s)];
    const InstanceId g = m >= 0 ? mask_instance_[static_cast<std::size_t>(m)] : kNoInstance;
    instance[i] = g;
    cls[i] = g != kNoInstance ? mask_class[static_cast<std::size_t>(m)] : kBackgroundClass;
    labelled += g != kNoInstance ? 1u : 0u;
  }
  frame_.labelled_px = labelled;
}

Status SemanticLabeler::label(const DepthImage& depth, const InstanceMasks& masks,
                              const std::uint16_t* predicted_instance, LabelFrame& out) noexcept {
  if (const Status s = validate(depth, masks, out); !s.isOk()) return s;
  if (const Status s = segmenter_.segment(depth); !s.isOk()) {
    ++stats_.internal_errors;
    return s;
  }
  frame_ = LabelFrameStats{};
  segment_count_ = segmenter_.segments().segment_count;
  classifyMasks(masks);
  registerPixels(depth, masks);
  associateSegments(segment_count_);
  matchInstances(masks, predicted_instance);
  writeOutput(out);

  ++stats_.frames;
  stats_.mask_px_bad_index += frame_.mask_px_bad_index;
  stats_.masks_low_score += frame_.masks_low_score;
  stats_.masks_bad_score += frame_.masks_bad_score;
  stats_.masks_unknown_class += frame_.masks_unknown_class;
  stats_.masks_unmatched += frame_.masks_unmatched;
  stats_.instances_continued += frame_.instances_continued;
  stats_.instances_created += frame_.instances_created;
  stats_.instance_table_full += frame_.instance_table_full;
  stats_.map_candidates_dropped += frame_.map_candidates_dropped;
  return Status::ok();
}

}  // namespace snbv
