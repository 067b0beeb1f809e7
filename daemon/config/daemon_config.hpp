// linelocd's configuration (issue 5): one YAML file, validated in one place (load_daemon_config). Unknown
// keys are errors, every error names the file, the line, the key path and the reason, and the daemon exits 78
// (EX_CONFIG) on any of them. Relative paths inside the file resolve against the file's folder first, then
// against the shipped data directory (config/ in a source tree, /usr/share/lineloc when installed), so the
// profiles in config/ work from a checkout and from the package alike.
//
// Profiles: `hardware` (dc1394, serial, can0), `sim` (every device simulated on a map, each a separate device
// the real drivers talk to), `replay` (a recorded session played at its own pace or faster).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.hpp"
#include "core/mcl/localizer_options.hpp"
#include "core/session/session.hpp"
#include "daemon/process/realtime_options.hpp"
#include "drivers/biclops/biclops_driver.hpp"
#include "drivers/can_odometry/can_odometry_config.hpp"

namespace lineloc::daemon {

inline constexpr int kExitConfig = 78;  // EX_CONFIG: systemd's RestartPreventExitStatus=78 stops restarts

struct RealtimeConfig {
  bool mlockall = false;
  RealtimeOptions camera, pantilt, odometry, acquisition, localization, pose, server;
};

struct CameraSection {
  // "dc1394" | "dc1394:GUID" (hex) in the hardware profile; "sim-render" (the sim profile's rendered camera).
  std::string source = "dc1394";
  std::filesystem::path description;  // camera.yaml (DESIGN.md §5)
  std::filesystem::path stereo;       // stereo options YAML; empty = built-in defaults
  std::filesystem::path classifier;   // building classifier model; empty = none (every point building)
  double frame_timeout = 2.0;         // seconds to wait for one frame
  int view_attempts = 3;              // captures tried per view before the sweep is abandoned
  int pool_buffers = 8;               // raw frames in flight (six views of one sweep plus slack)
  double rate_hz = 15.0;
};

struct PanTiltSection {
  std::string port = "/dev/ttyUSB0";  // or "sim": the sim profile's pty
  drivers::biclops::BiclopsOptions options;
};

struct AcquisitionConfig {
  double stopped_speed = 0.02;  // m/s: below this (and turning below 1 deg/s) the robot counts as standing
  double stopped_for = 0.5;     // seconds standing before a sweep starts
  double min_travel = 1.0;      // metres since the last scan before the next sweep (the first one is free)
  double moved_abort = 0.05;    // metres of travel during a sweep that abandon it
  int sweep_attempts = 2;       // tries of a whole sweep at one stop
};

struct LocalizationSection {
  std::filesystem::path map;  // map v1 YAML the localizer matches against
  LocalizerOptions options;
  std::optional<InitialPose> initial_pose;  // absent: global localization (unless a warm start or sim start)
  uint64_t seed = 1;
};

struct ServerConfig {
  std::filesystem::path socket = "/run/lineloc/lineloc.sock";
  std::string group;  // empty: the daemon's own group
  unsigned mode = 0660;
};

struct StateConfig {
  std::filesystem::path dir = "/var/lib/lineloc";
  double period = 1.0;  // seconds between saves of the last pose
  bool warm_start = true;
};

// A fault the sim profile injects into its simulated devices, for the fault tests (issue 5, acceptance 4).
struct SimFault {
  enum class Kind { kPanTiltHangUp, kCanSilence, kCameraDrop };
  Kind kind = Kind::kPanTiltHangUp;
  double at = 0;     // seconds after the simulated devices started
  double value = 0;  // seconds (pantilt_hangup, can_silence) or frames (camera_drop)
};

struct SimConfig {
  std::filesystem::path world;  // the map the world is extruded from; empty = localization.map
  uint64_t seed = 1;
  int scans = 30;          // stops on the route
  double spacing = 5.0;    // metres between stops
  double stand_time = 20;  // seconds standing at each stop
  bool trees = true;
  bool map_errors = true;              // the localizer gets the map drawn with errors, the world is the truth
  int stop_after_scans = 0;            // > 0: exit cleanly after this many scans (for tests and the demo)
  double start_sigma = 5.0;            // metres of noise on the rough start given to the localizer
  std::filesystem::path ground_truth;  // where to write the route's truth (TUM); empty = state dir
  std::vector<SimFault> faults;  // `faults: [{at: 40, pantilt_hangup: 3}, {at: 90, can_silence: 2}, ...]`
};

struct ReplayConfig {
  std::filesystem::path session;  // a session v1 folder
  double speed = 1.0;             // 1 = its own pace, 2 = twice as fast, 0 = as fast as possible
  int loops = 1;                  // play it this many times (the soak test), restarting at its initial pose
  std::string from = "auto";      // auto | frames | scans
};

struct LoggingConfig {
  std::string level = "info";
};

struct DaemonConfig {
  std::filesystem::path file;  // where it was read from
  std::string profile;         // hardware | sim | replay
  CameraSection camera;
  PanTiltSection pantilt;
  drivers::CanOdometryConfig odometry;
  AcquisitionConfig acquisition;
  LocalizationSection localization;
  ServerConfig server;
  StateConfig state;
  RealtimeConfig realtime;
  LoggingConfig logging;
  std::optional<SimConfig> sim;
  std::optional<ReplayConfig> replay;
};

// Command-line overrides (DESIGN.md §5: --socket, --state-dir, --record).
struct DaemonOverrides {
  std::optional<std::filesystem::path> socket;
  std::optional<std::filesystem::path> state_dir;
};

// The folder relative paths fall back to: $LINELOC_DATA_DIR, else the source tree's config/ when it exists,
// else the installed data directory.
std::filesystem::path daemon_data_dir();

Result<DaemonConfig> load_daemon_config(const std::filesystem::path& file,
                                        const DaemonOverrides& overrides = {});
Result<DaemonConfig> parse_daemon_config(const std::string& yaml, const std::filesystem::path& file,
                                         const DaemonOverrides& overrides = {});

}  // namespace lineloc::daemon
