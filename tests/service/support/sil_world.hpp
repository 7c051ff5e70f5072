#pragma once
// Test and benchmark support (not flight code): the SIL world in real time, on a thread of
// its own, for a service running in the same process or in a child process. It owns the
// emulated CAN bus hub (its own thread), the emulated autopilot on its own bus port flying
// the SIL dynamics, and optionally the ray-cast camera, whose frames it hands to a callback
// (the service's pushFrame) at the camera rate. Time: its own SteadyClock.

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "snbv/common/clock.hpp"
#include "snbv/firmware_bridge/emulated_bus.hpp"
#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/sim_autopilot/dynamics_port.hpp"
#include "snbv/sim_autopilot/emulated_autopilot.hpp"
#include "snbv/sim_hil/camera.hpp"
#include "snbv/sim_hil/scene.hpp"
#include "snbv/sim_hil/vehicle_dynamics.hpp"

namespace snbv::testing {

struct SilWorldOptions {
  std::string scene;            ///< scene name under config/scenes
  double camera_rate_hz = 5.0;  ///< 0: no camera
  double step_hz = 200.0;       ///< world loop: dynamics + autopilot
  std::string socket_dir;       ///< where the hub's socket lives (must exist)
  /// The autopilot's end of a MAVLink byte stream (UDP, a pty; outlives the world, used by
  /// the world thread only); null: the emulated CAN bus.
  LinkTransport* autopilot_stream = nullptr;
  bool px4 = false;  ///< the PX4 profile (on a stream): airborne in POSCTL, the pilot's offboard switch
};

class SilWorld {
 public:
  using FrameCallback = std::function<void(const DepthImage&, const InstanceMasks&)>;

  /// Loads the scene, builds camera, dynamics and autopilot; sets `onboard`'s planning
  /// bounds from the room (as the mission runner does). Returns nullptr with `error` set.
  static std::unique_ptr<SilWorld> create(const SilWorldOptions& options, OnboardConfig& onboard,
                                          std::string& error);
  ~SilWorld();

  /// The hub's socket path: the service's bus port connects there (CAN only).
  [[nodiscard]] std::string hubPath() const;
  /// Starts the hub and the world thread. `on_frame` is called on the world thread.
  bool start(FrameCallback on_frame);
  void stop();

  /// The pilot's mode switch, applied on the world thread at its next step. After a switch
  /// to GUIDED the world records where the vehicle was and the first setpoint the autopilot
  /// accepted after it (firstSetpointAfterGuided()).
  void pilotSetMode(sim::CopterMode mode) noexcept { requested_mode_.store(static_cast<int>(mode)); }
  /// False until a setpoint was accepted after the last pilotSetMode(kGuided).
  bool firstSetpointAfterGuided(Eigen::Vector3d& vehicle_p_W, Eigen::Vector3d& setpoint_p_W) const;
  [[nodiscard]] std::uint64_t frames() const noexcept { return frames_.load(); }
  [[nodiscard]] std::uint64_t autopilotSetpoints() const noexcept { return setpoints_.load(); }

 private:
  SilWorld() = default;
  void loop();

  SilWorldOptions options_;
  OnboardConfig onboard_;
  SteadyClock clock_;
  sim::Scene scene_;
  std::unique_ptr<sim::SimCamera> camera_;
  sim::SimFrame frame_;
  std::unique_ptr<sim::VehicleDynamics> dynamics_;
  std::unique_ptr<sim::DynamicsPort> port_;
  std::unique_ptr<EmulatedBusHub> hub_;
  std::unique_ptr<EmulatedBusPort> autopilot_port_;
  std::unique_ptr<sim::EmulatedAutopilot> autopilot_;
  FrameCallback on_frame_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<std::uint64_t> frames_{0};
  std::atomic<std::uint64_t> setpoints_{0};
  std::atomic<int> requested_mode_{-1};
  mutable std::mutex mode_mutex_;
  bool watching_ = false;
  bool seen_after_guided_ = false;
  std::uint64_t accepted_at_guided_ = 0;
  Eigen::Vector3d vehicle_at_guided_p_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d first_after_guided_p_W_ = Eigen::Vector3d::Zero();
};

/// A fresh temporary directory, removed (with its contents) on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  [[nodiscard]] const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
};

/// Resident set size of this process [bytes] (/proc/self/statm).
[[nodiscard]] std::size_t residentBytes();

}  // namespace snbv::testing
