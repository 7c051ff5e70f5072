#include "snbv/service/pipeline.hpp"

#include <climits>
#include <cmath>

#include "snbv/mapping/integrator.hpp"
#include "snbv/mapping/snapshot.hpp"
#include "snbv/perception/semantic_labeler.hpp"

namespace snbv {

struct OnboardPipeline::Impl {
  Impl(const OnboardServiceConfig& c, const Clock& clk)
      : config(c),
        clock(clk),
        labeler(c.perception),
        labels(c.perception.camera.depth_width_px, c.perception.camera.depth_height_px) {
    predicted.resize(static_cast<std::size_t>(c.perception.camera.depth_width_px) *
                     static_cast<std::size_t>(c.perception.camera.depth_height_px));
  }

  /// Per depth pixel, the instance the labelled map holds at the measured surface point,
  /// so that masks continue the instances already in the map (stable ids across frames).
  void predictInstances(const DepthImage& depth) {
    const PinholeIntrinsics& k = depth.intrinsics;
    const Eigen::Isometry3f T = depth.T_W_C.cast<float>();
    mapping::GridIndex cached_block{INT32_MIN, INT32_MIN, INT32_MIN};
    std::uint32_t cached_slot = mapping::kNoSlot;
    for (int v = 0; v < k.height_px; ++v) {
      for (int u = 0; u < k.width_px; ++u) {
        const auto i =
            static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width_px) + static_cast<std::size_t>(u);
        const float z = depth.depth_m[i];
        std::uint16_t id = kNoInstance;
        if (z > 0.0f && std::isfinite(z)) {
          const Eigen::Vector3f p_C(static_cast<float>((u - k.cx_px) / k.fx_px) * z,
                                    static_cast<float>((v - k.cy_px) / k.fy_px) * z, z);
          // map->labelAt(p_W).instance, with the block lookup shared by the neighbouring
          // pixels that fall into the same block (most of them): one hash probe per run.
          const mapping::GridIndex v_W = map->voxelIndexOf(T * p_C);
          const mapping::GridIndex b = map->blockOfVoxel(v_W);
          if (!(b == cached_block)) {
            cached_block = b;
            cached_slot = map->findBlock(b);
          }
          id = cached_slot != mapping::kNoSlot
                   ? map->labelBlock(cached_slot)[map->linearInBlock(v_W)].instance
                   : mapping::LabelVoxel{}.instance;
        }
        predicted[i] = id;
      }
    }
  }

  OnboardServiceConfig config;
  const Clock& clock;
  std::unique_ptr<mapping::SemanticTsdfMap> map;
  std::unique_ptr<mapping::DepthIntegrator> integrator;
  std::unique_ptr<planning::NbvPlanner> planner;
  SemanticLabeler labeler;
  LabelFrame labels;
  std::vector<std::uint16_t> predicted;
  bool labelled = false;  // label() succeeded and integrateLabelled() has not run yet
  planning::Trajectory active;
  TimePoint active_since{};
  bool has_active = false;
  Eigen::Vector3d hold_p_W = Eigen::Vector3d::Zero();  ///< valid once has_hold
  double hold_yaw_rad = 0.0;
  bool has_hold = false;
  PipelineStats stats;
};

OnboardPipeline::OnboardPipeline(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OnboardPipeline::~OnboardPipeline() = default;

Result<std::unique_ptr<OnboardPipeline>> OnboardPipeline::create(const OnboardServiceConfig& config,
                                                                 std::span<const ClassId> targets,
                                                                 const Clock& clock) {
  auto impl = std::make_unique<Impl>(config, clock);
  auto map = mapping::SemanticTsdfMap::create(config.mapping);
  if (!map) return Err{map.error()};
  impl->map = std::move(map).value();
  auto integrator = mapping::DepthIntegrator::create(*impl->map);
  if (!integrator) return Err{integrator.error()};
  impl->integrator = std::move(integrator).value();
  auto planner = planning::NbvPlanner::create(config.planning, config.perception.camera,
                                              config.mapping.voxel_size_m, targets, clock);
  if (!planner) return Err{planner.error()};
  impl->planner = std::move(planner).value();
  return std::unique_ptr<OnboardPipeline>(new OnboardPipeline(std::move(impl)));
}

Status OnboardPipeline::ingest(const DepthImage& depth, const InstanceMasks& masks) noexcept {
  const Status labelled = label(depth, masks);
  if (!labelled.isOk()) return labelled;
  return integrateLabelled(depth);
}

Status OnboardPipeline::label(const DepthImage& depth, const InstanceMasks& masks) noexcept {
  Impl& m = *impl_;
  ++m.stats.frames;
  m.labelled = false;
  const PinholeIntrinsics& k = depth.intrinsics;
  if (depth.depth_m == nullptr || k.width_px != m.labels.widthPx() || k.height_px != m.labels.heightPx()) {
    ++m.stats.frames_rejected;
    return {StatusCode::kInvalidArgument, "depth frame of the wrong size"};
  }
  m.predictInstances(depth);
  const Status labelled = m.labeler.label(depth, masks, m.predicted.data(), m.labels);
  if (!labelled.isOk()) {
    ++m.stats.frames_rejected;
    return labelled;
  }
  m.labelled = true;
  return Status::ok();
}

Status OnboardPipeline::integrateLabelled(const DepthImage& depth) noexcept {
  Impl& m = *impl_;
  if (!m.labelled) return {StatusCode::kInvalidArgument, "no labelled frame to integrate"};
  m.labelled = false;
  const LabelImage view = m.labels.view();
  const Status integrated = m.integrator->integrate(depth, &view);
  if (integrated.code() == StatusCode::kInvalidArgument) ++m.stats.frames_rejected;
  return integrated;
}

const planning::PlanResult& OnboardPipeline::plan(const VehicleState& state, Deadline deadline) noexcept {
  Impl& m = *impl_;
  ++m.stats.plans;
  const Eigen::Vector3d x_B = state.q_W_B * Eigen::Vector3d::UnitX();
  const planning::Viewpoint current{state.p_W_B, std::atan2(x_B.y(), x_B.x())};
  const planning::PlanResult& r = m.planner->plan(*m.map, current, deadline);
  if (!r.trajectory.empty() && r.trajectory.duration_s() > 0.0) ++m.stats.trajectories;
  return r;
}

void OnboardPipeline::snapshot() noexcept {
  impl_->planner->snapshot(*impl_->map);
}

const planning::PlanResult& OnboardPipeline::planOnSnapshot(const VehicleState& state,
                                                            Deadline deadline) noexcept {
  Impl& m = *impl_;
  ++m.stats.plans;
  const Eigen::Vector3d x_B = state.q_W_B * Eigen::Vector3d::UnitX();
  const planning::Viewpoint current{state.p_W_B, std::atan2(x_B.y(), x_B.x())};
  const planning::PlanResult& r = m.planner->plan(current, deadline);
  if (!r.trajectory.empty() && r.trajectory.duration_s() > 0.0) ++m.stats.trajectories;
  return r;
}

void OnboardPipeline::activate(TimePoint now) noexcept {
  Impl& m = *impl_;
  const planning::PlanResult& r = m.planner->last();
  if (!r.trajectory.empty()) {
    m.active = r.trajectory;
    m.active_since = now;
    m.has_active = true;
    const planning::Viewpoint& end = r.trajectory.viewpoint(r.trajectory.viewpointCount() - 1);
    m.hold_p_W = end.p_W;
    m.hold_yaw_rad = end.yaw_rad;
    m.has_hold = true;
  }
}

Setpoint OnboardPipeline::setpoint(TimePoint now, const VehicleState& state) noexcept {
  Impl& m = *impl_;
  if (!m.has_active && !m.has_hold) {
    const Eigen::Vector3d x_B = state.q_W_B * Eigen::Vector3d::UnitX();
    m.hold_p_W = state.p_W_B;
    m.hold_yaw_rad = std::atan2(x_B.y(), x_B.x());
    m.has_hold = true;
  }
  if (!m.has_active) {
    Setpoint hold;
    hold.stamp = now;
    hold.p_W = m.hold_p_W;
    hold.yaw_rad = m.hold_yaw_rad;
    return hold;
  }
  return m.active.sample(toSeconds(now - m.active_since), now);
}

bool OnboardPipeline::trajectoryDone(TimePoint now) const noexcept {
  const Impl& m = *impl_;
  return !m.has_active || toSeconds(now - m.active_since) >= m.active.duration_s();
}

Status OnboardPipeline::loadMap(const char* path) noexcept {
  return mapping::loadSnapshot(path, *impl_->map);
}
Status OnboardPipeline::saveMap(const char* path) const noexcept {
  return mapping::saveSnapshot(*impl_->map, path);
}

const mapping::SemanticTsdfMap& OnboardPipeline::map() const noexcept {
  return *impl_->map;
}
const planning::NbvPlanner& OnboardPipeline::planner() const noexcept {
  return *impl_->planner;
}
const PipelineStats& OnboardPipeline::stats() const noexcept {
  return impl_->stats;
}

}  // namespace snbv
