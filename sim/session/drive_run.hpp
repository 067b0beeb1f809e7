// The robot's run through the simulated world: it stands for a scan, drives `scan_spacing` metres along
// its route, stands for the next scan, and so on. Produces the true trajectory (ground truth) and the
// wheel odometry at 20 Hz, the scan stops, and an optional kidnapping (the robot is carried elsewhere
// without its wheels turning: ground truth jumps, odometry does not).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/common/result.hpp"
#include "core/session/session.hpp"
#include "sim/motion/path_follower.hpp"
#include "sim/odometry/wheel_odometry.hpp"
#include "sim/route/route_planner.hpp"

namespace lineloc::sim {

inline constexpr double kSimStep = 0.01;   // seconds per integration step of the true motion
inline constexpr int kStepsPerSample = 5;  // odometry and ground truth are written at 20 Hz

struct DriveOptions {
  int scans = 40;
  double scan_spacing = 5.0;  // metres driven between two scans
  double stand_time = 6.0;    // seconds standing per scan (six views); the scan is stamped mid-way
  std::optional<int> kidnap_before_scan;  // 1..scans-1: teleported after the previous scan
  MotionOptions motion;
  OdometryOptions odometry;
};

struct ScanStop {
  double t = 0;
  Pose2 true_pose;
};

struct Kidnap {
  int before_scan = 0;
  double t = 0;
  Pose2 from;
  Pose2 to;
};

// The systematic errors the odometry was given (for truth.yaml; the localizer must not know them).
struct OdometryErrors {
  double left_scale = 1;
  double right_scale = 1;
  double assumed_track_width = 0;
};

struct DrivenRun {
  double t0 = 0;
  Pose2 start;
  std::vector<StampedPose> odometry;     // odom frame, identity at t0
  std::vector<StampedPose> groundtruth;  // world frame, same stamps
  std::vector<ScanStop> scans;
  double route_length = 0;  // metres actually driven (a kidnapping carries the robot, it does not drive)
  std::optional<Kidnap> kidnap;
  OdometryErrors odometry_errors;
  // The measured wheel travel of every kSimStep from t0 (odometry[i] is the pose after step 5 i): what the
  // wheel encoders count, for the simulated CAN bus.
  std::vector<WheelOdometry::Travel> wheel_steps;
  // The true pose after every kSimStep from t0 (true_steps[k] after step k + 1; before the first step the
  // robot stands at `start`): the truth at the simulated CAN bus's rate, so its frames and the truth share
  // one timeline exactly.
  std::vector<Pose2> true_steps;
};

Status check_drive_options(const DriveOptions& options);

// The run's start time: a fixed unix time offset by the seed, so sessions are reproducible and distinct.
double session_start_time(std::uint64_t seed);

// Random draws: the route from stream "route", the odometry errors from "odometry", the kidnap spot from
// "kidnap", so a kidnapping leaves everything before it untouched.
Result<DrivenRun> drive_run(const RoutePlanner& planner, const DriveOptions& options, std::uint64_t seed);

}  // namespace lineloc::sim
