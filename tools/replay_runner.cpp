#include "tools/replay_runner.hpp"

namespace lineloc::tools {

Result<ReplayOutput> replay_session(const Session& session, Localizer& localizer, const ScanCallback& on_scan,
                                    const ScanLoader& load) {
  ReplayOutput out;
  localizer.reset(session.initial_pose);
  std::optional<Pose2> previous_odom;
  const int n = static_cast<int>(session.scans.size());
  for (int i = 0; i < n; ++i) {
    const ScanEntry& entry = session.scans[i];
    if (!entry.ply && !load) {
      return Error{(session.dir / "scans.txt").string() + ": scan " + std::to_string(i) +
                   " has no PLY; building scans from raw frames needs the stereo image path"};
    }
    auto odom = interpolate_pose(session.odometry, entry.t);
    if (!odom.ok()) {
      return Error{(session.dir / "odometry.tum").string() + ": no odometry at scan " + std::to_string(i) +
                   " (t=" + std::to_string(entry.t) + "): " + odom.error().message};
    }
    if (previous_odom) localizer.predict(previous_odom->between(*odom));
    previous_odom = *odom;
    auto scan = load ? load(i, entry) : read_ply(*entry.ply);
    if (!scan.ok()) return scan.error();
    scan->t = entry.t;
    CorrectionReport report = localizer.correct(*scan);
    if (report.estimate.particles > 0) out.estimates.push_back({entry.t, report.estimate.pose});
    out.reports.push_back(report);
    if (on_scan) on_scan(ScanStep{i, n, entry.t, &scan.value(), &out.reports.back(), &localizer});
  }
  return out;
}

}  // namespace lineloc::tools
