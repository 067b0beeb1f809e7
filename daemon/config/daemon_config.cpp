#include "daemon/config/daemon_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/common/yaml_fields.hpp"
#include "core/mcl/localizer_options_yaml.hpp"

namespace lineloc::daemon {

namespace fs = std::filesystem;

#ifndef LINELOC_DAEMON_INSTALLED_DATA
#define LINELOC_DAEMON_INSTALLED_DATA "/usr/share/lineloc"
#endif

fs::path daemon_data_dir() {
  if (const char* env = std::getenv("LINELOC_DATA_DIR"); env != nullptr && *env != '\0') return env;
#ifdef LINELOC_DAEMON_SOURCE_CONFIG
  if (std::error_code ec; fs::is_directory(LINELOC_DAEMON_SOURCE_CONFIG, ec))
    return LINELOC_DAEMON_SOURCE_CONFIG;
#endif
  return LINELOC_DAEMON_INSTALLED_DATA;
}

namespace {

// Each section reader below: the section, the config to fill, and nothing else; the first error wins.
#define LINELOC_TRY(expr)                        \
  do {                                           \
    if (Status s_ = (expr); !s_.ok()) return s_; \
  } while (0)

// An input file named in the config: absolute, or beside the config file, or in the data directory.
Status resolve_input(const YamlSection& sec, const std::string& key, const fs::path& config_dir,
                     fs::path& out) {
  std::string text;
  LINELOC_TRY(sec.read(key, text));
  if (text.empty()) {
    out.clear();
    return ok_status();
  }
  const fs::path p(text);
  std::error_code ec;
  if (p.is_absolute()) {
    if (!fs::exists(p, ec)) return Error{sec.where(key) + ": " + text + ": no such file"};
    out = p;
    return ok_status();
  }
  const fs::path beside = config_dir / p;
  const fs::path data = daemon_data_dir() / p;
  if (fs::exists(beside, ec)) {
    out = fs::absolute(beside, ec).lexically_normal();
  } else if (fs::exists(data, ec)) {
    out = fs::absolute(data, ec).lexically_normal();
  } else {
    return Error{sec.where(key) + ": " + text + ": no such file (looked in " + config_dir.string() + " and " +
                 daemon_data_dir().string() + ")"};
  }
  return ok_status();
}

Status read_path(const YamlSection& sec, const std::string& key, fs::path& out) {
  std::string text = out.string();
  LINELOC_TRY(sec.read(key, text));
  out = text;
  return ok_status();
}

Status read_camera(const YamlSection& sec, const fs::path& dir, CameraSection& c) {
  LINELOC_TRY(sec.expect({"source", "description", "stereo", "classifier", "frame_timeout", "view_attempts",
                          "pool_buffers", "rate_hz"}));
  LINELOC_TRY(sec.read("source", c.source));
  if (c.source != "sim-render" && c.source != "dc1394" && c.source.rfind("dc1394:", 0) != 0) {
    return Error{sec.where("source") + ": '" + c.source +
                 "' is not a camera (dc1394, dc1394:GUID or sim-render)"};
  }
  LINELOC_TRY(resolve_input(sec, "description", dir, c.description));
  LINELOC_TRY(resolve_input(sec, "stereo", dir, c.stereo));
  LINELOC_TRY(resolve_input(sec, "classifier", dir, c.classifier));
  LINELOC_TRY(sec.read("frame_timeout", c.frame_timeout, 0.01, 60));
  LINELOC_TRY(sec.read("view_attempts", c.view_attempts, 1, 20));
  LINELOC_TRY(sec.read("pool_buffers", c.pool_buffers, 7, 32));
  LINELOC_TRY(sec.read("rate_hz", c.rate_hz, 0.1, 240));
  return ok_status();
}

Status read_pantilt(const YamlSection& sec, PanTiltSection& p) {
  LINELOC_TRY(sec.expect({"port", "baud", "velocity", "acceleration", "homing_velocity", "settle",
                          "motion_timeout", "sweep_tilt", "reply_timeout"}));
  auto& o = p.options;
  LINELOC_TRY(sec.read("port", p.port));
  if (p.port.empty()) return Error{sec.where("port") + ": must not be empty"};
  o.link.port = p.port;
  LINELOC_TRY(sec.read("baud", o.link.baud, 1200, 921600));
  LINELOC_TRY(sec.read("velocity", o.velocity_deg_s, 1, 360));
  LINELOC_TRY(sec.read("acceleration", o.acceleration_deg_s2, 1, 5000));
  LINELOC_TRY(sec.read("homing_velocity", o.homing_velocity_deg_s, 1, 180));
  LINELOC_TRY(sec.read("settle", o.settle_s, 0, 10));
  LINELOC_TRY(sec.read("motion_timeout", o.motion_timeout_s, 0.5, 120));
  LINELOC_TRY(sec.read("sweep_tilt", o.sweep_tilt_deg, -60, 60));
  LINELOC_TRY(sec.read("reply_timeout", o.link.reply_timeout_s, 0.005, 5));
  return ok_status();
}

Status read_acquisition(const YamlSection& sec, AcquisitionConfig& a) {
  LINELOC_TRY(sec.expect({"stopped_speed", "stopped_for", "min_travel", "moved_abort", "sweep_attempts"}));
  LINELOC_TRY(sec.read("stopped_speed", a.stopped_speed, 0.001, 1));
  LINELOC_TRY(sec.read("stopped_for", a.stopped_for, 0, 60));
  LINELOC_TRY(sec.read("min_travel", a.min_travel, 0, 1000));
  LINELOC_TRY(sec.read("moved_abort", a.moved_abort, 0.001, 10));
  LINELOC_TRY(sec.read("sweep_attempts", a.sweep_attempts, 1, 10));
  return ok_status();
}

Status read_initial_pose(const YamlSection& sec, std::optional<InitialPose>& out) {
  LINELOC_TRY(sec.expect({"x", "y", "sigma_xy", "theta", "sigma_theta"}));
  for (const char* k : {"x", "y", "sigma_xy"}) {
    if (!sec.has(k)) return Error{sec.where(k) + ": required (metres)"};
  }
  InitialPose p;
  LINELOC_TRY(sec.read("x", p.x));
  LINELOC_TRY(sec.read("y", p.y));
  LINELOC_TRY(sec.read("sigma_xy", p.sigma_xy, 1e-3, 1e4));
  if (sec.has("theta")) {
    double theta = 0;
    LINELOC_TRY(sec.read("theta", theta, -10, 10));
    p.theta = theta;
    double sigma = 0.1745;
    LINELOC_TRY(sec.read("sigma_theta", sigma, 1e-4, 4));
    p.sigma_theta = sigma;
  } else if (sec.has("sigma_theta")) {
    return Error{sec.where("sigma_theta") + ": needs theta"};
  }
  out = p;
  return ok_status();
}

Status read_server(const YamlSection& sec, ServerConfig& s) {
  LINELOC_TRY(sec.expect({"socket", "group", "mode"}));
  LINELOC_TRY(read_path(sec, "socket", s.socket));
  if (s.socket.empty()) return Error{sec.where("socket") + ": must not be empty"};
  LINELOC_TRY(sec.read("group", s.group));
  if (sec.has("mode")) {
    std::string text;
    LINELOC_TRY(sec.read("mode", text));
    char* end = nullptr;
    const unsigned long mode = std::strtoul(text.c_str(), &end, 8);
    if (text.empty() || *end != '\0' || mode > 0777) {
      return Error{sec.where("mode") + ": '" + text + "' is not an octal file mode such as 0660"};
    }
    s.mode = static_cast<unsigned>(mode);
  }
  return ok_status();
}

Status read_state(const YamlSection& sec, StateConfig& s) {
  LINELOC_TRY(sec.expect({"dir", "period", "warm_start"}));
  LINELOC_TRY(read_path(sec, "dir", s.dir));
  if (s.dir.empty()) return Error{sec.where("dir") + ": must not be empty"};
  LINELOC_TRY(sec.read("period", s.period, 0.05, 3600));
  LINELOC_TRY(sec.read("warm_start", s.warm_start));
  return ok_status();
}

Status read_thread_rt(const YamlSection& sec, RealtimeOptions& t) {
  LINELOC_TRY(sec.expect({"priority", "cpus"}));
  LINELOC_TRY(sec.read("priority", t.priority, 0, kMaxFifoPriority));
  LINELOC_TRY(sec.read("cpus", t.cpus, 0, kMaxCpuIndex));
  if (Status s = validate_realtime_options(t, sec.source() + ": realtime.threads"); !s.ok()) return s;
  return ok_status();
}

Status read_realtime(const YamlSection& sec, RealtimeConfig& r) {
  LINELOC_TRY(sec.expect({"mlockall", "threads"}));
  LINELOC_TRY(sec.read("mlockall", r.mlockall));
  const YamlSection threads = sec.section("threads");
  LINELOC_TRY(
      threads.expect({"camera", "pantilt", "odometry", "acquisition", "localization", "pose", "server"}));
  LINELOC_TRY(read_thread_rt(threads.section("camera"), r.camera));
  LINELOC_TRY(read_thread_rt(threads.section("pantilt"), r.pantilt));
  LINELOC_TRY(read_thread_rt(threads.section("odometry"), r.odometry));
  LINELOC_TRY(read_thread_rt(threads.section("acquisition"), r.acquisition));
  LINELOC_TRY(read_thread_rt(threads.section("localization"), r.localization));
  LINELOC_TRY(read_thread_rt(threads.section("pose"), r.pose));
  LINELOC_TRY(read_thread_rt(threads.section("server"), r.server));
  return ok_status();
}

Status read_faults(const YamlSection& sec, std::vector<SimFault>& out) {
  const YAML::Node& list = sec.node();
  if (!list || list.IsNull()) return ok_status();
  if (!list.IsSequence()) {
    return Error{sec.source() + ":" + std::to_string(list.Mark().line + 1) + ": sim.faults: expected a list"};
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YamlSection f(list[i], "sim.faults[" + std::to_string(i) + "]", sec.source());
    LINELOC_TRY(f.expect({"at", "pantilt_hangup", "can_silence", "camera_drop"}));
    SimFault fault;
    if (!f.has("at")) return Error{f.where("at") + ": required (seconds after the start)"};
    LINELOC_TRY(f.read("at", fault.at, 0, 1e6));
    int kinds = 0;
    if (f.has("pantilt_hangup")) {
      fault.kind = SimFault::Kind::kPanTiltHangUp;
      LINELOC_TRY(f.read("pantilt_hangup", fault.value, 0.01, 600));
      ++kinds;
    }
    if (f.has("can_silence")) {
      fault.kind = SimFault::Kind::kCanSilence;
      LINELOC_TRY(f.read("can_silence", fault.value, 0.01, 600));
      ++kinds;
    }
    if (f.has("camera_drop")) {
      fault.kind = SimFault::Kind::kCameraDrop;
      int frames = 0;
      LINELOC_TRY(f.read("camera_drop", frames, 1, 1000));
      fault.value = frames;
      ++kinds;
    }
    if (kinds != 1) {
      return Error{f.where("at") +
                   ": give exactly one of pantilt_hangup (s), can_silence (s), camera_drop (frames)"};
    }
    out.push_back(fault);
  }
  return ok_status();
}

Status read_sim(const YamlSection& sec, const fs::path& dir, SimConfig& s) {
  LINELOC_TRY(sec.expect({"world", "seed", "scans", "spacing", "stand_time", "trees", "map_errors",
                          "stop_after_scans", "start_sigma", "ground_truth", "faults"}));
  LINELOC_TRY(read_faults(sec.section("faults"), s.faults));
  LINELOC_TRY(resolve_input(sec, "world", dir, s.world));
  LINELOC_TRY(sec.read("seed", s.seed));
  LINELOC_TRY(sec.read("scans", s.scans, 1, 100000));
  LINELOC_TRY(sec.read("spacing", s.spacing, 0.5, 100));
  LINELOC_TRY(sec.read("stand_time", s.stand_time, 1, 600));
  LINELOC_TRY(sec.read("trees", s.trees));
  LINELOC_TRY(sec.read("map_errors", s.map_errors));
  LINELOC_TRY(sec.read("stop_after_scans", s.stop_after_scans, 0, 100000));
  LINELOC_TRY(sec.read("start_sigma", s.start_sigma, 0, 1000));
  LINELOC_TRY(read_path(sec, "ground_truth", s.ground_truth));
  return ok_status();
}

Status read_replay(const YamlSection& sec, const fs::path& dir, ReplayConfig& r) {
  LINELOC_TRY(sec.expect({"session", "speed", "loops", "from"}));
  if (!sec.has("session")) return Error{sec.where("session") + ": required (a session folder)"};
  LINELOC_TRY(resolve_input(sec, "session", dir, r.session));
  LINELOC_TRY(sec.read("speed", r.speed, 0, 1000));
  LINELOC_TRY(sec.read("loops", r.loops, 1, 1000000));
  LINELOC_TRY(sec.read_choice("from", r.from, {"auto", "frames", "scans"}));
  return ok_status();
}

}  // namespace

Result<DaemonConfig> parse_daemon_config(const std::string& yaml, const fs::path& file,
                                         const DaemonOverrides& overrides) {
  const std::string source = file.string();
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    return Error{source + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg};
  }
  const YamlSection top(root, "", source);
  if (!root || root.IsNull()) return Error{source + ": the file is empty"};
  if (Status s = top.expect({"lineloc_daemon", "profile", "map", "initial_pose", "seed", "camera", "pantilt",
                             "odometry", "acquisition", "localization", "server", "state", "realtime",
                             "logging", "sim", "replay"});
      !s.ok()) {
    return s.error();
  }
  int version = 0;
  if (!top.has("lineloc_daemon"))
    return Error{source + ":1: lineloc_daemon: required (the format version, 1)"};
  if (Status s = top.read("lineloc_daemon", version); !s.ok()) return s.error();
  if (version != 1) {
    return Error{top.where("lineloc_daemon") + ": version " + std::to_string(version) +
                 " is not supported (this linelocd reads version 1)"};
  }
  DaemonConfig c;
  c.file = fs::absolute(file);
  const fs::path dir = c.file.parent_path();
  if (!top.has("profile")) return Error{source + ":1: profile: required (hardware, sim or replay)"};
  if (Status s = top.read_choice("profile", c.profile, {"hardware", "sim", "replay"}); !s.ok())
    return s.error();

  const auto section_error = [&](const Status& s) -> Result<DaemonConfig> { return s.error(); };
  if (!top.has("map")) return Error{source + ":1: map: required (the map v1 file to localize against)"};
  if (Status s = resolve_input(top, "map", dir, c.localization.map); !s.ok()) return section_error(s);
  if (Status s = top.read("seed", c.localization.seed); !s.ok()) return section_error(s);
  if (top.has("initial_pose")) {
    if (Status s = read_initial_pose(top.section("initial_pose"), c.localization.initial_pose); !s.ok()) {
      return section_error(s);
    }
  }
  auto loc = localizer_options_from_yaml(root["localization"], source);
  if (!loc.ok()) return loc.error();
  c.localization.options = *loc;

  if (c.profile != "replay") {
    if (!top.has("camera")) return Error{source + ":1: camera: required in the " + c.profile + " profile"};
    if (Status s = read_camera(top.section("camera"), dir, c.camera); !s.ok()) return section_error(s);
    if (c.camera.description.empty()) {
      return Error{top.section("camera").where("description") + ": required (the camera.yaml)"};
    }
    if (Status s = read_pantilt(top.section("pantilt"), c.pantilt); !s.ok()) return section_error(s);
    if (!top.has("odometry"))
      return Error{source + ":1: odometry: required in the " + c.profile + " profile"};
    auto odo = drivers::parse_odometry_config(root, source);
    if (!odo.ok()) return odo.error();
    c.odometry = *odo;
  } else {
    for (const char* k : {"camera", "pantilt", "odometry"}) {
      if (top.has(k))
        return Error{top.where(k) + ": not used by the replay profile (the session provides it)"};
    }
    // The replay profile may still name a classifier and stereo options for sessions with frames.
  }
  if (Status s = read_acquisition(top.section("acquisition"), c.acquisition); !s.ok())
    return section_error(s);
  if (Status s = read_server(top.section("server"), c.server); !s.ok()) return section_error(s);
  if (Status s = read_state(top.section("state"), c.state); !s.ok()) return section_error(s);
  if (Status s = read_realtime(top.section("realtime"), c.realtime); !s.ok()) return section_error(s);
  const YamlSection logging = top.section("logging");
  if (Status s = logging.expect({"level"}); !s.ok()) return section_error(s);
  if (Status s = logging.read_choice("level", c.logging.level, {"trace", "debug", "info", "warn", "error"});
      !s.ok()) {
    return section_error(s);
  }

  if (c.profile == "sim") {
    if (!top.has("sim")) return Error{source + ":1: sim: required in the sim profile"};
    SimConfig sim;
    if (Status s = read_sim(top.section("sim"), dir, sim); !s.ok()) return section_error(s);
    if (sim.world.empty()) sim.world = c.localization.map;
    c.sim = sim;
    if (c.camera.source != "sim-render") {
      return Error{top.section("camera").where("source") +
                   ": the sim profile renders its camera (sim-render)"};
    }
  } else if (top.has("sim")) {
    return Error{top.where("sim") + ": only the sim profile takes a sim section"};
  }
  if (c.profile == "replay") {
    if (!top.has("replay")) return Error{source + ":1: replay: required in the replay profile"};
    ReplayConfig replay;
    if (Status s = read_replay(top.section("replay"), dir, replay); !s.ok()) return section_error(s);
    c.replay = replay;
  } else if (top.has("replay")) {
    return Error{top.where("replay") + ": only the replay profile takes a replay section"};
  }
  if (c.profile == "hardware" && c.camera.source == "sim-render") {
    return Error{top.section("camera").where("source") + ": sim-render needs the sim profile"};
  }
  if (c.profile != "replay") {
    c.pantilt.options.link.port = c.pantilt.port;
  }
  if (Status s = c.profile == "replay" ? ok_status() : drivers::biclops::check_options(c.pantilt.options);
      !s.ok()) {
    return Error{source + ": pantilt: " + s.error().message};
  }
  if (Status s = validate(c.localization.options); !s.ok()) {
    return Error{source + ": localization: " + s.error().message};
  }
  if (overrides.socket) c.server.socket = *overrides.socket;
  if (overrides.state_dir) c.state.dir = *overrides.state_dir;
  return c;
}

Result<DaemonConfig> load_daemon_config(const fs::path& file, const DaemonOverrides& overrides) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{file.string() + ": cannot read the configuration (no such file or not readable)"};
  std::ostringstream text;
  text << in.rdbuf();
  return parse_daemon_config(text.str(), file, overrides);
}

}  // namespace lineloc::daemon
