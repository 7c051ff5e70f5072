#include "dds_bridge.hpp"

#include <pthread.h>

#include <algorithm>
#include <cmath>

#include "snbv/msgs/coco.hpp"

namespace snbv::app {

DdsTelemetry::DdsTelemetry(dds::TelemetryPublisher& publisher, TelemetrySink& also,
                           std::vector<ClassId> targets, std::size_t max_path_poses,
                           const SystemTimeMap& system_time)
    : pub_(publisher), also_(also), system_time_(system_time), targets_(std::move(targets)) {
  reports_.resize(targets_.size());
  path_p_.reserve(max_path_poses);
  path_yaw_.reserve(max_path_poses);
}

void DdsTelemetry::pose(const VehicleState& state) noexcept {
  also_.pose(state);
  last_stamp_ = system_time_.toSystem(state.stamp);
  (void)pub_.publishPose(last_stamp_, state.p_W_B, state.q_W_B);  // failures counted by the publisher
}

void DdsTelemetry::path(const planning::Trajectory& trajectory, TimePoint since) noexcept {
  also_.path(trajectory, since);
  path_p_.clear();
  path_yaw_.clear();
  const double T = trajectory.duration_s();
  for (double t = 0.0; path_p_.size() < path_p_.capacity(); t += 0.25) {
    const Setpoint s = trajectory.sample(std::min(t, T));
    path_p_.push_back(s.p_W);
    path_yaw_.push_back(s.yaw_rad);
    if (t >= T) break;
  }
  (void)pub_.publishPath(system_time_.toSystem(since), path_p_, path_yaw_);
}

void DdsTelemetry::status(const MissionStatus& status) noexcept {
  also_.status(status);
  for (std::size_t k = 0; k < targets_.size(); ++k) {
    dds::TargetReport& r = reports_[k];
    r.class_name = className(targets_[k]);
    r.state = k < status.target_index ? dds::TargetState::kAcquired
              : k == status.target_index && status.mode == planning::Mode::kAcquisition
                  ? dds::TargetState::kFound
              : k == status.target_index ? dds::TargetState::kSearching
                                         : dds::TargetState::kPending;
  }
  dds::StatusReport rep;
  rep.stamp = last_stamp_;
  rep.mode = status.holding && status.mode != planning::Mode::kDone ? "hold" : toString(status.mode);
  rep.target_index = static_cast<std::uint32_t>(status.target_index);
  rep.targets = reports_;
  rep.link_state = toString(status.link);
  // The counter rows that name a status field (snbv/service/counters.hpp), summed.
  const StatusCounters sc = statusCounters(last_counters_);
  rep.frames_integrated = sc.frames_integrated;
  rep.frames_dropped = sc.frames_dropped;
  rep.plans = sc.plans;
  rep.overruns = sc.overruns;
  (void)pub_.publishStatus(rep);
}

void DdsTelemetry::counters(const ServiceCounters& counters) noexcept {
  also_.counters(counters);
  last_counters_ = counters;
}

void DdsTelemetry::mesh(const mapping::Mesh& mesh) noexcept {
  also_.mesh(mesh);
  (void)pub_.publishMesh(last_stamp_, mesh.vertices_W, mesh.colours);
}

Result<std::unique_ptr<DdsFrameThread>, std::string> DdsFrameThread::create(dds::Participant& participant,
                                                                            OnboardService& service,
                                                                            SystemTimeMap& system_time) {
  std::unique_ptr<DdsFrameThread> t(new DdsFrameThread());
  t->system_time_ = &system_time;
  auto sub = dds::FrameSubscriber::create(
      participant,
      [&service](const DepthImage& depth, const InstanceMasks& masks) {
        (void)service.pushFrame(depth, masks);  // a drop or rejection is counted by the service
      },
      &system_time);
  if (!sub) return Err{sub.error()};
  t->subscriber_ = std::move(sub).value();
  return t;
}

void DdsFrameThread::start() {
  running_.store(true);
  thread_ = std::thread([this] {
    pthread_setname_np(pthread_self(), "snbv-dds-in");
    while (running_.load(std::memory_order_relaxed)) {
      (void)system_time_->refresh();
      if (subscriber_->waitForData(0.1)) (void)subscriber_->poll();
    }
  });
}

void DdsFrameThread::stop() noexcept {
  running_.store(false);
  if (thread_.joinable()) thread_.join();
}

DdsFrameThread::~DdsFrameThread() {
  stop();
}

}  // namespace snbv::app
