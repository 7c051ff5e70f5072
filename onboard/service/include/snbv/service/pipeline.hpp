#pragma once
/// The onboard processing chain, the same code for the vehicle and the SIL:
///   frame ingest: depth + instance masks → SemanticLabeler (depth segments ∩ masks, map-
///   predicted instances) → DepthIntegrator (occupancy + labelled TSDF);
///   planning: NbvPlanner (S-NBV or a baseline) → trajectory to the next view;
///   control: the active trajectory sampled into setpoints.
/// The service runs the three parts on their own threads (snapshot hand-over between
/// ingest and planning); the lockstep SIL calls them in turn on one thread.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "snbv/common/clock.hpp"
#include "snbv/common/status.hpp"
#include "snbv/mapping/map.hpp"
#include "snbv/msgs/frames.hpp"
#include "snbv/msgs/vehicle.hpp"
#include "snbv/planning/nbv_planner.hpp"
#include "snbv/service/onboard_config.hpp"

namespace snbv {

struct PipelineStats {
  std::uint64_t frames = 0;
  std::uint64_t frames_rejected = 0;  ///< labeler or integrator refused the frame (counted there too)
  std::uint64_t plans = 0;
  std::uint64_t trajectories = 0;  ///< plans that gave a trajectory to fly
};

class OnboardPipeline {
 public:
  /// `targets`: COCO classes, in order. Allocates every buffer (maps, planner, labeler).
  [[nodiscard]] static Result<std::unique_ptr<OnboardPipeline>> create(const OnboardServiceConfig& config,
                                                                       std::span<const ClassId> targets,
                                                                       const Clock& clock);
  ~OnboardPipeline();

  /// Frame ingest (one thread): labels and integrates one frame; `depth.T_W_C` is the
  /// camera pose at capture. kInvalidArgument (counted, map untouched) for bad input.
  [[nodiscard]] Status ingest(const DepthImage& depth, const InstanceMasks& masks) noexcept;
  /// ingest() in two steps, for the threaded service: label() reads the map (predicted
  /// instances) and labels the frame (OpenCV's connected components allocate inside);
  /// integrateLabelled() fuses the labels of the last label() into the map (allocation-
  /// free; the only step that writes the map). Frame ingest thread only; same failures.
  [[nodiscard]] Status label(const DepthImage& depth, const InstanceMasks& masks) noexcept;
  [[nodiscard]] Status integrateLabelled(const DepthImage& depth) noexcept;

  /// Map snapshot (mapping/snapshot.hpp): load replaces the map (start-up, before any
  /// thread runs); save writes it atomically (the map must not change meanwhile).
  [[nodiscard]] Status loadMap(const char* path) noexcept;
  [[nodiscard]] Status saveMap(const char* path) const noexcept;

  /// Planning: one iteration from the vehicle's pose; the trajectory it returns becomes
  /// active at activate(). Not concurrent with ingest() (the map must not change).
  const planning::PlanResult& plan(const VehicleState& state, Deadline deadline) noexcept;
  /// plan() in two steps, for the threaded service: snapshot() copies what the next plan
  /// needs from the map (O(volume), ~10-20 ms; the map must not change during this call
  /// only), planOnSnapshot() plans on it without reading the map. Planning thread only.
  void snapshot() noexcept;
  const planning::PlanResult& planOnSnapshot(const VehicleState& state, Deadline deadline) noexcept;
  /// Makes the last plan's trajectory the one flown, starting at `now`.
  void activate(TimePoint now) noexcept;

  /// Control: the setpoint to fly at `now`: the active trajectory's sample, or a hold at
  /// its last viewpoint when it has ended, or, before the first trajectory, a hold where
  /// `state` first put the vehicle (never the origin of W).
  [[nodiscard]] Setpoint setpoint(TimePoint now, const VehicleState& state) noexcept;
  /// True when the active trajectory has been flown to its end (time to plan again).
  [[nodiscard]] bool trajectoryDone(TimePoint now) const noexcept;

  [[nodiscard]] const mapping::SemanticTsdfMap& map() const noexcept;
  [[nodiscard]] const planning::NbvPlanner& planner() const noexcept;
  [[nodiscard]] const PipelineStats& stats() const noexcept;

 private:
  struct Impl;
  explicit OnboardPipeline(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace snbv
