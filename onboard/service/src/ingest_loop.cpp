#include "ingest_loop.hpp"

#include <mutex>

namespace snbv::service_detail {

namespace {

Eigen::Isometry3d cameraInBody(const FramePoseConfig& c) noexcept {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(c.camera_q_B_wxyz[0], c.camera_q_B_wxyz[1], c.camera_q_B_wxyz[2],
                                  c.camera_q_B_wxyz[3])
                   .normalized()
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(c.camera_p_B_m[0], c.camera_p_B_m[1], c.camera_p_B_m[2]);
  return T;
}

}  // namespace

void PoseFeed::onPosition(TimePoint t, const Eigen::Vector3d& p_W_B) noexcept {
  std::lock_guard<PiMutex> lock(mutex_);
  (void)history_.addPosition(t, p_W_B);  // refusals are counted by the history
}

void PoseFeed::onAttitude(TimePoint t, const Eigen::Quaterniond& q_W_B) noexcept {
  std::lock_guard<PiMutex> lock(mutex_);
  (void)history_.addAttitude(t, q_W_B);
}

PoseLookup PoseFeed::lookup(TimePoint t, Eigen::Isometry3d& T_W_B) noexcept {
  std::lock_guard<PiMutex> lock(mutex_);
  return history_.lookup(t, T_W_B);
}

IngestLoop::IngestLoop(ServiceState& s)
    : s_(s),
      pose_feed_(static_cast<std::size_t>(s.config.service.frame_pose.history_samples),
                 s.config.service.frame_pose.max_gap_s),
      T_B_C_(cameraInBody(s.config.service.frame_pose)),
      pose_wait_(fromSeconds(s.config.service.frame_pose.wait_s)),
      max_age_(fromSeconds(s.config.service.max_frame_age_s)) {}

void IngestLoop::run() noexcept {
  s_.configureThread(ServiceThread::kIngest);
  ThreadHealth& h = s_.healthOf(ServiceThread::kIngest);
  while (!s_.stop_ingest.load(std::memory_order_acquire)) {
    h.ping(s_.clock.now());
    s_.maybeStall(ServiceThread::kIngest);
    FrameQueue::Slot* slot = s_.frames.pop();
    if (slot == nullptr) {
      (void)s_.frames.wait(s_.idle_wake);
      continue;
    }
    if (s_.clock.now() - slot->depth.stamp > max_age_) {  // rule 2: too old to be worth integrating
      s_.cells.frames_dropped_stale.fetch_add(1, std::memory_order_relaxed);
      s_.frames.release(slot);
    } else if (s_.config.service.frame_pose.source == FramePoseSource::kAutopilot &&
               !poseFrame(slot->depth)) {
      s_.frames.release(slot);  // never fused with a guessed pose (counted)
    } else {
      integrate(slot);
    }
  }
  h.ping(s_.clock.now());
}

void IngestLoop::integrate(FrameQueue::Slot* slot) noexcept {
  ServiceCounterCells& c = s_.cells;
  const TimePoint start = s_.clock.now();  // the cycle's work (a wait for the pose stream is not)
  s_.observe(ServiceThread::kIngest, CycleStage::kBegin);
  Status st = s_.pipeline->label(slot->depth, slot->masks);
  s_.observe(ServiceThread::kIngest, CycleStage::kLabelled);
  if (st.isOk()) {
    const TimePoint before_lock = s_.clock.now();
    std::lock_guard<PiMutex> lock(s_.map_mutex);
    storeMax(c.map_lock_wait_max_s, toSeconds(s_.clock.now() - before_lock));
    st = s_.pipeline->integrateLabelled(slot->depth);
    const mapping::MapStats ms = s_.pipeline->map().stats();
    c.map_blocks_in_use.store(ms.blocks_in_use, std::memory_order_relaxed);
    c.map_blocks_high_water.store(ms.blocks_high_water, std::memory_order_relaxed);
    c.map_blocks_evicted.store(ms.blocks_evicted, std::memory_order_relaxed);
    c.map_blocks_refused.store(ms.blocks_refused, std::memory_order_relaxed);
  }
  s_.frames.release(slot);
  if (st.isOk() || st.code() == StatusCode::kResourceExhausted) {
    c.frames_integrated.fetch_add(1, std::memory_order_relaxed);
  } else {
    c.frames_rejected.fetch_add(1, std::memory_order_relaxed);
  }
  s_.cyclesOf(ServiceThread::kIngest).record(s_.clock.now() - start);
  s_.observe(ServiceThread::kIngest, CycleStage::kEnd);
}

bool IngestLoop::poseFrame(DepthImage& depth) noexcept {
  Eigen::Isometry3d T_W_B;
  PoseLookup r = pose_feed_.lookup(depth.stamp, T_W_B);
  const TimePoint give_up = s_.clock.now() + pose_wait_;
  while ((r == PoseLookup::kAfterHistory || r == PoseLookup::kEmpty) &&
         !s_.stop_ingest.load(std::memory_order_relaxed)) {
    const TimePoint now = s_.clock.now();
    if (now >= give_up ||
        !s_.clock.waitUntil(std::min(give_up, now + Duration(std::chrono::milliseconds(5)))))
      break;
    r = pose_feed_.lookup(depth.stamp, T_W_B);
  }
  if (r == PoseLookup::kOk) {
    depth.T_W_C = T_W_B * T_B_C_;
    return true;
  }
  (r == PoseLookup::kGap ? s_.cells.frames_pose_gap : s_.cells.frames_pose_outside)
      .fetch_add(1, std::memory_order_relaxed);
  return false;
}

}  // namespace snbv::service_detail
