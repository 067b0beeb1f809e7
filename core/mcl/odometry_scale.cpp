#include "core/mcl/odometry_scale.hpp"

#include <algorithm>
#include <cmath>

namespace lineloc {

Status validate(const OdometryScaleOptions& o) {
  const auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  if (!positive(o.prior_sigma)) return Error{"odometry_scale.prior_sigma must be positive"};
  if (!(o.max_scale >= 0 && o.max_scale <= 0.5)) return Error{"odometry_scale.max_scale must be in [0, 0.5]"};
  if (!positive(o.max_position_sigma)) return Error{"odometry_scale.max_position_sigma must be positive"};
  if (!positive(o.residual_noise)) return Error{"odometry_scale.residual_noise must be positive"};
  if (!positive(o.gate)) return Error{"odometry_scale.gate must be positive"};
  if (!(o.min_path_m >= 0 && std::isfinite(o.min_path_m))) {
    return Error{"odometry_scale.min_path_m must be >= 0"};
  }
  if (!positive(o.forget_metres)) return Error{"odometry_scale.forget_metres must be positive"};
  return ok_status();
}

OdometryScaleCalibration::OdometryScaleCalibration(const OdometryScaleOptions& options) : options_(options) {}

Pose2 OdometryScaleCalibration::correct(const Pose2& delta) {
  chord_ = chord_.compose(delta);
  open_path_ += std::hypot(delta.x, delta.y);
  if (!options_.enabled) return delta;
  return {(1.0 + applied_) * delta.x, (1.0 + applied_) * delta.y, delta.theta};
}

void OdometryScaleCalibration::drop_interval() {
  anchored_ = false;
  chord_ = Pose2{};
  open_path_ = 0;
}

void OdometryScaleCalibration::observe(const Pose2& estimate, const Eigen::Matrix2d& position_cov,
                                       bool trusted, bool jumped) {
  if (jumped) {
    drop_interval();
    return;
  }
  // The interval stays open until a trusted estimate closes it.
  if (!trusted || !position_cov.allFinite()) return;
  auto restart = [&] {
    anchored_ = true;
    anchor_ = estimate;
    anchor_cov_ = position_cov;
    chord_ = Pose2{};
    open_path_ = 0;
  };
  if (!anchored_) {
    restart();
    return;
  }
  const double length = std::hypot(chord_.x, chord_.y);
  if (length < options_.min_path_m) return;
  // The chord's direction in the world, as the anchor's heading puts it.
  const Vec2 along = Eigen::Rotation2Dd(anchor_.theta) * Vec2(chord_.x / length, chord_.y / length);
  const double variance_a = along.dot(anchor_cov_ * along), variance_b = along.dot(position_cov * along);
  const double most = options_.max_position_sigma * options_.max_position_sigma;
  if (variance_a <= most && variance_b <= most) {
    const double residual = along.dot(estimate.translation() - anchor_.translation()) - length;
    if (std::abs(residual - applied_ * length) <= options_.gate) {
      const double fade = std::exp(-open_path_ / options_.forget_metres);
      const double noise = options_.residual_noise;
      const double w = 1.0 / (variance_a + variance_b + noise * noise);
      normal_ = fade * normal_ + w * length * length;
      rhs_ = fade * rhs_ + w * length * residual;
      ++pairs_;
      const double prior = 1.0 / (options_.prior_sigma * options_.prior_sigma);
      applied_ = std::clamp(rhs_ / (normal_ + prior), -options_.max_scale, options_.max_scale);
    }
  }
  restart();
}

}  // namespace lineloc
