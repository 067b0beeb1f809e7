// The simulated robot of linelocd's `sim` profile: one world, one route and one clock behind the three
// simulated devices the real drivers talk to. start() builds the world from the map (trees, seeded looks),
// the localizer's map (with map errors, or the map itself), plans and drives the route (sim/session's
// plan_session, as `lineloc sim` does), then starts the clocked CAN bus (SimCanBus sending RouteTickSource
// frames on the route's 100 Hz steps) and the Biclops on its pty. make_camera() returns the rendered camera,
// wired to the same truth: the robot's true pose at the instant of each frame (SimTimeline, the bus's
// clock) and the head's true angles (BiclopsSim::stats()).
//
// Time: step k of the route happens at monotonic epoch_ns() + k * 10 ms, the time the bus sends the frame
// carrying the counters after step k; the route starts at start() (the robot stands stand_time / 2 at the
// first stop before it is "scanned", like every stop). The truth follows time, not frames: silence, bus-off
// or a missing client lose frames but the wheels turn on. Unix time, for the ground truth and whatever the
// daemon stamps: t_unix = t_mono + unix_offset_ns(), one offset sampled at start() (CLOCK_REALTIME minus
// CLOCK_MONOTONIC, the tightest of a few reads); a daemon that converts with the same offset (or its own,
// read at its start: they differ by microseconds unless the clock is stepped) matches write_ground_truth().
//
// Thread context: start/stop and the fault methods of biclops()/can_bus() from one controlling thread (stop()
// may come from another thread than start(); it is idempotent and joins both simulators); the truth
// accessors are const over immutable data and safe from any thread; the camera belongs to the camera thread.
// The camera keeps the world and the head alive itself, so it may outlive the robot (its head then stays
// where it stopped).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "core/session/session.hpp"
#include "drivers/sim/rendered_camera_source.hpp"
#include "drivers/sim/sim_can_bus.hpp"
#include "drivers/sim/sim_robot_options.hpp"
#include "drivers/sim/sim_timeline.hpp"
#include "drivers/xb3/camera_source.hpp"
#include "sim/session/simulated_session.hpp"

namespace lineloc::drivers::sim {

// One scan stop on the monotonic clock: the robot stands still from arrive_ns to leave_ns; scan_ns is the
// middle (where `lineloc sim` stamps the scan).
struct SimStop {
  int64_t arrive_ns = 0;
  int64_t scan_ns = 0;
  int64_t leave_ns = 0;
  Pose2 true_pose;
};

class SimRobot {
 public:
  static Result<std::unique_ptr<SimRobot>> start(const SimRobotOptions& options);
  SimRobot(const SimRobot&) = delete;
  SimRobot& operator=(const SimRobot&) = delete;
  ~SimRobot() { stop(); }
  void stop();

  // The rendered camera (needs options.camera), not yet configured: configure it with camera_config().
  Result<std::unique_ptr<RenderedCameraSource>> make_camera() const;
  // RGB8 at the camera's image size with its sensor_bytes, `rate_hz` as the camera's frame rate.
  Result<CameraConfig> camera_config(double rate_hz = 15.0) const;
  // The odometry section for the real driver: options.odometry with interface "unix:<can socket>".
  CanOdometryConfig odometry_config() const;
  const std::string& pty_path() const { return head_->path(); }

  // Truth (any thread).
  Pose2 true_pose_at(int64_t t_ns) const { return timeline_.pose_at(t_ns); }
  bool finished(int64_t t_ns) const { return timeline_.finished(t_ns); }
  const SimTimeline& timeline() const { return timeline_; }
  int64_t epoch_ns() const { return timeline_.epoch_ns(); }
  int64_t end_ns() const { return timeline_.time_of_step(timeline_.steps()); }
  const std::vector<SimStop>& stops() const { return stops_; }
  int64_t unix_offset_ns() const { return unix_offset_ns_; }
  double unix_seconds(int64_t t_mono_ns) const {
    return 1e-9 * static_cast<double>(t_mono_ns + unix_offset_ns_);
  }
  // The true trajectory at 20 Hz over the whole route, TUM, stamped in unix seconds (see above).
  Status write_ground_truth(const std::filesystem::path& path) const;
  // The rough start for a session.yaml-like initial pose: true start + N(0, initial_sigma) per axis
  // (seeded), orientation unknown.
  const InitialPose& initial_pose() const { return *session_.initial_pose; }
  const LineMap& localizer_map() const { return session_.localizer_map; }
  const lineloc::sim::World& world() const { return *world_; }
  const lineloc::sim::DrivenRun& run() const { return session_.run; }

  // The simulated devices, for fault injection (hang_up_for, set_faults, silence, bus_off, hang_up, ...).
  BiclopsSim& biclops() { return *head_; }
  SimCanBus& can_bus() { return *bus_; }

 private:
  SimRobot(SimRobotOptions options, lineloc::sim::SimulatedSession session, int64_t epoch_ns);

  SimRobotOptions options_;
  lineloc::sim::SimulatedSession session_;
  std::shared_ptr<const lineloc::sim::World> world_;
  SimTimeline timeline_;
  std::vector<SimStop> stops_;
  int64_t unix_offset_ns_ = 0;
  std::shared_ptr<BiclopsSim> head_;
  std::unique_ptr<SimCanBus> bus_;
};

}  // namespace lineloc::drivers::sim
