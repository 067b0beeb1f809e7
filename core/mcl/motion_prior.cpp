#include "core/mcl/motion_prior.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace lineloc {

namespace {
// With no motion since the anchor the prior is a point; this keeps it invertible and lets a standing
// robot's particles move a little (the sim's and the daemon's corrections always follow some motion).
constexpr double kPriorFloorXy = 1e-3;     // metres
constexpr double kPriorFloorTheta = 1e-4;  // radians
}  // namespace

MotionPrior::MotionPrior() { reset(); }

void MotionPrior::reset() {
  delta_ = Pose2{};
  cov_.setZero();
  update_information();
}

void MotionPrior::update_information() {
  Eigen::Matrix3d c = cov_;
  c(0, 0) += kPriorFloorXy * kPriorFloorXy;
  c(1, 1) += kPriorFloorXy * kPriorFloorXy;
  c(2, 2) += kPriorFloorTheta * kPriorFloorTheta;
  information_ = c.inverse();
}

void MotionPrior::add(const Pose2& step, const MotionNoise& noise) {
  // delta' = delta ∘ (step + e), e ~ N(0, diag(s^2)) in the step's frame (apply_motion's model).
  const double c = std::cos(delta_.theta), s = std::sin(delta_.theta);
  Eigen::Matrix3d ja = Eigen::Matrix3d::Identity();
  ja(0, 2) = -s * step.x - c * step.y;
  ja(1, 2) = c * step.x - s * step.y;
  Eigen::Matrix3d jb = Eigen::Matrix3d::Identity();
  jb(0, 0) = c;
  jb(0, 1) = -s;
  jb(1, 0) = s;
  jb(1, 1) = c;
  const MotionSigmas sig = motion_sigmas(step, noise);
  const Eigen::Vector3d q(sig.x * sig.x, sig.y * sig.y, sig.theta * sig.theta);
  cov_ = ja * cov_ * ja.transpose() + jb * q.asDiagonal() * jb.transpose();
  delta_ = delta_.compose(step);
  update_information();
}

double MotionPrior::log_density(const Pose2& anchor, const Pose2& pose) const {
  const Pose2 mean = anchor.compose(delta_);
  const double c = std::cos(anchor.theta), s = std::sin(anchor.theta);
  const double dx = pose.x - mean.x, dy = pose.y - mean.y;
  const Eigen::Vector3d e(c * dx + s * dy, -s * dx + c * dy, wrap_angle(pose.theta - mean.theta));
  return -0.5 * e.dot(information_ * e);
}

double MotionPrior::position_sigma() const {
  const Eigen::Matrix2d p = cov_.topLeftCorner<2, 2>();
  return std::sqrt(std::max(kPriorFloorXy * kPriorFloorXy, p.eigenvalues().real().maxCoeff()));
}

double MotionPrior::heading_sigma() const {
  return std::sqrt(std::max(kPriorFloorTheta * kPriorFloorTheta, cov_(2, 2)));
}

}  // namespace lineloc
