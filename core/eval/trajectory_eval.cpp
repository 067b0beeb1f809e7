#include "core/eval/trajectory_eval.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace lineloc {
namespace {

// Ground truth at t, clamped to its ends within the tolerance.
Result<Pose2> groundtruth_at(const std::vector<StampedPose>& gt, double t, double tolerance) {
  if (t < gt.front().t) {
    if (gt.front().t - t > tolerance)
      return Error{"lies " + std::to_string(gt.front().t - t) + " s before the ground truth starts"};
    return gt.front().pose;
  }
  if (t > gt.back().t) {
    if (t - gt.back().t > tolerance)
      return Error{"lies " + std::to_string(t - gt.back().t) + " s after the ground truth ends"};
    return gt.back().pose;
  }
  return interpolate_pose(gt, t);
}

// First index from which `ok(i)` holds for every later index; -1 when the last one fails or there is none.
template <typename Pred>
int first_index_staying(const std::vector<ScanError>& errors, Pred ok) {
  int first = static_cast<int>(errors.size());
  while (first > 0 && ok(errors[first - 1])) --first;
  return first == static_cast<int>(errors.size()) ? -1 : first;
}

}  // namespace

ErrorSummary summarize_errors(const std::vector<ScanError>& per_scan, int first) {
  ErrorSummary s;
  const int n = first < 0 ? 0 : std::max(0, static_cast<int>(per_scan.size()) - first);
  if (n == 0) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {0, nan, nan, nan, nan};
  }
  double sq = 0, sum = 0, max = 0, yaw_sq = 0;
  for (int i = first; i < static_cast<int>(per_scan.size()); ++i) {
    const ScanError& e = per_scan[i];
    sq += e.position_m * e.position_m;
    sum += e.position_m;
    max = std::max(max, e.position_m);
    yaw_sq += e.yaw_deg * e.yaw_deg;
  }
  s.n = n;
  s.ate_rmse_m = std::sqrt(sq / n);
  s.mean_m = sum / n;
  s.max_m = max;
  s.yaw_rmse_deg = std::sqrt(yaw_sq / n);
  return s;
}

Result<TrajectoryEvalResult> evaluate_trajectory(const std::vector<StampedPose>& groundtruth,
                                                 const std::vector<StampedPose>& estimate,
                                                 const TrajectoryEvalOptions& options) {
  if (groundtruth.empty()) return Error{"ground truth trajectory is empty"};
  if (estimate.empty()) return Error{"estimated trajectory is empty"};
  if (!(options.time_tolerance_s >= 0) || !(options.converged_position_m > 0) ||
      !(options.converged_yaw_deg > 0)) {
    return Error{"evaluation options: the time tolerance must be >= 0 and the thresholds > 0"};
  }
  for (std::size_t i = 1; i < groundtruth.size(); ++i) {
    if (groundtruth[i].t < groundtruth[i - 1].t) {
      return Error{"ground truth pose " + std::to_string(i) + " goes back in time"};
    }
  }

  TrajectoryEvalResult r;
  r.per_scan.reserve(estimate.size());
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const StampedPose& est = estimate[i];
    auto gt = groundtruth_at(groundtruth, est.t, options.time_tolerance_s);
    if (!gt) {
      return Error{"estimate " + std::to_string(i) + " (t = " + std::to_string(est.t) + ") " +
                   gt.error().message + " (tolerance " + std::to_string(options.time_tolerance_s) + " s)"};
    }
    ScanError e;
    e.t = est.t;
    e.groundtruth = *gt;
    e.estimate = est.pose;
    e.position_m = (est.pose.translation() - gt->translation()).norm();
    e.yaw_deg = rad2deg(wrap_angle(est.pose.theta - gt->theta));
    r.per_scan.push_back(e);
  }

  r.all = summarize_errors(r.per_scan, 0);
  r.converged_at = first_index_staying(
      r.per_scan, [&](const ScanError& e) { return e.position_m < options.converged_position_m; });
  r.converged_at_strict = first_index_staying(r.per_scan, [&](const ScanError& e) {
    return e.position_m < options.converged_position_m && std::abs(e.yaw_deg) < options.converged_yaw_deg;
  });
  r.after = summarize_errors(r.per_scan, r.converged_at);
  r.after_strict = summarize_errors(r.per_scan, r.converged_at_strict);
  return r;
}

}  // namespace lineloc
