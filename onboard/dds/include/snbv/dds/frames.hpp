#pragma once
/// Camera frames over DDS: depth (sensor_msgs/Image, 32FC1 metres or 16UC1 millimetres),
/// camera info (sensor_msgs/CameraInfo) and instance masks (snbv_msgs/InstanceMasks),
/// paired by stamp into the project's DepthImage + InstanceMasks.
///
/// FrameSubscriber is the onboard side (the frame-ingest thread); FramePublisher the
/// camera's side (a camera driver, the SIL world). Stamps on the wire are system time
/// (CLOCK_REALTIME, as every ROS 2 driver stamps); given a SystemTimeMap, both ends convert
/// to and from the steady clock the service runs on, and the subscriber refuses stamps in
/// the future. The frame's pose is not on the wire: the service interpolates it from the
/// autopilot's stream at the stamp (service.frame_pose); delivered frames carry an identity
/// T_W_C.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "snbv/common/status.hpp"
#include "snbv/common/system_time.hpp"
#include "snbv/dds/participant.hpp"
#include "snbv/msgs/frames.hpp"

namespace snbv::dds {

/// Why samples were refused, one counter per reason (each sample counts once).
struct FrameRejects {
  std::uint64_t wrong_encoding = 0;  ///< depth encoding not 32FC1/16UC1, or big-endian
  std::uint64_t bad_size = 0;        ///< width/height/step/data length disagree, or zero
  std::uint64_t too_large = 0;       ///< beyond max_width_px × max_height_px
  std::uint64_t bad_intrinsics = 0;  ///< NaN/Inf/non-positive focal length, or camera info of another size
  std::uint64_t no_camera_info = 0;  ///< a depth image before any valid camera info
  std::uint64_t bad_masks = 0;       ///< mask index out of range, > 64 detections, bad score or class
  std::uint64_t bad_pose = 0;        ///< rgb_in_depth (T_C_RGB) NaN or not a unit quaternion
  std::uint64_t unmatched = 0;       ///< depth or masks whose partner never came (stamp mismatch)
  std::uint64_t overflow = 0;        ///< pending frames evicted because max_pending_frames were waiting
  std::uint64_t bad_depth = 0;  ///< 32FC1 with negative (or, unless nan_depth_is_no_reading, NaN/Inf) depth
  std::uint64_t future_stamp = 0;  ///< stamped more than max_stamp_future_s ahead of our system time
  [[nodiscard]] std::uint64_t total() const noexcept {
    return wrong_encoding + bad_size + too_large + bad_intrinsics + no_camera_info + bad_masks + bad_pose +
           unmatched + overflow + bad_depth + future_stamp;
  }
};

struct FrameSubscriberStats {
  std::uint64_t polls = 0;
  std::uint64_t depth_samples = 0;  ///< taken from the reader
  std::uint64_t info_samples = 0;
  std::uint64_t mask_samples = 0;
  std::uint64_t frames_delivered = 0;  ///< pairs handed to the sink
  std::uint64_t seq_gaps = 0;          ///< mask messages missing by their seq after the first one seen
                                       ///< (dropped by the KEEP_LAST queues or the network)
  std::uint32_t first_seq = 0;         ///< seq of the first mask message seen (earlier ones are not counted)
  std::uint64_t sample_lost = 0;       ///< Cyclone's SAMPLE_LOST count over the readers
  std::uint64_t sample_rejected = 0;   ///< Cyclone's SAMPLE_REJECTED count over the readers
  std::uint32_t max_taken_per_poll = 0;  ///< most samples one poll took from one reader
  FrameRejects rejects;
};

class FrameSubscriber {
 public:
  /// Called from poll() for every matched pair, on the polling thread; the images are
  /// views valid only during the call (integrate or copy before returning). Must not throw.
  using Sink = std::function<void(const DepthImage&, const InstanceMasks&)>;

  /// Readers on the three camera topics (QoS from config.qos) and every buffer, sized
  /// for max_width_px × max_height_px and max_pending_frames. Start-up only (allocates).
  /// `system_time` (outlives the subscriber): wire stamps are system time, delivered as
  /// steady-clock stamps, refused when in the future; nullptr: stamps pass as they are.
  /// Onboard, `participant` is the one of Participant::createCameraInput (frames from the
  /// companion only); on another participant it takes frames from anyone on its domain.
  [[nodiscard]] static Result<std::unique_ptr<FrameSubscriber>, std::string> create(
      Participant& participant, Sink sink, const SystemTimeMap* system_time = nullptr);
  ~FrameSubscriber();
  FrameSubscriber(const FrameSubscriber&) = delete;
  FrameSubscriber& operator=(const FrameSubscriber&) = delete;

  /// Takes at most max_samples_per_take samples from each reader, validates them, pairs
  /// depth and masks by stamp and calls the sink for each pair, oldest first. Returns
  /// the pairs delivered. Ingest thread; cost bounded by 3 × max_samples_per_take
  /// samples plus the sink; no heap allocation by snbv after create() (Cyclone may
  /// reallocate a sample's sequence only when a sample outgrows max_width/height, which
  /// is then rejected anyway). Bad samples are counted in stats().rejects, never thrown.
  std::size_t poll() noexcept;

  /// Blocks until any camera reader has data or `timeout_s` passes (for an ingest thread
  /// triggered by its input). True when data is there.
  [[nodiscard]] bool waitForData(double timeout_s) noexcept;

  [[nodiscard]] const FrameSubscriberStats& stats() const noexcept;
  /// The reason of the last rejection ("" if none): a static string.
  [[nodiscard]] const char* lastRejectReason() const noexcept;

 private:
  struct Impl;
  explicit FrameSubscriber(std::unique_ptr<Impl> impl) noexcept;
  std::unique_ptr<Impl> impl_;
};

struct FramePublisherStats {
  std::uint64_t frames = 0;          ///< frames written (depth + camera info + masks)
  std::uint64_t write_failures = 0;  ///< a write timed out (reliable, reader slow) or failed
  std::uint64_t too_large = 0;       ///< frames refused: beyond max_width_px × max_height_px
};

class FramePublisher {
 public:
  /// Writers on the three camera topics; conversion buffers for 16UC1 preallocated.
  /// Start-up only (allocates). `system_time`: stamps are written in system time (as a ROS 2
  /// driver's), converted from the steady clock; nullptr: written as they are.
  [[nodiscard]] static Result<std::unique_ptr<FramePublisher>, std::string> create(
      Participant& participant, const SystemTimeMap* system_time = nullptr);
  ~FramePublisher();
  FramePublisher(const FramePublisher&) = delete;
  FramePublisher& operator=(const FramePublisher&) = delete;

  /// Writes one frame: depth (depth_encoding of the config) and camera info stamped
  /// `depth.stamp`, then the masks with the same stamp and the next seq (depth.T_W_C is not
  /// sent: a camera driver does not know it). One thread; snbv allocates nothing (Cyclone
  /// allocates one serialised sample per write). kResourceExhausted when a write timed out
  /// (counted); kInvalidArgument for an image larger than the configured maximum.
  [[nodiscard]] Status publish(const DepthImage& depth, const InstanceMasks& masks) noexcept;
  /// The same with the stamp given in system time on the wire as it is (a camera whose
  /// clock is offset or jitters: the SIL world's stamp model).
  [[nodiscard]] Status publishAt(const DepthImage& depth, const InstanceMasks& masks,
                                 TimePoint wire_stamp) noexcept;
  [[nodiscard]] const FramePublisherStats& stats() const noexcept;
  /// Readers currently matched on all three topics, depth, camera info and masks (the
  /// fewest of the three): those a frame published now reaches whole. For start-up waits.
  [[nodiscard]] int matchedReaders() const noexcept;

 private:
  struct Impl;
  explicit FramePublisher(std::unique_ptr<Impl> impl) noexcept;
  std::unique_ptr<Impl> impl_;
};

}  // namespace snbv::dds
