// The pose thread: the one publisher of POSE. It integrates odometry at CAN rate and publishes
// `source: "odom"` poses between scans (the last scan's map->odom correction applied to the latest odometry,
// the covariance grown by the motion model's per-metre noise); each posterior from the localization thread
// moves the correction and is published as `source: "scan"`. It also tells the acquisition thread whether the
// robot stands still (MotionState).
#include <poll.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <ctime>

#include "daemon/linelocd.hpp"
#include "daemon/pipeline/daemon_clock.hpp"
#include "daemon/record/session_recorder.hpp"
#include "drivers/common/health.hpp"

namespace lineloc::daemon {

void Linelocd::pose_thread() {
  MotionState motion;
  Pose2 map_from_odom;
  PoseUpdate fix;  // the last posterior
  bool have_fix = false;
  double travelled_since_fix = 0, turned_since_fix = 0;
  uint64_t seq = 0;
  const auto& noise = config_.localization.options.motion;
  const double stopped_speed = config_.acquisition.stopped_speed;
  const int64_t odometry_timeout_ns = static_cast<int64_t>(config_.odometry.timeout * 1e9);
  // Publishes the pose at odometry pose `odom`, which was the robot's at t_ns: a scan's POSE is the posterior
  // at the scan (its time and its pose; the correction may finish seconds later, after the robot drove on),
  // an odom POSE the latest odometry.
  const auto publish = [&](protocol::PoseSource source, int64_t t_ns, double t_unix, const Pose2& odom) {
    const Pose2 pose = map_from_odom.compose(odom);
    protocol::PoseMessage m;
    m.seq = ++seq;
    m.t = t_unix;
    m.t_mono = 1e-9 * static_cast<double>(t_ns);
    m.x = pose.x;
    m.y = pose.y;
    m.theta = pose.theta;
    m.cov = fix.cov;
    // Dead reckoning since the fix: the motion model's noise (sigma per sqrt(metre) travelled, per degree
    // turned), added to the fix's covariance.
    const double sxy2 = 0.5 *
                        (noise.x_per_metre * noise.x_per_metre + noise.y_per_metre * noise.y_per_metre) *
                        travelled_since_fix;
    const double deg = M_PI / 180.0;
    const double st_m = noise.theta_deg_per_metre * deg;
    const double st_turn = noise.theta_deg_per_degree * turned_since_fix;
    m.cov[0] += sxy2;
    m.cov[4] += sxy2;
    m.cov[8] += st_m * st_m * travelled_since_fix + st_turn * st_turn;
    m.source = source;
    m.converged = fix.converged;
    m.particles = fix.particles;
    m.neff = fix.neff;
    latest_.store(m);
    counters_.poses_published.fetch_add(1, std::memory_order_relaxed);
    if (publish_ && !publish_(m)) counters_.publish_refused.fetch_add(1, std::memory_order_relaxed);
  };
  while (!stopping()) {
    beat(ThreadId::kPose);
    pollfd fds[2] = {{odometry_.fd(), POLLIN, 0}, {updates_.fd(), POLLIN, 0}};
    const int ready = ::poll(fds, 2, 100);
    // Odometry silent past its timeout: the robot may be moving unseen, so the pose is no longer a fix.
    const int64_t now = drivers::monotonic_ns();
    if (have_fix && fix.converged && motion.last_data_ns > 0 &&
        now - motion.last_data_ns > odometry_timeout_ns) {
      fix.converged = false;
      counters_.converged.store(false);
      spdlog::warn("odometry silent for {:.1f} s: the pose is not converged until the next scan",
                   1e-9 * static_cast<double>(now - motion.last_data_ns));
      publish(protocol::PoseSource::kOdom, now, unix_at(now), motion.odom);
    }
    if (ready <= 0) continue;
    if (fds[0].revents) odometry_.drain();
    if (fds[1].revents) updates_.drain();
    PoseUpdate u;
    while (updates_.pop(u)) {
      // The correction that puts the odometry pose of the fix onto the fix.
      const Pose2 odom_at = u.has_odom ? u.odom : motion.odom;
      map_from_odom = u.pose.compose(odom_at.inverse());
      fix = u;
      have_fix = true;
      travelled_since_fix = turned_since_fix = 0;
      const int64_t t_ns = u.has_odom ? u.t_ns : drivers::monotonic_ns();
      publish(u.from_scan ? protocol::PoseSource::kScan : protocol::PoseSource::kOdom, t_ns,
              u.has_odom ? u.t_unix : unix_at(t_ns), odom_at);
    }
    drivers::OdometryIncrement inc;
    bool moved = false;
    int64_t t_last = 0;
    double t_last_unix = 0;
    while (odometry_.pop(inc)) {
      counters_.odometry_applied.fetch_add(1, std::memory_order_relaxed);
      const double dist = 0.5 * std::abs(inc.d_left + inc.d_right);
      const double dt =
          motion.last_data_ns > 0 ? 1e-9 * static_cast<double>(inc.t_ns - motion.last_data_ns) : 0;
      motion.odom = motion.odom.compose(inc.delta);
      motion.travelled += dist;
      travelled_since_fix += dist;
      turned_since_fix += std::abs(inc.delta.theta);
      const bool moving =
          dt > 0 && (dist / dt > stopped_speed || std::abs(inc.delta.theta) / dt > M_PI / 180.0);
      if (moving || motion.last_motion_ns == 0) motion.last_motion_ns = inc.t_ns;
      motion.last_data_ns = inc.t_ns;
      t_last_unix = inc.t_unix > 0 ? inc.t_unix : unix_at(inc.t_ns);
      if (recorder_) recorder_->record_odometry(t_last_unix, motion.odom);
      moved = true;
      t_last = inc.t_ns;
    }
    if (moved) {
      motion_.store(motion);
      if (have_fix) publish(protocol::PoseSource::kOdom, t_last, t_last_unix, motion.odom);
    }
  }
}

}  // namespace lineloc::daemon
