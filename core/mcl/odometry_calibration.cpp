#include "core/mcl/odometry_calibration.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace lineloc {

Status validate(const OdometryCalibrationOptions& o) {
  const auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  if (!positive(o.prior_drift_deg_per_m) || !positive(o.prior_turn_scale)) {
    return Error{"odometry_calibration.prior_drift_deg_per_m and prior_turn_scale must be positive"};
  }
  if (!(o.max_drift_deg_per_m >= 0 && o.max_drift_deg_per_m <= 10)) {
    return Error{"odometry_calibration.max_drift_deg_per_m must be in [0, 10]"};
  }
  if (!(o.max_turn_scale >= 0 && o.max_turn_scale <= 0.5)) {
    return Error{"odometry_calibration.max_turn_scale must be in [0, 0.5]"};
  }
  if (!positive(o.residual_noise_deg))
    return Error{"odometry_calibration.residual_noise_deg must be positive"};
  if (!positive(o.gate_deg)) return Error{"odometry_calibration.gate_deg must be positive"};
  if (!(o.min_path_m >= 0 && std::isfinite(o.min_path_m))) {
    return Error{"odometry_calibration.min_path_m must be >= 0"};
  }
  if (!positive(o.forget_metres)) return Error{"odometry_calibration.forget_metres must be positive"};
  return ok_status();
}

OdometryCalibration::OdometryCalibration(const OdometryCalibrationOptions& options) : options_(options) {}

Pose2 OdometryCalibration::correct(const Pose2& raw) {
  const double path = std::hypot(raw.x, raw.y);
  open_path_ += path;
  open_turn_ += raw.theta;
  if (!options_.enabled) return raw;
  const double dtheta = applied_.x() * path + applied_.y() * raw.theta;
  const double c = std::cos(0.5 * dtheta), s = std::sin(0.5 * dtheta);
  return {c * raw.x - s * raw.y, s * raw.x + c * raw.y, wrap_angle(raw.theta + dtheta)};
}

void OdometryCalibration::drop_interval() {
  anchored_ = false;
  open_path_ = open_turn_ = 0;
}

void OdometryCalibration::observe(const Pose2& estimate, double sigma_theta, bool trusted, bool jumped) {
  if (jumped) {
    drop_interval();
    return;
  }
  // The interval stays open until a trusted estimate closes it.
  if (!trusted || !std::isfinite(sigma_theta)) return;
  const double variance = sigma_theta * sigma_theta;
  if (!anchored_) {
    anchored_ = true;
    anchor_theta_ = estimate.theta;
    anchor_variance_ = variance;
    open_path_ = open_turn_ = 0;
    return;
  }
  if (open_path_ < options_.min_path_m && std::abs(open_turn_) < deg2rad(options_.min_path_m)) return;
  const Eigen::Vector2d x(open_path_, open_turn_);
  // Turns are unwrapped (open_turn_ may exceed pi); the estimates' heading change is wrapped near it.
  const double residual = wrap_angle(estimate.theta - anchor_theta_ - open_turn_);
  const double predicted = applied_.dot(x);
  const double noise = deg2rad(options_.residual_noise_deg);
  if (std::abs(residual - predicted) <= deg2rad(options_.gate_deg)) {
    const double fade = std::exp(-open_path_ / options_.forget_metres);
    const double w = 1.0 / (anchor_variance_ + variance + noise * noise);
    normal_ = fade * normal_ + w * x * x.transpose();
    rhs_ = fade * rhs_ + w * residual * x;
    ++pairs_;
    solve();
  }
  anchor_theta_ = estimate.theta;
  anchor_variance_ = variance;
  open_path_ = open_turn_ = 0;
}

void OdometryCalibration::solve() {
  Eigen::Matrix2d a = normal_;
  const double pk = deg2rad(options_.prior_drift_deg_per_m);
  a(0, 0) += 1.0 / (pk * pk);
  a(1, 1) += 1.0 / (options_.prior_turn_scale * options_.prior_turn_scale);
  const Eigen::Vector2d fit = a.ldlt().solve(rhs_);
  const double max_k = deg2rad(options_.max_drift_deg_per_m);
  applied_ = {std::clamp(fit.x(), -max_k, max_k),
              std::clamp(fit.y(), -options_.max_turn_scale, options_.max_turn_scale)};
}

}  // namespace lineloc
