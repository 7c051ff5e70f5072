// snbv_onboard: the onboard service's entry point.
//
// Today it loads and validates the configuration and prints the topology it would run.
// Mapping, planning and the autopilot link are not built yet, so it does not fly and
// says so; a bad configuration stops it with one message and exit status 2.

#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

#include "snbv/config/loader.hpp"
#include "snbv/service/config_schema.hpp"

namespace {

constexpr int kExitBadConfig = 2;
constexpr int kExitUsage = 64;  // EX_USAGE

void printHelp() {
  std::printf(
      "Usage: snbv_onboard [--config FILE] [--check] [--print-config] [--describe-config]\n"
      "\n"
      "The snbv onboard service: depth + instance masks in, semantic-aware next-best-view\n"
      "planning, setpoints to the autopilot over CAN.\n"
      "\n"
      "  --config FILE       onboard configuration (YAML); without it, built-in defaults\n"
      "  --check             validate the configuration and exit\n"
      "  --print-config      print the effective configuration (every key) as YAML\n"
      "  --describe-config   print every key with its type, unit, range and default\n"
      "  --help              this text\n"
      "\n"
      "Exit status: 0 success, 2 invalid configuration, 64 bad command line.\n"
      "This build validates its configuration and prints what it would run; mapping,\n"
      "planning and the autopilot link are not built yet, so it does not fly.\n");
}

void printPlan(const snbv::OnboardConfig& c, const std::string& source) {
  const auto& m = c.mapping;
  const double voxels = static_cast<double>(m.pool_blocks) * m.block_voxels * m.block_voxels * m.block_voxels;
  std::printf("snbv_onboard: configuration valid (%s)\n\n", source.c_str());
  std::printf("would run:\n");
  std::printf("  %-10s %9s %9s %4s %8s\n", "thread", "period_s", "budget_s", "cpu", "priority");
  const auto row = [](const char* name, const snbv::ThreadConfig& t) {
    std::printf("  %-10s %9.3f %9.4f %4d %8d\n", name, t.period_s, t.budget_s, t.cpu, t.priority);
  };
  row("ingest", c.service.threads.ingest);
  row("planning", c.service.threads.planning);
  row("control", c.service.threads.control);
  row("telemetry", c.service.threads.telemetry);
  std::printf("  maps: voxel %.3f m, blocks of %d^3 voxels, pool of %lld blocks (%.1f M voxels)\n",
              m.voxel_size_m, m.block_voxels, static_cast<long long>(m.pool_blocks), voxels / 1e6);
  std::printf("  camera: depth %dx%d px %.0fx%.0f deg, RGB %.0fx%.0f deg, range %.2f-%.2f m\n",
              c.perception.camera.depth_width_px, c.perception.camera.depth_height_px,
              c.perception.camera.depth_hfov_deg, c.perception.camera.depth_vfov_deg,
              c.perception.camera.rgb_hfov_deg, c.perception.camera.rgb_vfov_deg,
              c.perception.camera.min_range_m, c.perception.camera.max_range_m);
  std::printf("  planner: RRT* <= %lld nodes / %.2f s, rho %.1f, c_thre %d; limits %.2f m/s, %.2f m/s^2, %.3f rad/s\n",
              static_cast<long long>(c.planning.rrt.max_nodes), c.planning.rrt.max_time_s,
              c.planning.termination.rho, c.planning.termination.c_thre,
              c.planning.limits.max_velocity_mps, c.planning.limits.max_acceleration_mps2,
              c.planning.limits.max_yaw_rate_radps);
  std::printf("  link: %s %s, node %d -> autopilot %d, setpoints %.0f Hz, timeout %.2f s\n",
              c.link.transport == snbv::CanTransport::kSocketCan ? "socketcan" : "emulated",
              c.link.transport == snbv::CanTransport::kSocketCan ? c.link.interface.c_str()
                                                                 : c.link.emulated_bus.c_str(),
              c.link.node_id, c.link.autopilot_node_id, c.link.setpoint_rate_hz,
              c.link.autopilot_timeout_s);
  std::printf("\nnot run: mapping, planning and the autopilot link are not built yet; exiting.\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::string config_path;
  bool check_only = false;
  bool print_config = false;
  bool describe = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      printHelp();
      return 0;
    } else if (arg == "--config" && i + 1 < argc) {
      config_path = argv[++i];
    } else if (arg.rfind("--config=", 0) == 0) {
      config_path = std::string(arg.substr(9));
    } else if (arg == "--check") {
      check_only = true;
    } else if (arg == "--print-config") {
      print_config = true;
    } else if (arg == "--describe-config") {
      describe = true;
    } else {
      std::fprintf(stderr, "snbv_onboard: unknown argument '%s' (try --help)\n", argv[i]);
      return kExitUsage;
    }
  }

  const auto& schema = snbv::onboardSchema();
  if (describe) {
    const snbv::OnboardConfig defaults{};
    std::fputs(snbv::config::describeMarkdown(schema, &defaults).c_str(), stdout);
    return 0;
  }

  snbv::OnboardConfig cfg{};
  if (!config_path.empty()) {
    auto loaded = snbv::config::loadFile(config_path, schema);
    if (!loaded) {
      std::fprintf(stderr, "snbv_onboard: invalid configuration: %s\n", loaded.error().message().c_str());
      return kExitBadConfig;
    }
    cfg = std::move(loaded).value();
  }
  const std::string source = config_path.empty() ? std::string("built-in defaults") : config_path;

  if (print_config) {
    std::fputs(snbv::config::dumpYaml(schema, &cfg).c_str(), stdout);
    return 0;
  }
  if (check_only) {
    std::printf("snbv_onboard: configuration valid (%s)\n", source.c_str());
    return 0;
  }
  printPlan(cfg, source);
  return 0;
}
