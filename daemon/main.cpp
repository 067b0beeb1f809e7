// linelocd: the localization daemon (issue 5). The main thread owns the process: configuration, signals,
// sd_notify (READY, STATUS, WATCHDOG only while every thread heartbeats), the state file and the shutdown.
//
//   linelocd --config FILE [--socket PATH] [--state-dir DIR] [--record DIR] [--check]
//
// Exit codes: 0 after SIGTERM/SIGINT or a finished run; 78 (EX_CONFIG) for any configuration error, so
// systemd does not restart a daemon that cannot work (RestartPreventExitStatus=78); 1 for a run-time failure.
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "daemon/config/daemon_config.hpp"
#include "daemon/linelocd.hpp"
#include "daemon/process/heap.hpp"
#include "daemon/process/heartbeats.hpp"
#include "daemon/process/logging.hpp"
#include "daemon/process/notifier.hpp"
#include "daemon/process/realtime.hpp"
#include "daemon/process/signals.hpp"
#include "daemon/process/state_store.hpp"
#include "daemon/process/supervisor.hpp"
#include "daemon/server/pose_server.hpp"
#include "drivers/common/health.hpp"

namespace lineloc::daemon {
namespace {

struct Args {
  std::string config;
  std::string socket;
  std::string state_dir;
  std::string record;
  bool check = false;
};

int config_error(const std::string& message) {
  std::fprintf(stderr, "linelocd: configuration error: %s\n", message.c_str());
  return kExitConfig;
}

// The saved pose as a start region: its own uncertainty, but never tighter than a scan can pull in.
InitialPose start_from(const SavedState& s) {
  InitialPose p;
  p.x = s.x;
  p.y = s.y;
  p.sigma_xy = std::max(0.3, std::sqrt(std::max(s.cov[0], s.cov[4])));
  p.theta = s.theta;
  p.sigma_theta = std::max(2.0 * M_PI / 180.0, std::sqrt(std::max(0.0, s.cov[8])));
  return p;
}

// How long each thread may go without a heartbeat before the watchdog is withheld: a scan correction with a
// global search, a Biclops homing or a slow rendered frame legitimately take seconds.
int64_t max_age_ns(ThreadId id) {
  switch (id) {
    case ThreadId::kLocalization:
      return 120'000'000'000;
    case ThreadId::kPanTilt:
    case ThreadId::kCamera:
    case ThreadId::kAcquisition:
    case ThreadId::kReplay:
      return 60'000'000'000;
    default:
      return 5'000'000'000;
  }
}

SavedState saved_state_of(const protocol::PoseMessage& m, const MapIdentity& map) {
  SavedState s;
  s.x = m.x;
  s.y = m.y;
  s.theta = m.theta;
  s.cov = m.cov;
  s.converged = m.converged;
  s.t_unix = m.t;
  s.t_mono = m.t_mono;
  s.map = map;
  return s;
}

// The run's totals, in the log at exit (the soak test reads them; an operator sees what was lost).
void log_summary(const protocol::StatusMessage& s) {
  const auto& p = s.pipeline;
  spdlog::info(
      "totals: {} scans ({} abandoned), {} sweeps, {} view retries; odometry {} in, {} applied, {} lost; {} "
      "poses ({} refused by the server)",
      s.scans, s.scans_abandoned, p.sweeps, p.view_retries, p.odometry_increments, p.odometry_applied,
      p.odometry_lost, p.poses_published, p.publish_refused);
}

int run(const Args& args) {
  // Before any thread allocates: large buffers go to mmap and back at free (daemon/process/heap.hpp).
  const bool heap_configured = configure_heap();
  // Before any thread exists, so every thread inherits the blocked mask (signals are read from a signalfd).
  auto signals = SignalSet::install();
  if (!signals.ok()) {
    std::fprintf(stderr, "linelocd: %s\n", signals.error().message.c_str());
    return 1;
  }
  DaemonOverrides overrides;
  if (!args.socket.empty()) overrides.socket = args.socket;
  if (!args.state_dir.empty()) overrides.state_dir = args.state_dir;
  auto config = load_daemon_config(args.config, overrides);
  if (!config.ok()) return config_error(config.error().message);
  auto level = parse_log_level(config->logging.level);
  if (!level.ok()) return config_error(level.error().message);
  const bool journal = setup_logging(LogOptions{*level, LogTarget::kAuto, "linelocd"});

  auto daemon = Linelocd::create(*config);
  if (!daemon.ok()) return config_error(daemon.error().message);
  ServerOptions server_options;
  server_options.socket_path = config->server.socket.string();
  server_options.socket_mode = static_cast<mode_t>(config->server.mode);
  server_options.socket_group = config->server.group;
  server_options.release = LINELOC_DAEMON_VERSION;
  if (Status s = validate_server_options(server_options); !s.ok()) return config_error(s.error().message);
  if (args.check) {
    std::printf("linelocd: %s: configuration ok (profile %s, map %s)\n", args.config.c_str(),
                config->profile.c_str(), config->localization.map.string().c_str());
    return 0;
  }
  spdlog::info("linelocd {} starting: profile {}, map {}, logging to {}", LINELOC_DAEMON_VERSION,
               config->profile, config->localization.map.string(), journal ? "the journal" : "the console");
  if (!heap_configured) spdlog::warn("mallopt(M_MMAP_THRESHOLD) refused: the heap may grow by fragmentation");

  // State: the directory must work before we say READY; a warm start resumes from the saved pose.
  if (Status s = check_state_directory(config->state.dir); !s.ok()) {
    spdlog::error("{}", s.error().message);
    return 1;
  }
  auto map_id = identify_map_file(config->localization.map);
  if (!map_id.ok()) return config_error(map_id.error().message);
  if (config->state.warm_start) {
    auto saved = load_saved_state(config->state.dir, *map_id);
    if (!saved.ok()) {
      spdlog::warn("cold start: {}", saved.error().message);
      (*daemon)->add_note("cold start: " + saved.error().message);
    } else if (*saved) {
      (*daemon)->set_start_pose(start_from(**saved));
      spdlog::info("warm start from ({:.2f}, {:.2f}, {:.1f} deg)", (*saved)->x, (*saved)->y,
                   (*saved)->theta * 180.0 / M_PI);
      (*daemon)->add_note("warm start from " + state_file_path(config->state.dir).string());
    }
  }
  auto writer = StateWriter::open(config->state.dir, StateWriterOptions{1.0 / config->state.period});
  if (!writer.ok()) {
    spdlog::error("{}", writer.error().message);
    return 1;
  }

  RealtimeReport realtime;
  if (config->realtime.mlockall) realtime.add(lock_all_memory());

  Heartbeats heartbeats;
  std::array<Heartbeat, static_cast<int>(ThreadId::kCount) + 1> beats;
  const int server_slot = static_cast<int>(ThreadId::kCount);
  const int64_t t0 = drivers::monotonic_ns();
  for (ThreadId id : (*daemon)->threads()) {
    auto hb = heartbeats.add(thread_name(id), max_age_ns(id), t0);
    if (!hb.ok()) return config_error(hb.error().message);
    beats[static_cast<int>(id)] = *hb;
  }
  auto server_hb = heartbeats.add("server", 5'000'000'000, t0);
  if (!server_hb.ok()) return config_error(server_hb.error().message);
  beats[server_slot] = *server_hb;
  server_options.on_tick = [&beats, server_slot] { beats[server_slot].beat(drivers::monotonic_ns()); };

  auto server = PoseServer::create(server_options, **daemon);
  if (!server.ok()) {
    spdlog::error("socket: {}", server.error().message);
    return 1;
  }
  spdlog::info("serving on {}{}", (*server)->socket_path(),
               (*server)->from_systemd() ? " (from systemd)" : "");
  std::thread server_thread([&] {
    realtime.add(apply_thread_options("server", config->realtime.server));
    if (Status s = (*server)->run(); !s.ok()) spdlog::error("socket: {}", s.error().message);
  });

  PoseServer* srv = server->get();
  (*daemon)->set_live_sink(srv);  // protocol v1.1 PARTICLES and GRID
  Status started =
      (*daemon)->start([srv](const protocol::PoseMessage& m) { return srv->publish(m); },
                       [&beats](ThreadId id) { beats[static_cast<int>(id)].beat(drivers::monotonic_ns()); },
                       &realtime, args.record.empty() ? std::nullopt : std::optional(args.record));
  Notifier notifier;
  auto watchdog = watchdog_interval_ns();
  if (!started.ok() || !watchdog.ok()) {
    spdlog::error("{}", !started.ok() ? started.error().message : watchdog.error().message);
    (*server)->stop();
    server_thread.join();
    return started.ok() ? 1 : kExitConfig;
  }
  Supervisor supervisor(notifier, heartbeats, *watchdog);
  if (Status s = notifier.ready(); !s.ok()) spdlog::warn("sd_notify: {}", s.error().message);
  spdlog::info("ready");

  int exit_code = 0;
  int64_t last_status_ns = 0;
  for (;;) {
    auto sig = signals->wait(100);
    if (sig.ok() && *sig) {
      spdlog::info("{}: stopping", signal_name(**sig));
      break;
    }
    if ((*daemon)->finished()) {
      spdlog::info("the run is over: stopping");
      break;
    }
    const int64_t now = drivers::monotonic_ns();
    const SupervisorTick tick = supervisor.tick(now);
    if (tick.stale_changed) {
      if (tick.stale.empty()) {
        spdlog::info("every thread is alive again; watchdog resumed");
      } else {
        spdlog::warn("watchdog withheld: stale threads: {}", describe_stale(tick.stale));
      }
    }
    for (const auto& note : realtime.take_unlogged()) {
      spdlog::warn("realtime: {}", note);
      (*daemon)->add_note(note);
    }
    if (auto pose = (*daemon)->latest_pose()) {
      if (Status s = writer->offer(saved_state_of(*pose, *map_id), now); !s.ok()) {
        spdlog::warn("state: {}", s.error().message);
      }
    }
    if (now - last_status_ns > 2'000'000'000) {
      (void)notifier.status((*daemon)->status_line());
      last_status_ns = now;
    }
  }

  // Shutdown within a second: the last pose first, then the socket, then the threads.
  (void)notifier.stopping();
  if (auto pose = (*daemon)->latest_pose()) {
    (void)writer->offer(saved_state_of(*pose, *map_id), drivers::monotonic_ns());
  }
  if (Status s = writer->flush(); !s.ok()) spdlog::warn("state: {}", s.error().message);
  (*server)->stop();
  server_thread.join();
  (*server)->remove_socket();
  // The daemon's threads publish poses and live views into the server until they stop, so it is
  // destroyed after them. Destroying it first (as before) let a pose published in between write into
  // freed memory and to a closed descriptor: linelocd crashed at exit in CI (SIGSEGV after "stopped").
  const bool stopped = (*daemon)->stop_within(0.8);
  log_summary((*daemon)->status());
  if (!stopped) {
    // A scan correction cannot be interrupted; the pose is saved and the socket closed, so leave now.
    spdlog::warn("a thread is still busy (a scan correction); exiting without waiting for it");
    spdlog::default_logger()->flush();
    std::_Exit(exit_code);
  }
  server->reset();
  if (Status s = (*daemon)->finish_recording(); !s.ok()) spdlog::error("record: {}", s.error().message);
  spdlog::info("stopped");
  return exit_code;
}

}  // namespace
}  // namespace lineloc::daemon

int main(int argc, char** argv) {
  lineloc::daemon::Args args;
  CLI::App app{"linelocd: stereo + line-map localization daemon (serves poses on a UNIX socket)", "linelocd"};
  app.add_option("--config", args.config,
                 "daemon configuration (YAML; profiles in /usr/share/lineloc or config/)")
      ->required();
  app.add_option("--socket", args.socket, "listen on this UNIX socket instead of the configured one");
  app.add_option("--state-dir", args.state_dir,
                 "keep the last pose here instead of the configured state.dir");
  app.add_option("--record", args.record, "record the run as a session v1 into this new folder");
  app.add_flag("--check", args.check, "validate the configuration and the files it names, then exit");
  app.set_version_flag("--version", std::string("linelocd ") + LINELOC_DAEMON_VERSION);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : lineloc::daemon::kExitConfig;
  }
  const int rc = lineloc::daemon::run(args);
  // Our threads are joined, the state saved and the socket removed; every object of run() is destroyed.
  // What is left are the libraries' globals, among them OpenCV's TBB pool, whose workers may still be
  // winding down: tearing those down under them crashed one CI run at exit (SIGSEGV after "stopped").
  // A daemon that is done has nothing to gain from that teardown, so it ends here.
  spdlog::shutdown();
  std::fflush(nullptr);
  std::_Exit(rc);
}
