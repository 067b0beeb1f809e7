#include "sim/session/drive_run.hpp"

#include <cmath>
#include <string>

#include "core/geometry/arc_odometry.hpp"

namespace lineloc::sim {
namespace {

constexpr std::int64_t kCentisecondsPerStep = 1;
static_assert(kSimStep == 0.01, "timestamps count centiseconds");

// Steps the true motion and the odometry together and records both at 20 Hz.
class Recorder {
 public:
  Recorder(DrivenRun& run, WheelOdometry& odometry, double track_width, std::uint64_t seed,
           const Pose2& start)
      : run_(run), odometry_(odometry), track_width_(track_width), pose_(start) {
    start_cs_ = static_cast<std::int64_t>(std::llround(session_start_time(seed) * 100.0));
    record();
  }

  double now() const { return time_of(steps_); }
  const Pose2& pose() const { return pose_; }
  void set_pose(const Pose2& p) { pose_ = p; }

  // One step at (v, w): exact arc for both the truth and (with its errors) the odometry.
  void step(const Velocity& vel) {
    const WheelTravel travel = wheel_travel(vel.v, vel.w, kSimStep, track_width_);
    pose_ = integrate_arc(pose_, travel.left, travel.right, track_width_);
    odometry_.step(travel.left, travel.right);
    run_.wheel_steps.push_back(odometry_.last_measured());
    run_.true_steps.push_back(pose_);
    run_.route_length += std::abs(vel.v) * kSimStep;
    ++steps_;
    if (steps_ % kStepsPerSample == 0) record();
  }
  void stand(double seconds) {
    const auto n = static_cast<std::int64_t>(std::llround(seconds / kSimStep));
    for (std::int64_t i = 0; i < n; ++i) step({0, 0});
  }
  std::int64_t steps() const { return steps_; }

 private:
  // Integer centiseconds divided once: the double nearest the decimal stamp, which prints short.
  double time_of(std::int64_t steps) const {
    return static_cast<double>(start_cs_ + steps * kCentisecondsPerStep) / 100.0;
  }
  void record() {
    run_.groundtruth.push_back({now(), pose_});
    run_.odometry.push_back({now(), odometry_.pose()});
  }

  DrivenRun& run_;
  WheelOdometry& odometry_;
  double track_width_;
  std::int64_t start_cs_ = 0;
  std::int64_t steps_ = 0;
  Pose2 pose_;
};

}  // namespace

Status check_drive_options(const DriveOptions& o) {
  if (o.scans < 1) return Error{"sim: the number of scans must be >= 1"};
  if (!(o.scan_spacing > 0)) return Error{"sim: the scan spacing must be > 0"};
  if (!(o.stand_time >= 0)) return Error{"sim: the standing time must be >= 0"};
  if (o.kidnap_before_scan && (*o.kidnap_before_scan < 1 || *o.kidnap_before_scan >= o.scans)) {
    return Error{"sim: --kidnap " + std::to_string(*o.kidnap_before_scan) +
                 " must be between 1 and scans - 1 (" + std::to_string(o.scans - 1) + ")"};
  }
  if (!(o.motion.speed > 0 && o.motion.acceleration > 0 && o.motion.max_turn_rate > 0 &&
        o.motion.turn_acceleration > 0 && o.motion.lookahead > 0)) {
    return Error{"sim: speeds, accelerations and the lookahead must be > 0"};
  }
  return check_odometry_options(o.odometry);
}

double session_start_time(std::uint64_t seed) { return 1.7e9 + static_cast<double>(seed % 1000000); }

Result<DrivenRun> drive_run(const RoutePlanner& planner, const DriveOptions& options, std::uint64_t seed) {
  if (Status s = check_drive_options(options); !s) return s.error();
  Rng route = make_stream(seed, "route");
  Rng kidnap = make_stream(seed, "kidnap");
  WheelOdometry odometry(options.odometry, make_stream(seed, "odometry"));

  DrivenRun run;
  run.t0 = session_start_time(seed);
  run.odometry_errors = {odometry.left_scale(), odometry.right_scale(), odometry.assumed_track_width()};
  run.start = planner.random_start(route);
  Recorder rec(run, odometry, options.odometry.track_width, seed, run.start);
  // Generous: a robot that has not made it in this time is stuck, which is a bug or a hopeless map.
  const double budget =
      options.scans * (options.stand_time + 20.0 * options.scan_spacing / options.motion.speed) + 600;
  const double deadline = rec.now() + budget;

  std::optional<PathFollower> follower;
  Velocity vel;
  int failed_legs = 0;
  for (int scan = 0; scan < options.scans; ++scan) {
    if (scan > 0 && options.kidnap_before_scan == scan) {
      const auto to = planner.kidnap_spot(rec.pose().translation(), kidnap);
      if (!to) return Error{"sim: no free spot to carry the kidnapped robot to (map too small?)"};
      run.kidnap = Kidnap{scan, rec.now(), rec.pose(), *to};
      rec.set_pose(*to);
      follower.reset();
    }
    double to_go = scan == 0 ? 0.0 : options.scan_spacing;
    while (to_go > 1e-9) {
      if (rec.now() > deadline) return Error{"sim: the robot is stuck (no progress along its route)"};
      if (!follower || follower->finished()) {
        // A new leg starts from wherever the robot stands (it may be a little off the last one).
        auto leg = planner.next_leg(rec.pose().translation(), route);
        if (!leg) {
          if (++failed_legs > 20)
            return Error{"sim: no route found from (" + std::to_string(rec.pose().x) + ", " +
                         std::to_string(rec.pose().y) + ")"};
          rec.stand(1.0);  // a real robot would wait and replan; the clock keeps running
          continue;
        }
        failed_legs = 0;
        follower.emplace(std::move(*leg), options.motion);
      }
      vel = follower->command(rec.pose(), vel, to_go, kSimStep);
      to_go -= vel.v * kSimStep;
      rec.step(vel);
    }
    vel = {};
    rec.stand(0.5 * options.stand_time);
    run.scans.push_back({rec.now(), rec.pose()});
    rec.stand(0.5 * options.stand_time);
  }
  return run;
}

}  // namespace lineloc::sim
