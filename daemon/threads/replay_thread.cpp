// The replay thread (replay profile): plays a recorded session into the same channels the driver threads
// feed, at the session's own pace times replay.speed, or as fast as the localizer takes it (speed 0). It is
// not a driver thread, so a full channel makes it wait rather than lose data: a replay loses no odometry.
#include <spdlog/spdlog.h>

#include <cmath>

#include "core/session/session.hpp"
#include "daemon/linelocd.hpp"
#include "drivers/common/health.hpp"

namespace lineloc::daemon {

namespace {

// Pushes, waiting while the channel is full; false when the daemon stops first.
template <typename C, typename T>
bool push_waiting(C& channel, T value, const std::atomic<bool>& stop) {
  while (!channel.push(value)) {
    if (stop.load(std::memory_order_acquire)) return false;
    drivers::sleep_for_s(0.002);
  }
  return true;
}

}  // namespace

void Linelocd::replay_thread() {
  const ReplayConfig& rc = *config_.replay;
  auto session = load_session(rc.session);
  if (!session.ok()) {
    spdlog::error("replay: {}", session.error().message);
    finished_.store(true);
    return;
  }
  std::vector<std::size_t> scan_order;
  for (std::size_t i = 0; i < session->scans.size(); ++i) {
    if (session->scans[i].ply && rc.from != "frames") scan_order.push_back(i);
  }
  if (scan_order.empty() || session->odometry.size() < 2) {
    spdlog::error(
        "replay: {}: no point scans (scans/*.ply) and odometry to play; sessions with only raw frames "
        "replay with `lineloc replay` (the daemon replays point scans)",
        rc.session.string());
    finished_.store(true);
    return;
  }
  const auto& odo = session->odometry;
  uint64_t scan_id = 0;
  for (int loop = 0; loop < rc.loops && !stopping(); ++loop) {
    const double t0 = odo.front().t;
    const int64_t wall0 = drivers::monotonic_ns();
    const auto pace = [&](double t) {
      if (rc.speed <= 0) return;
      const int64_t due = wall0 + static_cast<int64_t>((t - t0) / rc.speed * 1e9);
      while (!stopping()) {
        const int64_t left = due - drivers::monotonic_ns();
        if (left <= 0) return;
        beat(ThreadId::kReplay);
        drivers::sleep_for_s(std::min(0.1, 1e-9 * static_cast<double>(left)));
      }
    };
    std::size_t next_odo = 1, next_scan = 0;
    Pose2 prev = odo.front().pose;
    while (!stopping() && (next_odo < odo.size() || next_scan < scan_order.size())) {
      beat(ThreadId::kReplay);
      const double t_odo = next_odo < odo.size() ? odo[next_odo].t : INFINITY;
      const auto& entry =
          next_scan < scan_order.size() ? session->scans[scan_order[next_scan]] : session->scans[0];
      const double t_scan = next_scan < scan_order.size() ? entry.t : INFINITY;
      if (t_odo <= t_scan) {
        pace(t_odo);
        drivers::OdometryIncrement inc;
        inc.delta = prev.between(odo[next_odo].pose);
        const double d = std::hypot(inc.delta.x, inc.delta.y) * (inc.delta.x < 0 ? -1.0 : 1.0);
        inc.d_left = inc.d_right = d;
        inc.t_ns = drivers::monotonic_ns();
        inc.t_unix = odo[next_odo].t;
        prev = odo[next_odo].pose;
        ++next_odo;
        if (!push_waiting(odometry_, inc, stop_)) return;
        counters_.odometry_increments.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      pace(t_scan);
      auto scan = read_ply(*entry.ply);
      ++next_scan;
      if (!scan.ok()) {
        counters_.scans_abandoned.fetch_add(1);
        spdlog::error("replay: {}", scan.error().message);
        continue;
      }
      auto odom = interpolate_pose(odo, t_scan);
      if (!odom.ok()) {
        counters_.scans_abandoned.fetch_add(1);
        spdlog::error("replay: scan at {:.3f}: {}", t_scan, odom.error().message);
        continue;
      }
      ScanJob job;
      job.id = ++scan_id;
      job.scan = std::move(*scan);
      job.odom = *odom;
      job.t_ns = drivers::monotonic_ns();
      job.t_unix = t_scan;
      if (next_scan == 1) job.reset_before = session->initial_pose;  // each loop starts as the session does
      job.last = loop + 1 == rc.loops && next_scan == scan_order.size();
      if (!push_waiting(scans_, std::move(job), stop_)) return;
    }
  }
}

}  // namespace lineloc::daemon
