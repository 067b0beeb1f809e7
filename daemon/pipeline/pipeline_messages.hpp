// What the daemon's threads hand each other (DESIGN.md §2). Plain values moved through Channels.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "core/geometry/types.hpp"
#include "core/mcl/estimate.hpp"
#include "core/scan/omni_scan.hpp"
#include "core/session/session.hpp"
#include "drivers/xb3/frame_pool.hpp"

namespace lineloc::daemon {

// pan-tilt thread -> camera thread: the head has settled at a stop; capture a frame taken after `after_ns`.
struct CaptureRequest {
  uint64_t sweep = 0;
  int view = 0;
  double pan_deg = 0, tilt_deg = 0;  // measured by the head
  int64_t after_ns = 0;
};

// camera thread -> acquisition thread: one view of a sweep (or a failed capture, lease empty).
struct CapturedView {
  uint64_t sweep = 0;
  int view = 0;
  double pan_deg = 0, tilt_deg = 0;
  drivers::FrameLease lease;
};

// camera thread -> pan-tilt thread: the capture at this stop is over, the head may move on.
struct CaptureDone {
  uint64_t sweep = 0;
  int view = 0;
  bool ok = false;
};

// acquisition thread -> pan-tilt thread.
struct SweepRequest {
  uint64_t sweep = 0;
};

// pan-tilt thread -> acquisition thread.
struct SweepDone {
  uint64_t sweep = 0;
  bool ok = false;
  std::array<char, 160> reason{};  // why it failed (fixed size: no allocation on the way)
};

// acquisition (or the replay player) -> localization thread: one OmniScan to correct with.
struct ScanJob {
  uint64_t id = 0;
  OmniScan scan;
  Pose2 odom;                               // the odometry pose (odom frame) at the scan
  int64_t t_ns = 0;                         // monotonic time of the scan
  double t_unix = 0;                        // unix time of the same instant
  double build_s = 0;                       // seconds from the first view's capture to the OmniScan
  std::optional<InitialPose> reset_before;  // replay loops: start over here first
  bool last = false;                        // replay: the session's final scan
};

// server thread -> localization thread.
struct LocalizerCommand {
  bool global = false;              // restart as global localization
  std::optional<InitialPose> pose;  // set_pose
};

// localization thread -> pose thread: a new posterior (after a scan or a reset).
struct PoseUpdate {
  bool from_scan = true;
  Pose2 pose;
  std::array<double, 9> cov{};
  bool converged = false;
  int particles = 0;
  double neff = 0;
  bool has_odom = false;  // false: the pose is for "now" (set_pose), so anchor it at the latest odometry
  Pose2 odom;
  int64_t t_ns = 0;
  double t_unix = 0;
  double correction_s = 0;
};

// The odometry state the pose thread publishes for the acquisition thread (SeqLock).
struct MotionState {
  Pose2 odom;                  // latest integrated odometry pose
  double travelled = 0;        // metres integrated since start (both wheels' mean, absolute)
  int64_t last_motion_ns = 0;  // the last time the robot was seen moving
  int64_t last_data_ns = 0;    // the last increment
};

}  // namespace lineloc::daemon
