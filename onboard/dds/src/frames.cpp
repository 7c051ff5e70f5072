#include "snbv/dds/frames.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "decode.hpp"
#include "internal.hpp"

namespace snbv::dds {

namespace {

using detail::finite;
using detail::fromRosTime;
using detail::ReadString;
using detail::toRosTime;
using Image = sensor_msgs_msg_dds__Image_;
using CameraInfo = sensor_msgs_msg_dds__CameraInfo_;
using Masks = snbv_msgs_msg_dds__InstanceMasks_;
using Pose = geometry_msgs_msg_dds__Pose_;

constexpr std::size_t kMaxDetections = static_cast<std::size_t>(InstanceMasks::kMaxMasks);
constexpr const char* kEncoding32F = "32FC1";
constexpr const char* kEncoding16U = "16UC1";

Eigen::Isometry3d toIsometry(const Pose& p) noexcept {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z)
                   .normalized()
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

Pose toPose(const Eigen::Isometry3d& T) noexcept {
  const Eigen::Quaterniond q(T.rotation());
  Pose p{};
  p.position = {T.translation().x(), T.translation().y(), T.translation().z()};
  p.orientation = {q.x(), q.y(), q.z(), q.w()};
  return p;
}

/// A preallocated read sample and whether it holds a frame waiting for its partner.
template <typename T>
struct Slot {
  T* sample = nullptr;
  bool used = false;
  TimePoint stamp{};
};

}  // namespace

// ---------------------------------------------------------------------------------------
// FrameSubscriber

struct FrameSubscriber::Impl {
  DdsConfig config;
  detail::DecodeLimits limits;
  Sink sink;
  const SystemTimeMap* system_time = nullptr;
  dds_entity_t depth_reader = 0;
  dds_entity_t info_reader = 0;
  dds_entity_t masks_reader = 0;
  dds_entity_t waitset = 0;

  std::vector<Slot<Image>> depth_slots;
  std::vector<Slot<Masks>> mask_slots;
  std::vector<CameraInfo*> info_samples;
  std::vector<void*> take_buffers;  // pointers handed to dds_take
  std::vector<dds_sample_info_t> take_infos;
  std::vector<std::size_t> take_slot_index;

  std::vector<float> depth_m;  // converted depth of the frame being delivered
  bool have_info = false;
  PinholeIntrinsics info{};
  bool have_seq = false;
  std::uint32_t last_seq = 0;
  TimePoint newest_depth{};
  TimePoint newest_masks{};
  bool any_depth = false;
  bool any_masks = false;

  DepthImage depth_out;
  InstanceMasks masks_out;
  FrameSubscriberStats stats;
  const char* last_reason = "";

  ~Impl() {
    for (auto& s : depth_slots) {
      if (s.sample != nullptr) dds_sample_free(s.sample, &sensor_msgs_msg_dds__Image__desc, DDS_FREE_ALL);
    }
    for (auto& s : mask_slots) {
      if (s.sample != nullptr)
        dds_sample_free(s.sample, &snbv_msgs_msg_dds__InstanceMasks__desc, DDS_FREE_ALL);
    }
    for (auto* s : info_samples) {
      if (s != nullptr) dds_sample_free(s, &sensor_msgs_msg_dds__CameraInfo__desc, DDS_FREE_ALL);
    }
  }

  void reject(std::uint64_t& counter, const char* reason) noexcept {
    ++counter;
    last_reason = reason;
  }

  // ---- camera info

  void takeInfo() noexcept {
    const auto n = static_cast<std::uint32_t>(info_samples.size());
    for (std::uint32_t i = 0; i < n; ++i) {
      prepare(info_samples[i]);
      take_buffers[i] = info_samples[i];
    }
    const dds_return_t got = dds_take(info_reader, take_buffers.data(), take_infos.data(), n, n);
    if (got <= 0) return;
    const auto count = static_cast<std::uint32_t>(got);
    stats.max_taken_per_poll = std::max(stats.max_taken_per_poll, count);
    for (std::uint32_t i = 0; i < count; ++i) {
      if (!take_infos[i].valid_data) continue;
      ++stats.info_samples;
      const CameraInfo& ci = *static_cast<CameraInfo*>(take_buffers[i]);
      PinholeIntrinsics k{};
      if (!accept(detail::checkCameraInfo(ci, limits, k))) continue;
      info = k;
      have_info = true;
    }
  }

  // ---- depth

  /// Index of a free slot; when every slot waits, the oldest is dropped (counted).
  template <typename T>
  std::size_t freeSlot(std::vector<Slot<T>>& slots) noexcept {
    std::size_t oldest = 0;
    for (std::size_t i = 0; i < slots.size(); ++i) {
      if (!slots[i].used) return i;
      if (slots[i].stamp < slots[oldest].stamp) oldest = i;
    }
    slots[oldest].used = false;
    reject(stats.rejects.overflow, "pending frames full: oldest dropped");
    return oldest;
  }

  template <typename T>
  std::uint32_t takeInto(dds_entity_t reader, std::vector<Slot<T>>& slots) noexcept {
    // Free slots for this take: at most max_samples_per_take, and at least one.
    const std::size_t want = static_cast<std::size_t>(config.max_samples_per_take);
    std::size_t n = 0;
    for (std::size_t i = 0; i < slots.size() && n < want; ++i) {
      if (!slots[i].used) take_slot_index[n++] = i;
    }
    if (n == 0) take_slot_index[n++] = freeSlot(slots);
    for (std::size_t i = 0; i < n; ++i) {
      prepare(slots[take_slot_index[i]].sample);  // allocation-free unless Cyclone cleared it
      take_buffers[i] = slots[take_slot_index[i]].sample;
    }
    const dds_return_t got =
        dds_take(reader, take_buffers.data(), take_infos.data(), n, static_cast<std::uint32_t>(n));
    if (got <= 0) return 0;
    const auto count = static_cast<std::uint32_t>(got);
    stats.max_taken_per_poll = std::max(stats.max_taken_per_poll, count);
    return count;
  }

  // Before each take: strings refilled to capacity (Cyclone reuses a string only when
  // the incoming one is not longer than the current content), and buffers restored if
  // Cyclone cleared the sample (it does for an invalid-data sample, e.g. when the writer
  // goes away) — the only case in which this allocates.
  static void ensureString(char*& s) {
    if (s == nullptr) s = ReadString::make();
    ReadString::fill(s);
  }
  template <typename Seq>
  static void ensureSeq(Seq& seq, std::size_t n) {
    if (seq._buffer == nullptr || seq._maximum < n) {
      if (seq._buffer != nullptr && seq._release) dds_free(seq._buffer);
      detail::reserveSeq(seq, n);
    }
  }
  std::size_t max_px() const noexcept {
    return static_cast<std::size_t>(config.max_width_px) * static_cast<std::size_t>(config.max_height_px);
  }
  void prepare(Image* s) {
    ensureString(s->header.frame_id);
    ensureString(s->encoding);
    ensureSeq(s->data, max_px() * sizeof(float));
  }
  void prepare(Masks* s) {
    ensureString(s->header.frame_id);
    ensureSeq(s->mask_index, max_px());
    ensureSeq(s->detections, kMaxDetections);
  }
  void prepare(CameraInfo* s) {
    ensureString(s->header.frame_id);
    ensureString(s->distortion_model);
    ensureSeq(s->d, 16);
  }

  /// Validates a depth sample; true when it may wait for its masks.
  bool depthValid(const Image& im) noexcept {
    if (!accept(detail::checkDepth(im, limits, have_info ? &info : nullptr))) return false;
    return stampPlausible(im.header.stamp, "depth: stamped in the future");
  }

  /// False (counted: future_stamp) for a system-time stamp beyond now + max_stamp_future_s.
  bool stampPlausible(const builtin_interfaces_msg_dds__Time_& stamp, const char* reason) noexcept {
    if (system_time == nullptr) return true;
    if (fromRosTime(stamp) > system_time->systemNow() + fromSeconds(config.max_stamp_future_s)) {
      reject(stats.rejects.future_stamp, reason);
      return false;
    }
    return true;
  }

  bool masksValid(const Masks& m) noexcept {
    if (!accept(detail::checkMasks(m, limits))) return false;
    return stampPlausible(m.header.stamp, "masks: stamped in the future");
  }

  /// Counts a refusal under its reason; true when the verdict is ok.
  bool accept(const detail::Verdict& v) noexcept {
    using detail::Reject;
    FrameRejects& r = stats.rejects;
    switch (v.reject) {
      case Reject::kNone: return true;
      case Reject::kWrongEncoding: reject(r.wrong_encoding, v.reason); break;
      case Reject::kBadSize: reject(r.bad_size, v.reason); break;
      case Reject::kTooLarge: reject(r.too_large, v.reason); break;
      case Reject::kBadIntrinsics: reject(r.bad_intrinsics, v.reason); break;
      case Reject::kNoCameraInfo: reject(r.no_camera_info, v.reason); break;
      case Reject::kBadMasks: reject(r.bad_masks, v.reason); break;
      case Reject::kBadPose: reject(r.bad_pose, v.reason); break;
      case Reject::kBadDepth: reject(r.bad_depth, v.reason); break;
    }
    return false;
  }

  void noteSeq(std::uint32_t seq) noexcept {
    if (have_seq && seq > last_seq + 1u) stats.seq_gaps += seq - last_seq - 1u;
    if (!have_seq) stats.first_seq = seq;
    have_seq = true;
    last_seq = seq;
  }

  /// Takes `reader`'s new samples into `slots`: each one with data is counted
  /// (`on_sample`), and the ones `valid` accepts are marked used with their stamp;
  /// `newest`/`any` follow the newest accepted stamp.
  template <typename T, typename OnSample, typename Valid>
  void takeSamples(dds_entity_t reader, std::vector<Slot<T>>& slots, TimePoint& newest, bool& any,
                   OnSample on_sample, Valid valid) noexcept {
    const std::uint32_t got = takeInto<T>(reader, slots);
    for (std::uint32_t i = 0; i < got; ++i) {
      Slot<T>& slot = slots[take_slot_index[i]];
      if (!take_infos[i].valid_data) continue;
      on_sample(*slot.sample);
      if (!valid(*slot.sample)) continue;
      slot.used = true;
      slot.stamp = fromRosTime(slot.sample->header.stamp);
      if (system_time != nullptr) slot.stamp = system_time->toSteady(slot.stamp);
      if (!any || slot.stamp > newest) newest = slot.stamp;
      any = true;
    }
  }

  void takeDepth() noexcept {
    takeSamples(
        depth_reader, depth_slots, newest_depth, any_depth, [this](const Image&) { ++stats.depth_samples; },
        [this](const Image& im) { return depthValid(im); });
  }

  void takeMasks() noexcept {
    takeSamples(
        masks_reader, mask_slots, newest_masks, any_masks,
        [this](const Masks& mk) {
          ++stats.mask_samples;
          noteSeq(mk.seq);
        },
        [this](const Masks& mk) { return masksValid(mk); });
  }

  void deliver(Slot<Image>& d, Slot<Masks>& m) noexcept {
    const Image& im = *d.sample;
    const Masks& mk = *m.sample;
    detail::convertDepth(im, depth_m.data());
    depth_out.stamp = d.stamp;
    depth_out.intrinsics = info;
    depth_out.depth_m = depth_m.data();
    depth_out.T_W_C = Eigen::Isometry3d::Identity();  // not on the wire: the service poses it (frame_pose)

    masks_out.stamp = m.stamp;
    masks_out.intrinsics = {
        static_cast<int>(mk.width), static_cast<int>(mk.height), mk.fx, mk.fy, mk.cx, mk.cy};
    masks_out.mask_index = mk.mask_index._buffer;
    masks_out.mask_count = static_cast<int>(mk.detections._length);
    for (std::uint32_t i = 0; i < mk.detections._length; ++i) {
      masks_out.detections[i] = {static_cast<ClassId>(mk.detections._buffer[i].class_id),
                                 mk.detections._buffer[i].score};
    }
    masks_out.T_C_RGB = toIsometry(mk.rgb_in_depth);
    ++stats.frames_delivered;
    if (sink) sink(depth_out, masks_out);
    d.used = false;
    m.used = false;
  }

  std::size_t match() noexcept {
    const Duration tol = fromSeconds(config.match_tolerance_s);
    std::size_t delivered = 0;
    // Oldest masks first (max_pending_frames ≤ 16), each with the depth image nearest in
    // stamp within tolerance.
    std::array<std::size_t, 16> order{};
    std::size_t n = 0;
    for (std::size_t i = 0; i < mask_slots.size() && n < order.size(); ++i) {
      if (!mask_slots[i].used) continue;
      std::size_t j = n++;
      for (; j > 0 && mask_slots[order[j - 1]].stamp > mask_slots[i].stamp; --j) order[j] = order[j - 1];
      order[j] = i;
    }
    for (std::size_t k = 0; k < n; ++k) {
      Slot<Masks>& m = mask_slots[order[k]];
      Slot<Image>* best = nullptr;
      Duration best_dt{};
      for (auto& s : depth_slots) {
        if (!s.used) continue;
        const Duration dt = s.stamp > m.stamp ? s.stamp - m.stamp : m.stamp - s.stamp;
        if (dt <= tol && (best == nullptr || dt < best_dt)) {
          best = &s;
          best_dt = dt;
        }
      }
      if (best == nullptr) continue;
      deliver(*best, m);
      ++delivered;
    }
    // A frame older than the newest partner seen (beyond tolerance) will never pair:
    // partners arrive in stamp order.
    for (auto& s : depth_slots) {
      if (s.used && any_masks && s.stamp + tol < newest_masks) {
        s.used = false;
        reject(stats.rejects.unmatched, "depth: no instance masks with its stamp");
      }
    }
    for (auto& s : mask_slots) {
      if (s.used && any_depth && s.stamp + tol < newest_depth) {
        s.used = false;
        reject(stats.rejects.unmatched, "masks: no depth image with its stamp");
      }
    }
    return delivered;
  }

  void readStatuses() noexcept {
    std::uint64_t lost = 0;
    std::uint64_t rejected = 0;
    for (const dds_entity_t r : {depth_reader, info_reader, masks_reader}) {
      dds_sample_lost_status_t l{};
      if (dds_get_sample_lost_status(r, &l) == DDS_RETCODE_OK) lost += l.total_count;
      dds_sample_rejected_status_t rj{};
      if (dds_get_sample_rejected_status(r, &rj) == DDS_RETCODE_OK) rejected += rj.total_count;
    }
    stats.sample_lost = lost;
    stats.sample_rejected = rejected;
  }
};

namespace {

/// Writers (or readers) on the camera topics, in this order.
enum CameraTopic : std::size_t { kDepth, kInfo, kMasks, kCameraTopicCount };
using CameraEndpoints = std::array<dds_entity_t, kCameraTopicCount>;

/// The camera topics of `participant` with a writer (`writer`) or a reader on each.
Result<CameraEndpoints, std::string> createCameraEndpoints(Participant& participant, bool writer) {
  const TopicNames& t = participant.topics();
  const DdsQosConfig& q = participant.config().qos;
  return detail::createEndpoints<kCameraTopicCount>(
      participant,
      {&sensor_msgs_msg_dds__Image__desc, &sensor_msgs_msg_dds__CameraInfo__desc,
       &snbv_msgs_msg_dds__InstanceMasks__desc},
      {&t.depth, &t.camera_info, &t.instance_masks}, {&q.depth_image, &q.camera_info, &q.masks}, writer,
      "camera");
}

}  // namespace

Result<std::unique_ptr<FrameSubscriber>, std::string> FrameSubscriber::create(
    Participant& participant, Sink sink, const SystemTimeMap* system_time) {
  const DdsConfig& c = participant.config();
  auto impl = std::make_unique<Impl>();
  impl->config = c;
  impl->sink = std::move(sink);
  impl->system_time = system_time;
  impl->limits = {static_cast<std::uint32_t>(c.max_width_px), static_cast<std::uint32_t>(c.max_height_px),
                  c.nan_depth_is_no_reading};
  auto readers = createCameraEndpoints(participant, false);
  if (!readers) return Err{readers.error()};
  impl->depth_reader = readers.value()[kDepth];
  impl->info_reader = readers.value()[kInfo];
  impl->masks_reader = readers.value()[kMasks];
  const dds_entity_t pp = participant.handle();
  impl->waitset = dds_create_waitset(pp);
  for (const dds_entity_t r : {impl->depth_reader, impl->info_reader, impl->masks_reader}) {
    const dds_entity_t cond = dds_create_readcondition(r, DDS_ANY_STATE);
    if (cond < 0 || dds_waitset_attach(impl->waitset, cond, r) != DDS_RETCODE_OK) {
      return Err{std::string("DDS: cannot attach the camera readers to a waitset")};
    }
  }

  const std::size_t max_px =
      static_cast<std::size_t>(c.max_width_px) * static_cast<std::size_t>(c.max_height_px);
  const auto pending = static_cast<std::size_t>(c.max_pending_frames);
  const auto per_take = static_cast<std::size_t>(c.max_samples_per_take);
  impl->depth_slots.resize(pending);
  for (auto& s : impl->depth_slots) {
    s.sample = static_cast<Image*>(dds_alloc(sizeof(Image)));
    impl->prepare(s.sample);
  }
  impl->mask_slots.resize(pending);
  for (auto& s : impl->mask_slots) {
    s.sample = static_cast<Masks*>(dds_alloc(sizeof(Masks)));
    impl->prepare(s.sample);
  }
  impl->info_samples.resize(per_take);
  for (auto*& s : impl->info_samples) {
    s = static_cast<CameraInfo*>(dds_alloc(sizeof(CameraInfo)));
    impl->prepare(s);
  }
  const std::size_t take_max = std::max(pending, per_take);
  impl->take_buffers.resize(take_max);
  impl->take_infos.resize(take_max);
  impl->take_slot_index.resize(take_max);
  impl->depth_m.resize(max_px);
  return std::unique_ptr<FrameSubscriber>(new FrameSubscriber(std::move(impl)));
}

FrameSubscriber::FrameSubscriber(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}
FrameSubscriber::~FrameSubscriber() = default;

std::size_t FrameSubscriber::poll() noexcept {
  Impl& m = *impl_;
  ++m.stats.polls;
  m.takeInfo();
  m.takeDepth();
  m.takeMasks();
  const std::size_t delivered = m.match();
  m.readStatuses();
  return delivered;
}

bool FrameSubscriber::waitForData(double timeout_s) noexcept {
  const dds_return_t n =
      dds_waitset_wait(impl_->waitset, nullptr, 0, static_cast<dds_duration_t>(timeout_s * 1e9));
  return n > 0;
}

const FrameSubscriberStats& FrameSubscriber::stats() const noexcept {
  return impl_->stats;
}
const char* FrameSubscriber::lastRejectReason() const noexcept {
  return impl_->last_reason;
}

// ---------------------------------------------------------------------------------------
// FramePublisher

struct FramePublisher::Impl {
  DdsConfig config;
  const SystemTimeMap* system_time = nullptr;
  dds_entity_t depth_writer = 0;
  dds_entity_t info_writer = 0;
  dds_entity_t masks_writer = 0;
  Image image{};
  CameraInfo info{};
  Masks masks{};
  std::array<double, 5> distortion{};
  std::array<snbv_msgs_msg_dds__Detection_, kMaxDetections> detections{};
  std::vector<std::uint16_t> depth_mm;
  std::uint32_t seq = 0;
  FramePublisherStats stats;

  bool write(dds_entity_t w, const void* sample) noexcept {
    const dds_return_t r = dds_write(w, sample);
    if (r != DDS_RETCODE_OK) {
      ++stats.write_failures;
      return false;
    }
    return true;
  }
};

Result<std::unique_ptr<FramePublisher>, std::string> FramePublisher::create(
    Participant& participant, const SystemTimeMap* system_time) {
  const DdsConfig& c = participant.config();
  auto impl = std::make_unique<Impl>();
  impl->config = c;
  impl->system_time = system_time;
  auto writers = createCameraEndpoints(participant, true);
  if (!writers) return Err{writers.error()};
  impl->depth_writer = writers.value()[kDepth];
  impl->info_writer = writers.value()[kInfo];
  impl->masks_writer = writers.value()[kMasks];
  // Message templates: every buffer points at storage we own or at the caller's images.
  char* frame = const_cast<char*>(impl->config.camera_frame.c_str());
  impl->image.header.frame_id = frame;
  impl->image.encoding =
      const_cast<char*>(c.depth_encoding == DepthEncoding::k32FC1 ? kEncoding32F : kEncoding16U);
  impl->info.header.frame_id = frame;
  impl->info.distortion_model = const_cast<char*>("plumb_bob");
  impl->info.d._buffer = impl->distortion.data();
  impl->info.d._length = impl->info.d._maximum = 5;
  impl->masks.header.frame_id = frame;
  impl->masks.detections._buffer = impl->detections.data();
  impl->masks.detections._maximum = static_cast<std::uint32_t>(kMaxDetections);
  if (c.depth_encoding == DepthEncoding::k16UC1) {
    impl->depth_mm.resize(static_cast<std::size_t>(c.max_width_px) *
                          static_cast<std::size_t>(c.max_height_px));
  }
  return std::unique_ptr<FramePublisher>(new FramePublisher(std::move(impl)));
}

FramePublisher::FramePublisher(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}
FramePublisher::~FramePublisher() = default;

Status FramePublisher::publish(const DepthImage& depth, const InstanceMasks& masks) noexcept {
  const TimePoint wire =
      impl_->system_time != nullptr ? impl_->system_time->toSystem(depth.stamp) : depth.stamp;
  return publishAt(depth, masks, wire);
}

Status FramePublisher::publishAt(const DepthImage& depth, const InstanceMasks& masks,
                                 TimePoint wire_stamp) noexcept {
  Impl& m = *impl_;
  const PinholeIntrinsics& k = depth.intrinsics;
  const PinholeIntrinsics& kr = masks.intrinsics;
  if (k.width_px <= 0 || k.height_px <= 0 || k.width_px > m.config.max_width_px ||
      k.height_px > m.config.max_height_px || kr.width_px <= 0 || kr.height_px <= 0 ||
      kr.width_px > m.config.max_width_px || kr.height_px > m.config.max_height_px ||
      depth.depth_m == nullptr || masks.mask_index == nullptr || masks.mask_count < 0 ||
      masks.mask_count > InstanceMasks::kMaxMasks) {
    ++m.stats.too_large;
    return {StatusCode::kInvalidArgument,
            "frame publisher: image empty or larger than the configured maximum"};
  }
  const auto w = static_cast<std::uint32_t>(k.width_px);
  const auto h = static_cast<std::uint32_t>(k.height_px);
  const std::size_t px = static_cast<std::size_t>(w) * h;
  const auto stamp = toRosTime(wire_stamp);

  m.info.header.stamp = stamp;
  m.info.width = w;
  m.info.height = h;
  const double K[9] = {k.fx_px, 0.0, k.cx_px, 0.0, k.fy_px, k.cy_px, 0.0, 0.0, 1.0};
  const double R[9] = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  const double P[12] = {k.fx_px, 0.0, k.cx_px, 0.0, 0.0, k.fy_px, k.cy_px, 0.0, 0.0, 0.0, 1.0, 0.0};
  std::memcpy(m.info.k, K, sizeof K);
  std::memcpy(m.info.r, R, sizeof R);
  std::memcpy(m.info.p, P, sizeof P);

  m.image.header.stamp = stamp;
  m.image.width = w;
  m.image.height = h;
  m.image.is_bigendian = 0;
  if (m.config.depth_encoding == DepthEncoding::k32FC1) {
    m.image.step = w * 4u;
    // The image is only read by dds_write; the cast drops const for the C struct.
    m.image.data._buffer = reinterpret_cast<std::uint8_t*>(const_cast<float*>(depth.depth_m));
    m.image.data._length = m.image.data._maximum = static_cast<std::uint32_t>(px * sizeof(float));
  } else {
    for (std::size_t i = 0; i < px; ++i) {
      const float z = depth.depth_m[i];
      const float mm = std::isfinite(z) && z > 0.0f ? std::round(z * 1000.0f) : 0.0f;
      m.depth_mm[i] = static_cast<std::uint16_t>(std::min(mm, 65535.0f));
    }
    m.image.step = w * 2u;
    m.image.data._buffer = reinterpret_cast<std::uint8_t*>(m.depth_mm.data());
    m.image.data._length = m.image.data._maximum = static_cast<std::uint32_t>(px * sizeof(std::uint16_t));
  }

  m.masks.header.stamp = stamp;
  m.masks.seq = ++m.seq;
  m.masks.width = static_cast<std::uint32_t>(kr.width_px);
  m.masks.height = static_cast<std::uint32_t>(kr.height_px);
  m.masks.fx = kr.fx_px;
  m.masks.fy = kr.fy_px;
  m.masks.cx = kr.cx_px;
  m.masks.cy = kr.cy_px;
  m.masks.mask_index._buffer = const_cast<std::uint8_t*>(masks.mask_index);
  m.masks.mask_index._length = m.masks.mask_index._maximum = static_cast<std::uint32_t>(
      static_cast<std::size_t>(kr.width_px) * static_cast<std::size_t>(kr.height_px));
  m.masks.detections._length = static_cast<std::uint32_t>(masks.mask_count);
  for (int i = 0; i < masks.mask_count; ++i) {
    m.detections[static_cast<std::size_t>(i)] = {masks.detections[i].class_id, masks.detections[i].score};
  }
  m.masks.rgb_in_depth = toPose(masks.T_C_RGB);

  const bool ok =
      m.write(m.info_writer, &m.info) & m.write(m.depth_writer, &m.image) & m.write(m.masks_writer, &m.masks);
  // Borrowed buffers must not outlive the call in the template.
  m.image.data._buffer = nullptr;
  m.masks.mask_index._buffer = nullptr;
  if (!ok) return {StatusCode::kResourceExhausted, "frame publisher: a write timed out or failed"};
  ++m.stats.frames;
  return Status::ok();
}

const FramePublisherStats& FramePublisher::stats() const noexcept {
  return impl_->stats;
}

int FramePublisher::matchedReaders() const noexcept {
  // A frame is three samples: it reaches whole only the readers matched on every topic.
  // Discovery matches the three writers one by one (seconds apart under qemu), so the
  // depth writer's count alone let a first frame go out before its masks had a reader.
  int fewest = -1;
  for (const dds_entity_t w : {impl_->depth_writer, impl_->info_writer, impl_->masks_writer}) {
    dds_publication_matched_status_t st{};
    if (dds_get_publication_matched_status(w, &st) != DDS_RETCODE_OK) return 0;
    const int n = static_cast<int>(st.current_count);
    fewest = fewest < 0 ? n : std::min(fewest, n);
  }
  return std::max(fewest, 0);
}

}  // namespace snbv::dds
