#pragma once
/// CanLinkedVehicle: the SIL vehicle behind the real autopilot link, in one process and
/// one thread. It owns the emulated CAN bus (hub + two ports, pumped from the caller's
/// thread: no hub thread, no sleeps), the companion's `AutopilotLink` and the
/// `EmulatedAutopilot`, which flies the caller's `VehicleDynamics` through a `DynamicsPort`.
/// With `link.transport: udp` the two ends talk MAVLink over two UDP sockets on 127.0.0.1
/// instead (loopback delivers within the sending call, so the lockstep stays exact), and
/// `link.autopilot: px4` makes the autopilot the PX4 profile: airborne in POSCTL, switched
/// to OFFBOARD by its (simulated) pilot once the companion's setpoint stream allows it.
/// Every setpoint the onboard side gives goes ENU → MAVLink NED → DroneCAN tunnel frames →
/// autopilot → dynamics; the state comes back the same way (LOCAL_POSITION_NED,
/// ATTITUDE_QUATERNION, HEARTBEAT) into the link.
///
/// Time: the caller's ManualClock, set by step(now). The dynamics are advanced by the
/// caller (or the LockstepLoop), not here.
///
/// CanLinkedOnboard wraps a mission's OnboardSide for the LockstepLoop so that its
/// setpoints fly through the link and it flies on the state the link reports: the loop's
/// vehicle flies what the autopilot commanded, not what the planner asked for, and the
/// planner, the trajectory and the map's image poses use the autopilot's reported state
/// (LOCAL_POSITION_NED + ATTITUDE_QUATERNION), never the simulator's. The images
/// themselves are rendered at the true pose (that is the world).
///
/// Memory: the bus rings and link buffers are allocated at construction (a few hundred
/// kB); step() and sendSetpoint() allocate nothing and cost O(frames on the bus).

#include <cstdint>
#include <memory>
#include <string>

#include "snbv/common/clock.hpp"
#include "snbv/common/status.hpp"
#include "snbv/firmware_bridge/autopilot_link.hpp"
#include "snbv/firmware_bridge/config.hpp"
#include "snbv/firmware_bridge/dronecan_node.hpp"
#include "snbv/firmware_bridge/emulated_bus.hpp"
#include "snbv/firmware_bridge/udp_transport.hpp"
#include "snbv/sim_autopilot/dynamics_port.hpp"
#include "snbv/sim_autopilot/emulated_autopilot.hpp"
#include "snbv/sim_hil/lockstep.hpp"
#include "snbv/sim_hil/vehicle_dynamics.hpp"

namespace snbv::sim {

struct CanLinkedVehicleConfig {
  /// The companion's link parameters (transport: udp → UDP on loopback, anything else the
  /// in-process emulated bus; bus path and UDP addresses are ignored; `autopilot` picks the
  /// emulator's profile). Node ids and MAVLink ids must match `autopilot`'s.
  LinkConfig link;
  AutopilotConfig autopilot;
  /// Directory for the bus's AF_UNIX socket files; empty: a fresh temporary directory,
  /// removed with the object. Paths must stay under 100 bytes.
  std::string socket_dir;
};

/// Counters of the three bus endpoints.
struct CanLinkedBusStats {
  HubStats hub;
  BusStats companion;
  BusStats autopilot;
};

class CanLinkedVehicle {
 public:
  /// `clock` and `dynamics` outlive the object. Nothing is opened yet (see open()).
  /// Allocates the bus rings and the socket directory.
  CanLinkedVehicle(const CanLinkedVehicleConfig& config, ManualClock& clock, VehicleDynamics& dynamics);
  ~CanLinkedVehicle();
  CanLinkedVehicle(const CanLinkedVehicle&) = delete;
  CanLinkedVehicle& operator=(const CanLinkedVehicle&) = delete;

  /// Binds the hub and both ports and joins them. kIoError when a socket cannot be
  /// created or bound (no socket directory, path too long).
  [[nodiscard]] Status open() noexcept;

  /// The onboard side's goal, streamed by the link from the next step() on.
  /// kUnavailable while the link is down or holding after a recovery, or the companion is
  /// stopped; kInvalidArgument for non-finite values (all counted in linkStats()).
  [[nodiscard]] Status sendSetpoint(const Setpoint& sp) noexcept;
  /// Stops the setpoint stream (the companion keeps its heartbeat): the autopilot's
  /// position target is held (velocity targets time out after 3 s); a setpoint-loss failsafe
  /// follows only when `autopilot.companion_failsafe` is on.
  void clearSetpoint() noexcept { link_->clearSetpoint(); }

  /// One lockstep cycle at `now` (sets the clock): the companion's link receives the
  /// autopilot's frames and sends what is due, then the autopilot receives, commands the
  /// dynamics and reports. O(frames), allocation-free, never blocks.
  void step(TimePoint now) noexcept;

  /// Fault injection: a stopped end neither sends nor receives (its frames queue up at
  /// the bus, bounded by the rings, and the overflow is counted).
  void setCompanionRunning(bool running) noexcept { companion_running_ = running; }
  void setAutopilotRunning(bool running) noexcept { autopilot_running_ = running; }

  /// Commands (arm, GUIDED, takeoff, land), resumeAfterRecovery(), vehicleState().
  [[nodiscard]] AutopilotLink& link() noexcept { return *link_; }
  [[nodiscard]] const AutopilotLink& link() const noexcept { return *link_; }
  [[nodiscard]] LinkState linkState() const noexcept { return link_->state(); }
  [[nodiscard]] const LinkStats& linkStats() const noexcept { return link_->stats(); }
  [[nodiscard]] const EmulatedAutopilot& autopilot() const noexcept { return *autopilot_; }
  /// "dronecan" or "udp".
  [[nodiscard]] const char* transportName() const noexcept { return link_->transport().name(); }
  [[nodiscard]] const DynamicsPort& port() const noexcept { return port_; }
  [[nodiscard]] CanLinkedBusStats busStats() const noexcept;
  [[nodiscard]] std::uint64_t cycles() const noexcept { return cycles_; }

  /// The vehicle state the link reports (LOCAL_POSITION_NED + ATTITUDE_QUATERNION as
  /// decoded by AutopilotLink), propagated from its stamp to `at` at constant velocity and
  /// body rate (reports come at the autopilot's telemetry rate, 20 Hz by default; at most
  /// 0.5 s is propagated) and stamped `at`. False before the first report. O(1), no
  /// allocation. This, not VehicleDynamics::state(), is what the onboard side flies on.
  [[nodiscard]] bool estimatedState(TimePoint at, VehicleState& out) const noexcept;
  /// The camera's extrinsic on the body (the onboard side's calibration: the dynamics'
  /// T_B_C), to pose images from estimatedState().
  [[nodiscard]] const Eigen::Isometry3d& T_B_C() const noexcept { return T_B_C_; }

 private:
  struct SocketDir {
    explicit SocketDir(const std::string& requested);
    ~SocketDir();
    SocketDir(const SocketDir&) = delete;
    SocketDir& operator=(const SocketDir&) = delete;
    [[nodiscard]] std::string file(const char* name) const { return path + "/" + name; }
    std::string path;
    bool owned = false;
  };

  SocketDir dir_;  // first: removed after the sockets are closed
  ManualClock& clock_;
  DynamicsPort port_;
  EmulatedBusHub hub_;
  EmulatedBusPort companion_port_;
  EmulatedBusPort autopilot_port_;
  std::unique_ptr<UdpTransport> companion_udp_;  // transport: udp only
  std::unique_ptr<UdpTransport> autopilot_udp_;
  std::unique_ptr<AutopilotLink> link_;
  std::unique_ptr<EmulatedAutopilot> autopilot_;
  Eigen::Isometry3d T_B_C_;
  bool open_ = false;
  bool companion_running_ = true;
  bool autopilot_running_ = true;
  std::uint64_t cycles_ = 0;
};

/// A mission's onboard side behind a CanLinkedVehicle, flying on what the link reports:
///  - onControl: the inner side gets CanLinkedVehicle::estimatedState() at the tick (not
///    the loop's true state); its setpoint goes to the link, the link and the autopilot
///    step at that instant, and the loop applies what the autopilot commands the dynamics.
///  - onFrame: the inner side gets the depth image and instance masks (views of the loop's
///    frame) posed at estimatedState(stamp) × T_B_C, with that state; the frame's
///    privileged buffers (true depth, object images) are not passed on (empty).
///  - Until the first report the inner side is not called: frames are dropped, no plan
///    starts and the autopilot holds (both counted).
/// The loop's true state is used only for its time stamp. Adds no allocation of its own.
class CanLinkedOnboard final : public OnboardSide {
 public:
  /// Both references outlive the wrapper.
  CanLinkedOnboard(OnboardSide& inner, CanLinkedVehicle& vehicle) noexcept
      : inner_(inner), vehicle_(vehicle) {}

  void onFrame(const SimFrame& frame, const VehicleState& truth) override;
  Setpoint onControl(const VehicleState& truth) override;
  bool planDue(TimePoint now) override { return has_state_ && inner_.planDue(now); }
  void plan(TimePoint now) override { inner_.plan(now); }
  void planReady(TimePoint now) override { inner_.planReady(now); }

  /// Setpoints the link refused (before first contact, while down or holding).
  [[nodiscard]] std::uint64_t refused() const noexcept { return refused_; }
  /// Frames dropped and control ticks held because the link had reported no state yet.
  [[nodiscard]] std::uint64_t framesWithoutState() const noexcept { return frames_without_state_; }
  [[nodiscard]] std::uint64_t ticksWithoutState() const noexcept { return ticks_without_state_; }
  /// The frame the inner side got last (views only), for tests.
  [[nodiscard]] const SimFrame& lastFrameSeen() const noexcept { return view_; }

 private:
  OnboardSide& inner_;
  CanLinkedVehicle& vehicle_;
  SimFrame view_;  // depth + masks views of the loop's frame, posed from the link's state
  bool has_state_ = false;
  std::uint64_t refused_ = 0;
  std::uint64_t frames_without_state_ = 0;
  std::uint64_t ticks_without_state_ = 0;
};

}  // namespace snbv::sim
