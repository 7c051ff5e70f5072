#pragma once
/// Per-frame semantics (paper §3.2, voxblox++): depth segments ∩ instance masks → a
/// LabelImage (global instance id + class per depth pixel) that mapping fuses into the
/// labelled TSDF layer.
///
///   1. the depth image is cut into convex segments (DepthSegmenter);
///   2. every valid depth pixel is projected into the RGB image (InstanceMasks::intrinsics,
///      T_C_RGB) to find the mask covering it; pixels outside the RGB frustum (RGB
///      68°×42° inside depth 87°×58°) become kNotSeenByRgb;
///   3. each segment takes the usable mask that covers the largest share of its RGB-seen
///      pixels, if that share ≥ min_overlap_fraction — the segment boundary wins over the
///      mask border; masks scoring below min_mask_score, with a NaN/out-of-[0,1] score or
///      an unknown class (≥ kClassCount) are treated as background and counted;
///   4. each mask that labelled a segment is matched to a global instance: the caller may
///      pass, per depth pixel, the instance the labelled map predicts there (e.g. by ray
///      casting the map at the pixel's ray); the mask continues the predicted instance
///      covering the largest share (≥ min_map_overlap_fraction) of its segments' pixels,
///      greedily by overlap, one mask per instance per frame, else it creates a new one;
///      each association is one class vote in the InstanceTable;
///   5. output per pixel: the instance id and its majority class; kNoInstance/background
///      for segments without a mask; kNotSeenByRgb/background where the RGB camera did not
///      see the pixel and where there is no label evidence (invalid depth, no segment).
///
/// One thread (frame ingest). After construction nothing here allocates except what
/// OpenCV allocates inside DepthSegmenter (bounded; README).

#include <array>
#include <cstdint>
#include <vector>

#include "snbv/common/status.hpp"
#include "snbv/msgs/frames.hpp"
#include "snbv/perception/config.hpp"
#include "snbv/perception/depth_segmenter.hpp"
#include "snbv/perception/instance_table.hpp"

namespace snbv {

/// Caller-owned storage for one LabelImage (LabelImage itself only holds const views).
class LabelFrame {
 public:
  /// Allocates width_px × height_px ids and classes, filled with kNotSeenByRgb/background.
  LabelFrame(int width_px, int height_px);

  /// A view of the buffers; valid while this object lives and until the next write.
  [[nodiscard]] LabelImage view() const noexcept {
    return LabelImage{width_, height_, instance_.data(), class_.data()};
  }
  [[nodiscard]] int widthPx() const noexcept { return width_; }
  [[nodiscard]] int heightPx() const noexcept { return height_; }
  [[nodiscard]] std::uint16_t* instance() noexcept { return instance_.data(); }
  [[nodiscard]] ClassId* classId() noexcept { return class_.data(); }
  [[nodiscard]] std::uint16_t instanceAt(int u, int v) const noexcept {
    return instance_[static_cast<std::size_t>(v * width_ + u)];
  }
  [[nodiscard]] ClassId classAt(int u, int v) const noexcept {
    return class_[static_cast<std::size_t>(v * width_ + u)];
  }

 private:
  int width_;
  int height_;
  std::vector<std::uint16_t> instance_;
  std::vector<ClassId> class_;
};

/// What happened to the last frame.
struct LabelFrameStats {
  std::uint32_t not_seen_by_rgb_px = 0;  ///< valid, segmented pixels outside the RGB frustum
  std::uint32_t labelled_px = 0;         ///< pixels given an instance id
  std::uint32_t mask_px_bad_index = 0;   ///< mask_index ≥ mask_count (treated as no mask)
  std::uint16_t masks_usable = 0;
  std::uint16_t masks_low_score = 0;
  std::uint16_t masks_bad_score = 0;      ///< NaN or outside [0, 1]
  std::uint16_t masks_unknown_class = 0;  ///< class ≥ kClassCount: background
  std::uint16_t masks_unmatched = 0;      ///< usable but labelled no segment
  std::uint16_t instances_continued = 0;  ///< masks matched to a predicted global instance
  std::uint16_t instances_created = 0;
  std::uint16_t instance_table_full = 0;     ///< masks left unlabelled because the table is full
  std::uint16_t map_candidates_dropped = 0;  ///< predicted ids beyond kMapCandidatesPerMask
};

/// Counters since construction.
struct SemanticStats {
  std::uint64_t frames = 0;           ///< frames labelled
  std::uint64_t rejected_depth = 0;   ///< wrong size, bad intrinsics, null data
  std::uint64_t rejected_pose = 0;    ///< NaN / non-orthonormal T_W_C or T_C_RGB
  std::uint64_t rejected_masks = 0;   ///< bad RGB intrinsics, mask_count, null data
  std::uint64_t rejected_stamp = 0;   ///< masks and depth further apart than max_rgb_depth_skew_s
  std::uint64_t rejected_output = 0;  ///< LabelFrame of the wrong size
  std::uint64_t internal_errors = 0;  ///< segmentation failed inside OpenCV
  std::uint64_t mask_px_bad_index = 0;
  std::uint64_t masks_low_score = 0;
  std::uint64_t masks_bad_score = 0;
  std::uint64_t masks_unknown_class = 0;
  std::uint64_t masks_unmatched = 0;
  std::uint64_t instances_continued = 0;
  std::uint64_t instances_created = 0;
  std::uint64_t instance_table_full = 0;
  std::uint64_t map_candidates_dropped = 0;
};

class SemanticLabeler {
 public:
  /// Distinct predicted instances remembered per mask while matching (more are counted).
  static constexpr int kMapCandidatesPerMask = 8;

  /// Allocates everything for config.camera's depth size. Precondition: `config`
  /// satisfies perceptionSchema().
  explicit SemanticLabeler(const PerceptionConfig& config);

  /// Labels one frame into `out`.
  /// `predicted_instance`: nullptr, or width × height global ids the labelled map holds at
  /// each depth pixel (kNoInstance / kNotSeenByRgb / unknown ids = no prediction); without
  /// it, every mask creates a new instance.
  /// Validation happens before any state changes: kInvalidArgument (counted) for a depth
  /// image of the wrong size, bad intrinsics or null data; a NaN or non-orthonormal
  /// T_W_C / T_C_RGB; bad RGB intrinsics, mask_count outside [0, kMaxMasks] or null
  /// mask_index; mask and depth stamps further apart than max_rgb_depth_skew_s; an `out`
  /// of the wrong size. kInternal if segmentation failed.
  /// Cost: O(pixels). Memory: none (OpenCV inside the segmenter aside).
  [[nodiscard]] Status label(const DepthImage& depth, const InstanceMasks& masks,
                             const std::uint16_t* predicted_instance, LabelFrame& out) noexcept;

  [[nodiscard]] const LabelFrameStats& lastFrame() const noexcept { return frame_; }
  [[nodiscard]] const SemanticStats& stats() const noexcept { return stats_; }
  [[nodiscard]] const InstanceTable& instances() const noexcept { return table_; }
  [[nodiscard]] const DepthSegmenter& segmenter() const noexcept { return segmenter_; }
  /// Bytes allocated in the constructor: segmenter, instance table and association buffers.
  [[nodiscard]] std::size_t bufferBytes() const noexcept;
  /// Per segment of the last frame: the mask index that labelled it, or -1.
  [[nodiscard]] int segmentMask(int segment) const noexcept;
  /// Per mask of the last frame: the global instance it was associated with, or kNoInstance.
  [[nodiscard]] InstanceId maskInstance(int mask) const noexcept;

 private:
  struct Candidate {
    InstanceId id = kNoInstance;
    std::uint32_t count = 0;
  };
  static constexpr std::uint8_t kPixelOutsideRgb = 0xFF;
  static constexpr std::uint8_t kPixelNoMask = 0xFE;

  [[nodiscard]] Status validate(const DepthImage& depth, const InstanceMasks& masks,
                                const LabelFrame& out) noexcept;
  void classifyMasks(const InstanceMasks& masks) noexcept;
  void registerPixels(const DepthImage& depth, const InstanceMasks& masks) noexcept;
  void associateSegments(int segment_count) noexcept;
  void matchInstances(const InstanceMasks& masks, const std::uint16_t* predicted) noexcept;
  void writeOutput(LabelFrame& out) noexcept;

  PerceptionConfig config_;
  int width_;
  int height_;
  DepthSegmenter segmenter_;
  InstanceTable table_;
  std::vector<std::uint8_t> pixel_mask_;       // per pixel: mask index, kPixelNoMask or kPixelOutsideRgb
  std::vector<std::uint32_t> overlap_;         // (max_segments + 1) × kMaxMasks
  std::vector<std::uint32_t> segment_px_;      // per segment: all pixels
  std::vector<std::uint32_t> segment_rgb_px_;  // per segment: pixels seen by RGB
  std::vector<std::int16_t> segment_mask_;     // per segment: mask or -1
  std::vector<std::uint32_t> instance_taken_;  // per global id: frame number it was last taken
  std::array<bool, InstanceMasks::kMaxMasks> mask_usable_{};
  std::array<std::uint32_t, InstanceMasks::kMaxMasks> mask_region_px_{};
  std::array<InstanceId, InstanceMasks::kMaxMasks> mask_instance_{};
  std::array<std::array<Candidate, kMapCandidatesPerMask>, InstanceMasks::kMaxMasks> candidates_{};
  int segment_count_ = 0;
  int mask_count_ = 0;
  std::uint32_t frame_number_ = 0;
  LabelFrameStats frame_;
  SemanticStats stats_;
};

}  // namespace snbv
