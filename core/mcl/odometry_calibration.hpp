// Online calibration of the wheel odometry's systematic heading error. Real differential-drive odometry is
// wrong mostly in the same way every metre: one tyre a fraction of a percent larger than the other turns a
// straight run into an arc (UMBmark's "type B" error), and a wrong track width over- or under-counts every
// turn ("type A"). The motion model's noise is a random walk, so over an open stretch where the scans see no
// wall its cloud spreads around dead reckoning that drifts quadratically away from the truth: 0.4 deg per
// metre of drift is 0.8 m of lateral error after 15 m. This estimates the two heading errors from the
// filter's own estimates and removes them from each odometry increment before the motion model sees it.
//
// Model: over an interval of path length s (metres) and odometry turn T (radians), the true heading change
// is T + k s + t T: k is the drift per metre, t the turn scale error. Each pair of trusted estimates gives
// one residual r = (heading change of the estimates) - T, and (k, t) is the ridge-regularized weighted least
// squares fit of r over all pairs (a Gaussian prior around zero; older pairs fade with forget_metres of
// path). The residual is taken against the raw odometry, so intervals the scans did not constrain (the
// estimate then follows the corrected odometry) only restate the current fit; they do not bias it.
//
// Pure: no I/O, no clock; the Localizer feeds it every odometry increment and every estimate.
#pragma once

#include <Eigen/Core>

#include "core/common/result.hpp"
#include "core/geometry/types.hpp"

namespace lineloc {

struct OdometryCalibrationOptions {
  bool enabled = true;                 // learnt online from trusted estimates; see BENCHMARKS.md, session 20
  double prior_drift_deg_per_m = 0.5;  // sigma of the prior on k
  double prior_turn_scale = 0.03;      // sigma of the prior on t (3% track-width error)
  double max_drift_deg_per_m = 1.5;    // the applied k is clamped to +- this
  double max_turn_scale = 0.1;         // the applied t is clamped to +- this
  double residual_noise_deg = 0.5;     // added in quadrature to the two estimates' heading sigmas
  double gate_deg = 10.0;         // a residual this far from the fit is a jump (a flip, a kidnap): dropped
  double min_path_m = 1.0;        // intervals shorter than this (in path and in turn) wait for more motion
  double forget_metres = 1000.0;  // e-folding path length of the fit's memory
};

Status validate(const OdometryCalibrationOptions& options);

class OdometryCalibration {
 public:
  explicit OdometryCalibration(const OdometryCalibrationOptions& options = {});

  // The increment with the current fit's heading error removed. The drift accrues along the step, so the
  // translation turns by half the correction. Also counts the raw increment into the open interval.
  Pose2 correct(const Pose2& raw_delta);
  // The filter's estimate after a correction, with its heading sigma (radians). Only a `trusted` estimate
  // (trusted_for_calibration) anchors or closes an interval; an untrusted one leaves the interval open.
  // An estimate that jumped (a recovery injection, a restart) must be passed with `jumped` so the open
  // interval is dropped.
  void observe(const Pose2& estimate, double sigma_theta, bool trusted, bool jumped);
  // Forget the open interval (the robot was moved, the filter restarted); the fit itself is kept: it is
  // a property of the robot, not of where it is.
  void drop_interval();

  double drift_per_metre() const { return applied_.x(); }  // radians per metre
  double turn_scale() const { return applied_.y(); }
  int pairs() const { return pairs_; }

 private:
  void solve();

  OdometryCalibrationOptions options_;
  Eigen::Matrix2d normal_ = Eigen::Matrix2d::Zero();  // weighted sum of [s T]^T [s T]
  Eigen::Vector2d rhs_ = Eigen::Vector2d::Zero();     // weighted sum of [s T]^T r
  Eigen::Vector2d applied_ = Eigen::Vector2d::Zero();
  bool anchored_ = false;
  double anchor_theta_ = 0;
  double anchor_variance_ = 0;
  double open_path_ = 0;  // raw odometry path and turn since the anchor
  double open_turn_ = 0;
  int pairs_ = 0;
};

}  // namespace lineloc
