// Online calibration of the wheel odometry's distance scale. Tyres are never the radius the odometry
// assumes (pressure, wear, load): a common scale error of a percent or two makes every metre driven a
// percent or two too long or too short (UMBmark's scale error, which the heading calibration of
// odometry_calibration.hpp does not see). Along a street whose walls all run with it, nothing in the scans
// fixes the position along the street, and the estimate follows the odometry: 1.5% is 0.45 m after 30 m.
// This estimates the scale from the filter's own trusted estimates and removes it from each increment.
//
// Model: between two trusted estimates the odometry's chord c (its displacement over the interval, in the
// frame of the first estimate) becomes (1 + s) c in truth. Each pair gives one residual r, the estimates'
// displacement along the chord's direction minus |c|, with r = s |c| + noise, the noise being the two
// estimates' position variances along that direction plus residual_noise. s is the ridge-regularized
// weighted least squares fit over all pairs (older pairs fade with forget_metres of path). Like the heading
// fit, the residual is taken against the odometry without this correction, so an interval the scans did
// not constrain (the estimate then follows the corrected odometry) only restates the current fit.
//
// Pure: no I/O, no clock; the Localizer feeds it every odometry increment and every estimate.
#pragma once

#include <Eigen/Core>

#include "core/common/result.hpp"
#include "core/geometry/types.hpp"

namespace lineloc {

struct OdometryScaleOptions {
  bool enabled = true;              // on by default since session 29 (BENCHMARKS.md)
  double prior_sigma = 0.02;        // sigma of the prior on s (tyre radius errors are a percent or two)
  double max_scale = 0.05;          // the applied s is clamped to +- this
  double max_position_sigma = 0.5;  // metres: a trusted estimate less sure than this along the chord
                                    // anchors the next interval but does not close one
  double residual_noise = 0.1;      // metres, added in quadrature to the estimates' sigmas
  double gate = 1.0;                // metres: a residual this far from the fit is a jump, dropped
  double min_path_m = 2.0;          // chords shorter than this wait for more motion
  double forget_metres = 1000.0;    // e-folding path length of the fit's memory
};

Status validate(const OdometryScaleOptions& options);

class OdometryScaleCalibration {
 public:
  explicit OdometryScaleCalibration(const OdometryScaleOptions& options = {});

  // The increment with the current scale removed (translation times 1 + s). Also composes the increment
  // as given into the open interval's chord.
  Pose2 correct(const Pose2& delta);
  // The filter's estimate after a correction, with its position covariance; `trusted` and `jumped` as
  // for OdometryCalibration::observe.
  void observe(const Pose2& estimate, const Eigen::Matrix2d& position_cov, bool trusted, bool jumped);
  // Forget the open interval (the robot was moved, the filter restarted); the fit is kept.
  void drop_interval();

  double scale() const { return applied_; }  // s: true distance = (1 + s) x odometry distance
  int pairs() const { return pairs_; }

 private:
  OdometryScaleOptions options_;
  double normal_ = 0;  // weighted sum of |c|^2
  double rhs_ = 0;     // weighted sum of |c| r
  double applied_ = 0;
  bool anchored_ = false;
  Pose2 anchor_;
  Eigen::Matrix2d anchor_cov_ = Eigen::Matrix2d::Zero();
  Pose2 chord_;  // the odometry since the anchor, in the anchor's frame
  double open_path_ = 0;
  int pairs_ = 0;
};

}  // namespace lineloc
