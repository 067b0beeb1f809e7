// `lineloc odom`: runs the CAN wheel-odometry driver (DESIGN.md §3) on an interface (`can0`, or
// `unix:PATH` for a simulated bus) and prints the integrated odometry pose as one JSON object per line;
// the driver's health goes to stderr when it changes and at the end. `--sim` starts a simulated bus
// driving a route through a small town, so the whole path runs without hardware.
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "drivers/can_odometry/can_odometry_config.hpp"
#include "drivers/can_odometry/can_odometry_driver.hpp"
#include "drivers/can_odometry/odometry_queue.hpp"
#include "drivers/sim/route_tick_source.hpp"
#include "drivers/sim/sim_can_bus.hpp"
#include "tools/commands.hpp"
#include "tools/exit_codes.hpp"

namespace lineloc::tools {
namespace {

std::atomic<bool> g_interrupted{false};

struct OdomArgs {
  std::string can;
  std::string config;
  long count = 0;  // 0 = until interrupted (or, with --sim, until the route ends)
  bool sim = false;
  uint64_t seed = 1;
};

// A temporary folder for the simulated bus's socket, removed on exit.
struct TempDir {
  std::string path;
  ~TempDir() {
    std::error_code ec;
    if (!path.empty()) std::filesystem::remove_all(path, ec);
  }
};

void print_increment(const drivers::OdometryIncrement& inc, const Pose2& pose) {
  std::printf(
      "{\"t_mono\":%.6f,\"x\":%.6f,\"y\":%.6f,\"theta\":%.6f,\"d_left\":%.6f,\"d_right\":%.6f,"
      "\"d_left_ticks\":%lld,\"d_right_ticks\":%lld}\n",
      static_cast<double>(inc.t_ns) * 1e-9, pose.x, pose.y, pose.theta, inc.d_left, inc.d_right,
      static_cast<long long>(inc.d_left_ticks), static_cast<long long>(inc.d_right_ticks));
}

int run_odom(const OdomArgs& args) {
  if (args.sim == !args.can.empty())
    return fail("lineloc odom", kBadInput, "give exactly one of --can IFACE and --sim");
  if (args.count < 0) return fail("lineloc odom", kBadInput, "-n must be >= 0");
  drivers::CanOdometryConfig config;
  if (!args.config.empty()) {
    auto loaded = drivers::load_odometry_config(args.config);
    if (!loaded) return fail("lineloc odom", kBadInput, loaded.error().message);
    config = *loaded;
  }
  TempDir temp;
  std::unique_ptr<drivers::sim::SimCanBus> bus;
  if (args.sim) {
    char pattern[] = "/tmp/lineloc-odom-XXXXXX";
    if (mkdtemp(pattern) == nullptr)
      return fail("lineloc odom", kRuntimeFailure, "cannot create a temporary folder");
    temp.path = pattern;
    auto run = drivers::sim::drive_route(drivers::sim::block_town(), 4, 10.0, 0.0, args.seed);
    if (!run) return fail("lineloc odom", kRuntimeFailure, run.error().message);
    drivers::sim::SimCanBusOptions bus_options;
    bus_options.socket_path = temp.path + "/can.sock";
    bus_options.seed = args.seed;
    auto started = drivers::sim::SimCanBus::start(
        bus_options, std::make_unique<drivers::sim::RouteTickSource>(*run, config));
    if (!started) return fail("lineloc odom", kRuntimeFailure, started.error().message);
    bus = std::move(*started);
    config.interface = "unix:" + bus_options.socket_path;
  } else {
    config.interface = args.can;
  }

  drivers::OdometryQueue queue;
  drivers::CanOdometryDriver driver;
  if (Status s =
          driver.configure(config, [&queue](const drivers::OdometryIncrement& i) { return queue.push(i); });
      !s) {
    return fail("lineloc odom", kBadInput, s.error().message);
  }
  if (Status s = driver.start(); !s) return fail("lineloc odom", kRuntimeFailure, s.error().message);

  signal(SIGINT, [](int) { g_interrupted = true; });
  signal(SIGTERM, [](int) { g_interrupted = true; });
  long printed = 0;
  Pose2 pose;
  std::optional<drivers::Health> reported;
  int64_t quiet_since = drivers::monotonic_ns();
  while (!g_interrupted && (args.count == 0 || printed < args.count)) {
    driver.spin_once(100);
    drivers::OdometryIncrement inc;
    while (queue.pop(inc) && (args.count == 0 || printed < args.count)) {
      pose = pose.compose(inc.delta);
      print_increment(inc, pose);
      ++printed;
      quiet_since = inc.t_ns;
    }
    std::fflush(stdout);
    const int64_t now = drivers::monotonic_ns();
    if (const drivers::Health h = driver.health(now); h != reported) {
      std::cerr << driver.health_json(now) << "\n";
      reported = h;
    }
    // A simulated route ends; after it the bus stays silent, so stop instead of waiting forever.
    if (bus && bus->source_exhausted() && now - quiet_since > 500'000'000) break;
  }
  std::cerr << driver.health_json(drivers::monotonic_ns()) << "\n";
  driver.stop();
  return kOk;
}

}  // namespace

void register_odom_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<OdomArgs>();
  CLI::App* cmd = app.add_subcommand(
      "odom",
      "Read CAN wheel odometry and print the integrated pose (odom frame) as JSON lines. The frame layout, "
      "ticks per metre and track width come from the `odometry:` section of --config (defaults: DESIGN.md "
      "§5). Health goes to stderr. Exit 0 ok, 1 device failure, 2 bad arguments or configuration.");
  cmd->add_option("--can", args->can, "interface: a SocketCAN name (can0) or unix:PATH (simulated bus)");
  cmd->add_option("--config", args->config, "YAML file holding the odometry: section");
  cmd->add_option("-n,--count", args->count, "stop after COUNT poses (0 = until interrupted)");
  cmd->add_flag("--sim", args->sim, "start a simulated bus driving a route through a small town");
  cmd->add_option("--seed", args->seed, "seed of the simulated route")->capture_default_str();
  cmd->callback([args, &ctx] { ctx.exit_code = run_odom(*args); });
}

}  // namespace lineloc::tools
