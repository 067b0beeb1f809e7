// The typed messages of socket protocol v1 (DESIGN.md §5): what the daemon publishes (VERSION, POSE,
// STATUS, ERROR; since v1.1 also PARTICLES and GRID) and what clients ask for (watch, poll, status, set_pose,
// global). Plain data shared by the
// daemon and its clients; the JSON-lines codec that turns them into bytes and back is
// core/protocol/codec.hpp. Angles are radians here; the wire carries them as the protocol says.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace lineloc::protocol {

inline constexpr int kProtoMajor = 1;
inline constexpr int kProtoMinor = 1;                 // 1.1: PARTICLES and GRID, watch "particles" and "grid"
inline constexpr int kMaxWatchParticles = 10000;      // the largest "particles" a watch may ask for
inline constexpr std::size_t kMaxRequestLine = 4096;  // bytes, without the '\n'
inline constexpr int kMaxClients = 64;

struct VersionMessage {
  std::string release;  // e.g. "0.1.0"
  int proto_major = kProtoMajor;
  int proto_minor = kProtoMinor;
};

enum class PoseSource { kScan, kOdom };

struct PoseMessage {
  uint64_t seq = 0;   // increases by one per POSE published, across sources
  double t = 0;       // unix seconds of the data the pose is for
  double t_mono = 0;  // CLOCK_MONOTONIC seconds of the same instant
  double x = 0, y = 0, theta = 0;
  std::array<double, 9> cov{};  // row-major over x, y, theta
  PoseSource source = PoseSource::kScan;
  bool converged = false;
  int particles = 0;
  double neff = 0;
};

// One driver's line of STATUS.
struct DriverStatus {
  std::string name;     // "camera", "pantilt", "odometry"
  std::string kind;     // "dc1394", "sim", "replay", "serial", "can", "unix"...
  std::string state;    // "ok" | "degraded" | "down"
  double rate_hz = 0;   // data rate over the last few seconds
  uint64_t frames = 0;  // the common counters of drivers/common/health.hpp
  uint64_t errors = 0;
  uint64_t retries = 0;
  uint64_t drops = 0;
  uint64_t reconnects = 0;
  double last_data_age_s = -1;  // negative: never
  std::string detail;           // last error or other short note; empty when none
};

struct QueueStatus {
  std::string name;
  uint64_t capacity = 0;
  uint64_t high_water = 0;  // most items it ever held
  uint64_t full = 0;        // pushes refused because it was full
};

// The daemon's pipeline counters (STATUS "pipeline"), filled in by the service: what crossed its channels
// and what was lost on the way.
struct PipelineCounters {
  uint64_t odometry_increments = 0;  // odometry increments put into the odometry channel
  uint64_t odometry_applied = 0;     // of those, taken and applied by the pose thread
  uint64_t odometry_lost = 0;        // increments a full odometry channel refused (0 on replay: it waits)
  uint64_t sweeps = 0;               // pan-tilt sweeps started
  uint64_t view_retries = 0;         // camera views captured again after a failed capture
  uint64_t poses_published = 0;      // POSE messages the pose thread made
  uint64_t publish_refused = 0;      // of those, refused by the hand-over to the server
};

// The socket server's own counters, filled in by the server like `clients` (a service leaves them zero).
struct ServerCounters {
  uint64_t accepted = 0;      // connections accepted, refused ones included
  uint64_t refused = 0;       // connections closed at once: too many clients
  uint64_t dropped_slow = 0;  // clients dropped because they stopped reading
  uint64_t bad_requests = 0;  // request lines answered with ERROR
  uint64_t published = 0;     // POSE messages handed to the server
  uint64_t publish_full = 0;  // POSE messages refused: the hand-over queue was full
};

struct StatusMessage {
  double t = 0;
  double t_mono = 0;
  std::string profile;  // "hardware" | "sim" | "replay"
  std::string state;    // "starting" | "ok" | "degraded"
  std::vector<DriverStatus> drivers;
  std::vector<QueueStatus> queues;
  uint64_t scans = 0;            // OmniScans localized
  uint64_t scans_abandoned = 0;  // sweeps that could not complete
  double last_scan_duration_s = 0;
  bool converged = false;
  int clients = 0;
  PipelineCounters pipeline;
  ServerCounters server;
  std::vector<std::string> notes;  // e.g. "SCHED_FIFO refused for camera: Operation not permitted"
};

struct ErrorMessage {
  std::string message;
};

// v1.1: at most the asked-for number of representative samples of the posterior after a scan's correction
// (or after set_pose/global, then usually empty: the filter is placed at the next scan). x, y, theta and w
// have the same length; w sums to 1 over the samples sent. The wire rounds x, y to 1 mm and theta to 1e-4
// rad.
struct ParticlesMessage {
  double t = 0;       // unix seconds of the scan
  double t_mono = 0;  // CLOCK_MONOTONIC seconds of the same instant
  uint64_t scan = 0;  // scans localized so far (the one these particles are after)
  int total = 0;      // particles in the filter
  std::vector<double> x, y, theta, w;
};

// v1.1: the last scan's local grid (robot frame) as an 8-bit grayscale PNG, at most 256 x 256. Pixel (col,
// row) covers the robot-frame point (origin_x + (col + 0.5) * cell, origin_y - (row + 0.5) * cell): columns
// go +x, rows go -y, so at theta = 0 the image reads like the map. Value 0..255 = smoothed vote / its
// maximum.
struct GridMessage {
  double t = 0;
  uint64_t scan = 0;
  double x = 0, y = 0, theta = 0;  // the posterior mean after that scan ("pose")
  double cell = 0;                 // metres per pixel
  int width = 0, height = 0;
  double origin_x = 0, origin_y = 0;  // robot-frame (x, y) of the image's top-left corner
  std::string png_base64;
};

// Requests.
struct WatchRequest {
  bool enable = true;
  int particles = 0;  // v1.1: send PARTICLES with at most this many samples (0: none), 0..kMaxWatchParticles
  bool grid = false;  // v1.1: send GRID after each scan
};
struct PollRequest {};
struct StatusRequest {};
struct SetPoseRequest {
  double x = 0, y = 0;
  std::optional<double> theta;               // absent: orientation unknown
  double sigma_xy = 1.0;                     // metres
  double sigma_theta = 0.17453292519943295;  // radians (10 deg), used when theta is given
};
struct GlobalRequest {};

using Request = std::variant<WatchRequest, PollRequest, StatusRequest, SetPoseRequest, GlobalRequest>;

}  // namespace lineloc::protocol
