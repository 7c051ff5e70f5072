#include "snbv/sim_autopilot/can_linked_vehicle.hpp"

#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace snbv::sim {
namespace {

EmulatedBusOptions busOptions(const LinkConfig& c) {
  EmulatedBusOptions o;
  o.tx_ring = static_cast<std::size_t>(c.tx_ring_frames > 0 ? c.tx_ring_frames : 256);
  o.rx_ring = static_cast<std::size_t>(c.rx_ring_frames > 0 ? c.rx_ring_frames : 256);
  o.tx_retry_timeout = fromSeconds(c.tx_retry_timeout_s);
  o.fd = c.can_fd;
  return o;
}

}  // namespace

CanLinkedVehicle::SocketDir::SocketDir(const std::string& requested) {
  if (!requested.empty()) {
    path = requested;
    return;
  }
  std::error_code ec;
  std::string tmpl = (std::filesystem::temp_directory_path(ec) / "snbvsilXXXXXX").string();
  if (!ec && ::mkdtemp(tmpl.data()) != nullptr) {
    path = tmpl;
    owned = true;
  }
}

CanLinkedVehicle::SocketDir::~SocketDir() {
  if (!owned) return;
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

CanLinkedVehicle::CanLinkedVehicle(const CanLinkedVehicleConfig& config, ManualClock& clock,
                                   VehicleDynamics& dynamics)
    : dir_(config.socket_dir),
      clock_(clock),
      port_(dynamics, config.autopilot.ground_z_m),
      hub_(dir_.file("hub")),
      companion_port_(clock, dir_.file("hub"), dir_.file("companion"), busOptions(config.link)),
      autopilot_port_(clock, dir_.file("hub"), dir_.file("autopilot"), busOptions(config.link)),
      T_B_C_(dynamics.config().T_B_C) {
  AutopilotConfig ap = config.autopilot;
  if (config.link.autopilot == AutopilotKind::kPx4) {
    ap.profile = AutopilotProfile::kPx4;
    ap.auto_offboard_request = true;  // the pilot's offboard switch, under PX4's entry rule
  }
  if (config.link.transport == LinkTransportKind::kUdp) {
    UdpOptions o;
    o.bind = "127.0.0.1:0";
    companion_udp_ = std::make_unique<UdpTransport>(o);
    autopilot_udp_ = std::make_unique<UdpTransport>(o);  // its remote is set at open()
    link_ = std::make_unique<AutopilotLink>(config.link, *companion_udp_, clock);
    autopilot_ = std::make_unique<EmulatedAutopilot>(ap, *autopilot_udp_, clock, port_);
  } else {
    link_ = std::make_unique<AutopilotLink>(config.link, companion_port_, clock);
    autopilot_ = std::make_unique<EmulatedAutopilot>(ap, autopilot_port_, clock, port_);
  }
}

CanLinkedVehicle::~CanLinkedVehicle() = default;

Status CanLinkedVehicle::open() noexcept {
  if (open_) return Status::ok();
  if (companion_udp_) {
    if (Status s = companion_udp_->open(); !s.isOk()) return s;
    autopilot_udp_->setRemote("127.0.0.1:" + std::to_string(companion_udp_->localPort()));
    if (Status s = autopilot_udp_->open(); !s.isOk()) return s;
    open_ = true;
    return Status::ok();
  }
  if (dir_.path.empty()) return {StatusCode::kIoError, "can-linked vehicle: no socket directory"};
  if (Status s = hub_.open(); !s.isOk()) return s;
  for (EmulatedBusPort* p : {&companion_port_, &autopilot_port_}) {
    if (Status s = p->open(); !s.isOk()) return s;
    p->setLockstepHub(&hub_);
  }
  hub_.pump();  // learn both peers before the first frame
  open_ = true;
  return Status::ok();
}

Status CanLinkedVehicle::sendSetpoint(const Setpoint& sp) noexcept {
  if (!companion_running_) return {StatusCode::kUnavailable, "can-linked vehicle: companion stopped"};
  return link_->setSetpoint(sp);
}

void CanLinkedVehicle::step(TimePoint now) noexcept {
  clock_.advanceTo(now);
  if (!open_) return;
  if (companion_running_) link_->spinOnce();
  if (autopilot_running_) autopilot_->spinOnce();
  ++cycles_;
}

CanLinkedBusStats CanLinkedVehicle::busStats() const noexcept {
  return {hub_.stats(), companion_port_.stats(), autopilot_port_.stats()};
}

bool CanLinkedVehicle::estimatedState(TimePoint at, VehicleState& out) const noexcept {
  if (!link_->vehicleState(out)) return false;
  const double dt = std::clamp(toSeconds(at - out.stamp), 0.0, 0.5);
  out.p_W_B += out.v_W * dt;
  const double angle = out.omega_B.norm() * dt;
  if (angle > 0.0) {
    out.q_W_B =
        (out.q_W_B * Eigen::Quaterniond(Eigen::AngleAxisd(angle, out.omega_B.normalized()))).normalized();
  }
  out.stamp = at;
  return true;
}

void CanLinkedOnboard::onFrame(const SimFrame& frame, const VehicleState& truth) {
  (void)truth;  // the world rendered the frame at the true pose; the onboard side never sees it
  VehicleState estimate;
  if (!vehicle_.estimatedState(frame.depth.stamp, estimate)) {
    ++frames_without_state_;
    return;
  }
  Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
  T_W_B.linear() = estimate.q_W_B.toRotationMatrix();
  T_W_B.translation() = estimate.p_W_B;
  view_.frame_index = frame.frame_index;
  view_.depth = frame.depth;
  view_.depth.T_W_C = T_W_B * vehicle_.T_B_C();
  view_.masks = frame.masks;
  view_.mask_instance = frame.mask_instance;
  inner_.onFrame(view_, estimate);
}

Setpoint CanLinkedOnboard::onControl(const VehicleState& truth) {
  VehicleState estimate;
  if (!vehicle_.estimatedState(truth.stamp, estimate)) {  // no report yet: the autopilot holds
    ++ticks_without_state_;
    vehicle_.step(truth.stamp);
    return vehicle_.port().flown();
  }
  has_state_ = true;
  const Setpoint sp = inner_.onControl(estimate);
  if (!vehicle_.sendSetpoint(sp).isOk()) ++refused_;
  vehicle_.step(truth.stamp);
  return vehicle_.port().flown();
}

}  // namespace snbv::sim
