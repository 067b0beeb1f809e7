// The localization thread: owns the Localizer. Each ScanJob is predicted by the odometry since the previous
// scan and corrected; each set_pose / global command restarts the filter. Every new posterior goes to the
// pose thread, which anchors the map->odom correction on it (REP-105: a scan changes the correction, odometry
// moves the robot within the odom frame).
#include <poll.h>
#include <spdlog/spdlog.h>

#include <cmath>

#include "core/mcl/localizer.hpp"
#include "daemon/linelocd.hpp"
#include "daemon/pipeline/daemon_clock.hpp"
#include "daemon/process/heap.hpp"
#include "drivers/common/health.hpp"

namespace lineloc::daemon {

namespace {

std::array<double, 9> to_array(const Eigen::Matrix3d& m) {
  std::array<double, 9> a{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) a[3 * r + c] = m(r, c);
  }
  return a;
}

PoseUpdate prior_update(const InitialPose& p) {
  PoseUpdate u;
  u.from_scan = false;
  u.pose = {p.x, p.y, p.theta.value_or(0.0)};
  u.cov[0] = u.cov[4] = p.sigma_xy * p.sigma_xy;
  const double st = p.theta ? p.sigma_theta.value_or(0.1745) : M_PI;
  u.cov[8] = st * st;
  u.converged = false;
  return u;
}

}  // namespace

void Linelocd::localization_thread() {
  Pose2 last_odom;
  bool have_last = false;
  if (start_pose_) updates_.push(prior_update(*start_pose_));
  const int stop_after = config_.sim ? config_.sim->stop_after_scans : 0;
  while (!stopping()) {
    beat(ThreadId::kLocalization);
    pollfd fds[2] = {{scans_.fd(), POLLIN, 0}, {commands_.fd(), POLLIN, 0}};
    if (::poll(fds, 2, 200) <= 0) continue;
    if (fds[0].revents) scans_.drain();
    if (fds[1].revents) commands_.drain();
    LocalizerCommand cmd;
    while (commands_.pop(cmd)) {
      localizer_->reset(cmd.global ? std::nullopt : cmd.pose);
      have_last = false;
      if (cmd.pose) {
        spdlog::info("localization: set_pose ({:.2f}, {:.2f}), sigma {:.2f} m", cmd.pose->x, cmd.pose->y,
                     cmd.pose->sigma_xy);
        updates_.push(prior_update(*cmd.pose));
      } else {
        spdlog::info("localization: restarting as global localization");
      }
      counters_.converged.store(false);
      PoseUpdate reset = cmd.pose ? prior_update(*cmd.pose) : PoseUpdate{};
      reset.t_ns = drivers::monotonic_ns();
      reset.t_unix = unix_at(reset.t_ns);
      publish_live_view(nullptr, reset);  // the filter is empty until the next scan: UIs clear their cloud
    }
    ScanJob job;
    while (!stopping() && scans_.pop(job)) {
      beat(ThreadId::kLocalization);
      if (job.reset_before) {
        localizer_->reset(job.reset_before);
        have_last = false;
      }
      if (have_last) localizer_->predict(last_odom.between(job.odom));
      const int64_t t0 = drivers::monotonic_ns();
      const CorrectionReport report = localizer_->correct(job.scan);
      const double correction_s = 1e-9 * static_cast<double>(drivers::monotonic_ns() - t0);
      last_odom = job.odom;
      have_last = true;
      PoseUpdate u;
      u.from_scan = true;
      u.pose = report.estimate.pose;
      u.cov = to_array(report.estimate.covariance);
      u.converged = report.estimate.converged;
      u.particles = report.estimate.particles;
      u.neff = report.estimate.neff;
      u.has_odom = true;
      u.odom = job.odom;
      u.t_ns = job.t_ns;
      u.t_unix = job.t_unix;
      u.correction_s = correction_s;
      updates_.push(u);
      const uint64_t n = counters_.scans.fetch_add(1) + 1;
      publish_live_view(&job.scan, u);
      counters_.last_scan_ns.store(job.t_ns);
      counters_.last_scan_duration_s.store(job.build_s + correction_s);
      counters_.converged.store(u.converged);
      release_free_heap();  // a recovery search's temporaries go back to the kernel (daemon/process/heap.hpp)
      spdlog::info(
          "scan {}: ({:.2f}, {:.2f}, {:.1f} deg) {}, {} points, sweep and stereo {:.2f} s, correction {:.2f} "
          "s",
          n, u.pose.x, u.pose.y, u.pose.theta * 180.0 / M_PI, u.converged ? "converged" : "searching",
          job.scan.points.size(), job.build_s, correction_s);
      if ((stop_after > 0 && n >= static_cast<uint64_t>(stop_after)) || job.last) {
        finished_.store(true, std::memory_order_release);
      }
    }
  }
}

}  // namespace lineloc::daemon
