// Trajectory evaluation: how far an estimate (one pose per scan) is from ground truth, without alignment —
// both live in the map frame, so any offset is a real localization error (unlike evo's default SE(3) fit).
#pragma once

#include <vector>

#include "core/common/result.hpp"
#include "core/geometry/types.hpp"
#include "core/session/session.hpp"

namespace lineloc {

struct TrajectoryEvalOptions {
  // An estimate may lie this far (seconds) before the first or after the last ground-truth stamp; it is then
  // compared with that end pose. Beyond it the evaluation fails rather than extrapolate.
  double time_tolerance_s = 0.05;
  double converged_position_m = 1.0;  // "converged": position error below this for every later scan
  double converged_yaw_deg = 5.0;     // ... and, for the strict variant, yaw error below this too
};

struct ScanError {
  double t = 0;
  Pose2 groundtruth;  // interpolated at t
  Pose2 estimate;
  double position_m = 0;  // Euclidean distance in the plane
  double yaw_deg = 0;     // signed, estimate - ground truth, wrapped to [-180, 180)
};

// RMSE figures over a set of scans; NaN (and n = 0) when the set is empty.
struct ErrorSummary {
  int n = 0;
  double ate_rmse_m = 0;
  double mean_m = 0;
  double max_m = 0;
  double yaw_rmse_deg = 0;
};

struct TrajectoryEvalResult {
  std::vector<ScanError> per_scan;  // one per estimate, in order
  ErrorSummary all;
  // First scan index from which on every position error is < converged_position_m; -1 when never (including
  // when the last scan is off).
  int converged_at = -1;
  // Likewise, with yaw error < converged_yaw_deg as well.
  int converged_at_strict = -1;
  ErrorSummary after;         // scans converged_at .. end
  ErrorSummary after_strict;  // scans converged_at_strict .. end
};

// Fails when either trajectory is empty, ground truth goes back in time, an option is not positive, or an
// estimate lies outside ground truth by more than the tolerance (the message names the estimate's index).
Result<TrajectoryEvalResult> evaluate_trajectory(const std::vector<StampedPose>& groundtruth,
                                                 const std::vector<StampedPose>& estimate,
                                                 const TrajectoryEvalOptions& options = {});

// Summary over per_scan[first..end); exposed for reports over other ranges.
ErrorSummary summarize_errors(const std::vector<ScanError>& per_scan, int first);

}  // namespace lineloc
