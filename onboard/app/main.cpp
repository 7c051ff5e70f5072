// snbv_onboard: the onboard service's entry point.
//
// Loads and validates the configuration (a bad one stops it with one message and exit
// status 2), opens the autopilot link's CAN bus (SocketCAN, or the emulated bus for SIL),
// builds the service (maps, planner, frame slots: all memory sized here) and runs its
// threads until SIGTERM/SIGINT/SIGHUP (signalfd: nothing happens in a signal handler). Then it
// holds, stops planning, saves the map snapshot atomically, sends STOPPING=1 and exits 0.
// Frames reach it through OnboardService::pushFrame (the DDS subscriber, onboard/dds).

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

#include "dds_bridge.hpp"
#include "snbv/common/clock.hpp"
#include "snbv/common/logger.hpp"
#include "snbv/common/system_time.hpp"
#include "snbv/config/loader.hpp"
#include "snbv/firmware_bridge/emulated_bus.hpp"
#include "snbv/firmware_bridge/serial_transport.hpp"
#include "snbv/firmware_bridge/socketcan.hpp"
#include "snbv/firmware_bridge/udp_transport.hpp"
#include "snbv/msgs/coco.hpp"
#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/planning/config_schema.hpp"
#include "snbv/service/budget.hpp"
#include "snbv/service/config_schema.hpp"
#include "snbv/service/notifier.hpp"
#include "snbv/service/service.hpp"
#include "snbv/service/shutdown_signal.hpp"
#include "snbv/service/state_dir.hpp"
#include "snbv/version/cli.hpp"
#include "snbv/version/version.hpp"

namespace {

constexpr int kExitBadConfig = 2;
constexpr int kExitStartFailed = 3;
constexpr int kExitSnapshotNotSaved = 4;
constexpr int kExitAlreadyRunning = 5;  // another instance holds the state directory

// Error lines outside the logger (before it exists, or after it is drained): on stderr,
// with the journal's error priority when stderr is the journal (as the logger's lines).
__attribute__((format(printf, 1, 2))) void printError(const char* format, ...) {
  static const bool journal = snbv::isJournalStream(2);
  if (journal) std::fputs("<3>", stderr);
  std::va_list args;
  va_start(args, format);
  std::vfprintf(stderr, format, args);
  va_end(args);
}

void printHelp() {
  std::printf(
      "Usage: snbv_onboard [--config FILE] [--check] [--print-config] [--describe-config]\n"
      "\n"
      "The snbv onboard service: depth + instance masks in, semantic-aware next-best-view\n"
      "planning, setpoints to the autopilot over CAN (DroneCAN), a UART or UDP (MAVLink).\n"
      "\n"
      "  --config FILE       onboard configuration (YAML); without it, built-in defaults\n"
      "  --planner FILE      planner constants (config/planner/<kind>.yaml), loaded first;\n"
      "                      the onboard file's planning: keys override them\n"
      "  --check             validate the configuration and exit\n"
      "  --print-config      print the effective configuration (every key) as YAML\n"
      "  --describe-config   print every key with its type, unit, range and default\n"
      "  --help              this text\n"
      "  --version           version and git revision\n"
      "\n"
      "Environment: ROS_DOMAIN_ID overrides dds.domain_id (0..232, 0..230 with DDS Security);\n"
      "CYCLONEDDS_URI is read by Cyclone DDS for that domain (its XML configuration:\n"
      "interfaces, peers); camera frames come from dds.camera_input (loopback only by\n"
      "default). The systemd unit reads both from /etc/default/snbv-onboard.\n"
      "\n"
      "  --print-plan        print the threads and memory it would run, and exit\n"
      "\n"
      "Without --check/--print-*, it runs until SIGTERM, SIGINT or SIGHUP (the same: no\n"
      "reload), then holds, saves the map snapshot into service.state_dir and exits 0.\n"
      "It locks service.state_dir first: one instance per vehicle. Under systemd (Type=notify) it\n"
      "sends READY=1 once the autopilot answers, STATUS= with mode and target, WATCHDOG=1\n"
      "while every thread is alive, and STOPPING=1.\n"
      "\n"
      "Exit status: 0 success, 2 invalid configuration, 3 start-up failed (bus, maps,\n"
      "state directory), 4 the map snapshot could not be saved, 5 another snbv_onboard holds\n"
      "the state directory (one instance per vehicle), 64 bad command line.\n");
}

void printPlan(const snbv::OnboardConfig& c, const std::string& source) {
  const auto& m = c.mapping;
  const double voxels = static_cast<double>(m.pool_blocks) * m.block_voxels * m.block_voxels * m.block_voxels;
  std::printf("snbv_onboard: configuration valid (%s)\n\n", source.c_str());
  std::printf("runs:\n");
  std::printf("  %-10s %9s %9s %4s %8s %5s\n", "thread", "period_s", "budget_s", "cpu", "priority", "nice");
  const auto row = [](const char* name, const snbv::ThreadConfig& t) {
    std::printf("  %-10s %9.3f %9.4f %4d %8d %5d\n", name, t.period_s, t.budget_s, t.cpu, t.priority, t.nice);
  };
  row("ingest", c.service.threads.ingest);
  row("planning", c.service.threads.planning);
  row("control", c.service.threads.control);
  row("telemetry", c.service.threads.telemetry);
  std::printf("  maps: voxel %.3f m, blocks of %d^3 voxels, pool of %lld blocks (%.1f M voxels)\n",
              m.voxel_size_m, m.block_voxels, static_cast<long long>(m.pool_blocks), voxels / 1e6);
  const double slot_mb =
      (static_cast<double>(c.perception.camera.depth_width_px) * c.perception.camera.depth_height_px * 4.0 +
       static_cast<double>(c.service.rgb_max_width_px) * c.service.rgb_max_height_px) /
      1e6;
  std::printf(
      "  frames: %d queued + 1 in work, %.1f MB per slot; dropped when the queue is full or older than %.2f "
      "s\n",
      c.service.frame_queue_depth, slot_mb, c.service.max_frame_age_s);
  const snbv::MemoryBudget b = snbv::memoryBudget(c);
  std::printf(
      "  memory: map pool %.0f MiB, planning grids %.0f MiB, frames %.0f MiB, mesh copy %.0f MiB, "
      "%.0f MiB unsized: %.0f of %.0f MiB (service.memory_max_mib)\n",
      b.map_pool_bytes / 1048576.0, b.planning_grid_bytes / 1048576.0, b.frame_bytes / 1048576.0,
      b.mesh_bytes / 1048576.0, snbv::kUnsizedHeadroomBytes / 1048576.0, b.total_bytes / 1048576.0,
      b.ceiling_bytes / 1048576.0);
  std::printf("  targets:");
  for (const auto& t : c.service.targets) std::printf(" %s", t.c_str());
  std::printf("; map snapshot %s (load %s, save %s)\n", snbv::snapshotPath(c.service).c_str(),
              c.service.load_snapshot ? "yes" : "no", c.service.save_snapshot ? "yes" : "no");
  std::printf("  camera: depth %dx%d px %.0fx%.0f deg, RGB %.0fx%.0f deg, range %.2f-%.2f m\n",
              c.perception.camera.depth_width_px, c.perception.camera.depth_height_px,
              c.perception.camera.depth_hfov_deg, c.perception.camera.depth_vfov_deg,
              c.perception.camera.rgb_hfov_deg, c.perception.camera.rgb_vfov_deg,
              c.perception.camera.min_range_m, c.perception.camera.max_range_m);
  std::printf(
      "  planner: RRT* <= %lld nodes / %.2f s, rho %.1f, c_thre %d; limits %.2f m/s, %.2f m/s^2, %.3f "
      "rad/s\n",
      static_cast<long long>(c.planning.rrt.max_nodes), c.planning.rrt.max_time_s, c.planning.termination.rho,
      c.planning.termination.c_thre, c.planning.limits.max_velocity_mps,
      c.planning.limits.max_acceleration_mps2, c.planning.limits.max_yaw_rate_radps);
  const char* autopilot = c.link.autopilot == snbv::AutopilotKind::kPx4 ? "px4" : "ardupilot";
  switch (c.link.transport) {
    case snbv::LinkTransportKind::kSerial:
      std::printf("  link: %s over serial %s at %d baud 8N1, setpoints %.0f Hz, timeout %.2f s\n", autopilot,
                  c.link.serial.device.c_str(), c.link.serial.baud, c.link.setpoint_rate_hz,
                  c.link.autopilot_timeout_s);
      break;
    case snbv::LinkTransportKind::kUdp:
      std::printf("  link: %s over udp, listening on %s, remote %s, setpoints %.0f Hz, timeout %.2f s\n",
                  autopilot, c.link.udp.bind.c_str(),
                  c.link.udp.remote.empty() ? "learnt" : c.link.udp.remote.c_str(), c.link.setpoint_rate_hz,
                  c.link.autopilot_timeout_s);
      break;
    default:
      std::printf(
          "  link: %s over %s %s, node %d -> autopilot %d, setpoints %.0f Hz, timeout %.2f s\n", autopilot,
          c.link.transport == snbv::LinkTransportKind::kSocketCan ? "socketcan" : "emulated",
          c.link.transport == snbv::LinkTransportKind::kSocketCan ? c.link.interface.c_str()
                                                                  : c.link.emulated_bus.c_str(),
          c.link.node_id, c.link.autopilot_node_id, c.link.setpoint_rate_hz, c.link.autopilot_timeout_s);
      break;
  }
}

// ROS_DOMAIN_ID (the ROS 2 convention; under systemd from /etc/default/snbv-onboard)
// overrides dds.domain_id, checked by the same schema as the file's key. Only decimal
// digits are accepted, so the variable cannot smuggle in other keys.
snbv::Result<bool, std::string> applyDomainFromEnvironment(const snbv::config::Section& schema,
                                                           snbv::OnboardConfig& cfg) {
  const char* env = std::getenv("ROS_DOMAIN_ID");
  if (env == nullptr) return true;
  const std::string_view value = env;
  if (value.empty() || value.size() > 9 || value.find_first_not_of("0123456789") != std::string_view::npos) {
    return snbv::Err{"ROS_DOMAIN_ID='" + std::string(value).substr(0, 40) +
                     "': not a domain number (decimal digits, 0..232; it sets dds.domain_id)"};
  }
  const std::string yaml = "dds:\n  domain_id: " + std::string(value) + "\n";
  if (auto loaded = snbv::config::loadTextInto(yaml, "ROS_DOMAIN_ID", schema, &cfg); !loaded) {
    return snbv::Err{loaded.error().message()};
  }
  return true;
}

std::unique_ptr<snbv::RingCanBus> openBus(const snbv::LinkConfig& link, const snbv::Clock& clock,
                                          std::string& error) {
  if (link.transport == snbv::LinkTransportKind::kSocketCan) {
    snbv::SocketCanOptions o;
    o.tx_ring = static_cast<std::size_t>(link.tx_ring_frames);
    o.rx_ring = static_cast<std::size_t>(link.rx_ring_frames);
    o.tx_retry_timeout = snbv::fromSeconds(link.tx_retry_timeout_s);
    o.fd = link.can_fd;
    auto bus = std::make_unique<snbv::SocketCanBus>(clock, link.interface, o);
    if (const snbv::Status s = bus->open(); !s.isOk()) {
      error = "CAN interface " + link.interface + ": " + std::string(s.message());
      return nullptr;
    }
    return bus;
  }
  snbv::EmulatedBusOptions o;
  o.tx_ring = static_cast<std::size_t>(link.tx_ring_frames);
  o.rx_ring = static_cast<std::size_t>(link.rx_ring_frames);
  o.tx_retry_timeout = snbv::fromSeconds(link.tx_retry_timeout_s);
  o.fd = link.can_fd;
  // Our port's socket sits beside the hub's, named by our node id.
  const std::string port = link.emulated_bus + "-node" + std::to_string(link.node_id);
  auto bus = std::make_unique<snbv::EmulatedBusPort>(clock, link.emulated_bus, port, o);
  if (const snbv::Status s = bus->open(); !s.isOk()) {
    error = "emulated CAN bus " + link.emulated_bus + ": " + std::string(s.message());
    return nullptr;
  }
  return bus;
}

// MAVLink over a byte stream (serial, UDP); nullptr with `error` set when it cannot be opened.
std::unique_ptr<snbv::LinkTransport> openStream(const snbv::LinkConfig& link, std::string& error) {
  if (link.transport == snbv::LinkTransportKind::kSerial) {
    snbv::SerialOptions o;
    o.device = link.serial.device;
    o.baud = link.serial.baud;
    o.tx_buffer_bytes = static_cast<std::size_t>(link.serial.tx_buffer_bytes);
    auto serial = std::make_unique<snbv::SerialTransport>(o);
    if (const snbv::Status s = serial->open(); !s.isOk()) {
      error = "serial " + link.serial.device + ": " + std::string(s.message());
      return nullptr;
    }
    return serial;
  }
  snbv::UdpOptions o;
  o.bind = link.udp.bind;
  o.remote = link.udp.remote;
  o.peer_timeout = snbv::fromSeconds(link.udp.peer_timeout_s);
  auto udp = std::make_unique<snbv::UdpTransport>(o);
  if (const snbv::Status s = udp->open(); !s.isOk()) {
    error = "udp " + link.udp.bind + ": " + std::string(s.message());
    return nullptr;
  }
  return udp;
}

int run(const snbv::OnboardConfig& cfg) {
  // Before any thread exists, so that every thread inherits the blocked signals.
  snbv::ShutdownSignal signals;
  if (!signals.valid()) {
    printError("snbv_onboard: cannot set up the signal descriptor: %s\n", std::strerror(errno));
    return kExitStartFailed;
  }
  // SIGQUIT/SIGABRT (a stuck thread, systemd's watchdog): hold first, then die of it. The
  // handler waits for a few control cycles, at most 2 s.
  snbv::installFatalSignalHold(std::chrono::duration_cast<snbv::Duration>(
      std::chrono::duration<double>(std::clamp(10.0 * cfg.service.threads.control.period_s, 0.2, 2.0))));
  // Before the bus and the snapshot: a second instance stops here, touching nothing.
  auto state_dir = snbv::StateDir::open(cfg.service);
  if (!state_dir) {
    printError("snbv_onboard: %s\n", state_dir.error().message.c_str());
    return state_dir.error().held_by_other ? kExitAlreadyRunning : kExitStartFailed;
  }
  if (state_dir.value().staleRemoved() > 0) {
    std::fprintf(stderr,
                 "snbv_onboard: removed %zu temporary snapshot file(s) of an interrupted save from %s\n",
                 state_dir.value().staleRemoved(), cfg.service.state_dir.c_str());
  }
  snbv::SteadyClock clock;
  snbv::SystemTimeMap system_time(clock);  // camera stamps in, telemetry stamps out: system time
  snbv::FdLogSink sink(2);
  snbv::Logger log(clock, sink, static_cast<std::size_t>(cfg.service.log_queue_records),
                   cfg.service.log_level);
  snbv::SystemdNotifier notifier;
  snbv::LoggingTelemetry log_telemetry(log, clock);
  snbv::TelemetrySink* telemetry = &log_telemetry;
  // DDS: telemetry out on the ROS 2-compatible topics, camera frames in (dds.enabled).
  std::unique_ptr<snbv::dds::Participant> participant;
  std::unique_ptr<snbv::dds::Participant> camera_participant;  // camera input: local only by default
  std::unique_ptr<snbv::dds::TelemetryPublisher> publisher;
  std::unique_ptr<snbv::app::DdsTelemetry> dds_telemetry;
  if (cfg.dds.enabled) {
    auto p = snbv::dds::Participant::create(cfg.dds);
    if (!p) {
      printError("snbv_onboard: DDS: %s\n", p.error().c_str());
      return kExitStartFailed;
    }
    participant = std::move(p).value();
    auto cp = snbv::dds::Participant::createCameraInput(cfg.dds);
    if (!cp) {
      printError("snbv_onboard: DDS camera input: %s\n", cp.error().c_str());
      return kExitStartFailed;
    }
    camera_participant = std::move(cp).value();
    auto pub = snbv::dds::TelemetryPublisher::create(*participant);
    if (!pub) {
      printError("snbv_onboard: DDS telemetry: %s\n", pub.error().c_str());
      return kExitStartFailed;
    }
    publisher = std::move(pub).value();
    std::vector<snbv::ClassId> targets;
    for (const auto& name : cfg.service.targets) {
      if (const auto id = snbv::classId(name)) targets.push_back(*id);
    }
    dds_telemetry = std::make_unique<snbv::app::DdsTelemetry>(
        *publisher, log_telemetry, std::move(targets), static_cast<std::size_t>(cfg.dds.max_path_poses),
        system_time);
    telemetry = dds_telemetry.get();
  }

  std::string error;
  std::unique_ptr<snbv::RingCanBus> bus;
  std::unique_ptr<snbv::LinkTransport> stream;
  const bool over_can = cfg.link.transport == snbv::LinkTransportKind::kSocketCan ||
                        cfg.link.transport == snbv::LinkTransportKind::kEmulated;
  if (over_can) {
    bus = openBus(cfg.link, clock, error);
  } else {
    stream = openStream(cfg.link, error);
  }
  if (!bus && !stream) {
    printError("snbv_onboard: %s\n", error.c_str());
    return kExitStartFailed;
  }
  log.log(snbv::LogLevel::kInfo, "main", "autopilot link: %s over %s",
          cfg.link.autopilot == snbv::AutopilotKind::kPx4 ? "px4" : "ardupilot",
          stream
              ? stream->name()
              : (cfg.link.transport == snbv::LinkTransportKind::kSocketCan ? "socketcan" : "emulated CAN"));
  snbv::ServiceDeps deps;
  deps.clock = &clock;
  deps.bus = bus.get();
  deps.transport = stream.get();
  deps.notifier = &notifier;
  deps.telemetry = telemetry;
  deps.log = &log;
  deps.watchdog_interval = snbv::SystemdNotifier::watchdogInterval();
  auto service_r = snbv::OnboardService::create(cfg, deps);
  if (!service_r) {
    printError("snbv_onboard: %.*s\n", static_cast<int>(service_r.error().message().size()),
               service_r.error().message().data());
    return kExitStartFailed;
  }
  auto& service = *service_r.value();
  if (const snbv::Status s = service.start(); !s.isOk()) {
    log.drain();
    printError("snbv_onboard: %.*s\n", static_cast<int>(s.message().size()), s.message().data());
    return kExitStartFailed;
  }
  std::unique_ptr<snbv::app::DdsFrameThread> frames;
  if (camera_participant) {
    auto f = snbv::app::DdsFrameThread::create(*camera_participant, service, system_time);
    if (!f) {
      service.stop();
      log.drain();
      printError("snbv_onboard: DDS frames: %s\n", f.error().c_str());
      return kExitStartFailed;
    }
    frames = std::move(f).value();
    frames->start();
  }
  int signo = 0;
  while ((signo = signals.wait(std::chrono::milliseconds(200))) == 0) {
  }
  log.log(snbv::LogLevel::kInfo, "main", "%s: holding, stopping planning, saving the map",
          signo == SIGTERM  ? "SIGTERM"
          : signo == SIGHUP ? "SIGHUP"
                            : "SIGINT");
  if (frames) frames->stop();  // no more frames into the service
  const snbv::Status saved = service.shutdown();
  log.drain();
  return saved.isOk() ? 0 : kExitSnapshotNotSaved;
}

}  // namespace

int main(int argc, char** argv) {
  std::string config_path;
  std::string planner_path;
  bool check_only = false;
  bool print_config = false;
  bool describe = false;
  bool print_plan = false;
  CLI::App app{"snbv onboard service", "snbv_onboard"};
  app.add_option("--config", config_path);
  app.add_option("--planner", planner_path);
  app.add_flag("--check", check_only);
  app.add_flag("--print-config", print_config);
  app.add_flag("--print-plan", print_plan);
  app.add_flag("--describe-config", describe);
  if (const auto status = snbv::cli::parse(app, argc, argv, printHelp, "snbv_onboard")) return *status;

  const auto& schema = snbv::onboardSchema();
  if (describe) {
    const snbv::OnboardConfig defaults{};
    std::fputs(snbv::config::describeMarkdown(schema, &defaults).c_str(), stdout);
    return 0;
  }

  snbv::OnboardConfig cfg{};
  if (!config_path.empty()) {
    auto loaded = snbv::loadOnboardConfig(config_path, planner_path);
    if (!loaded) {
      printError("snbv_onboard: invalid configuration: %s\n", loaded.error().message().c_str());
      return kExitBadConfig;
    }
    cfg = std::move(loaded).value();
  } else if (!planner_path.empty()) {
    auto loaded = snbv::config::loadFileInto(planner_path, snbv::planningSchema(), &cfg.planning);
    if (!loaded) {
      printError("snbv_onboard: invalid configuration: %s\n", loaded.error().message().c_str());
      return kExitBadConfig;
    }
  }
  if (const auto env = applyDomainFromEnvironment(schema, cfg); !env) {
    printError("snbv_onboard: invalid configuration: %s\n", env.error().c_str());
    return kExitBadConfig;
  }
  const std::string source = (config_path.empty() ? std::string("built-in defaults") : config_path) +
                             (planner_path.empty() ? std::string() : " + " + planner_path) +
                             (std::getenv("ROS_DOMAIN_ID") != nullptr ? " + ROS_DOMAIN_ID" : "");
  if (config_path.empty()) {  // a config file's rules ran at load; the defaults' run here
    if (auto checked = snbv::checkOnboardConfig(cfg, source); !checked) {
      printError("snbv_onboard: invalid configuration: %s\n", checked.error().message().c_str());
      return kExitBadConfig;
    }
  }

  if (print_config) {
    std::fputs(snbv::config::dumpYaml(schema, &cfg).c_str(), stdout);
    return 0;
  }
  if (check_only) {
    std::printf("snbv_onboard: configuration valid (%s)\n", source.c_str());
    return 0;
  }
  if (print_plan) {
    printPlan(cfg, source);
    return 0;
  }
  return run(cfg);
}
