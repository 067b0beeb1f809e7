// The motion model's density since the last correction, for the annealing moves. A resample-move step
// (Gilks and Berzuini 2001) must leave the target invariant, and the target of a scan's update is the
// motion prior times the tempered likelihood, not the likelihood alone: a move that ignores the prior is a
// random walk wherever the scan says nothing (along a lone straight wall, the cloud spread by a metre per
// stage and its mean slid a metre off the truth). Each particle keeps the pose it had at the last
// correction (its anchor); the odometry since then and the noise the motion model added are the same for
// all, so the prior of a pose is a Gaussian around anchor ∘ delta, its covariance propagated through every
// composed increment (linearized, as in an EKF's prediction).
#pragma once

#include <Eigen/Core>

#include "core/geometry/types.hpp"
#include "core/mcl/motion_model.hpp"

namespace lineloc {

class MotionPrior {
 public:
  MotionPrior();
  void reset();  // at a correction: the particles' poses become the anchors
  // One odometry increment, as apply_motion applied it to every particle.
  void add(const Pose2& delta, const MotionNoise& noise);
  const Pose2& delta() const { return delta_; }               // composed increments, in the anchor's frame
  const Eigen::Matrix3d& covariance() const { return cov_; }  // over x, y (anchor frame) and theta
  // Log density, up to a constant, of `pose` given the particle's `anchor`.
  double log_density(const Pose2& anchor, const Pose2& pose) const;
  // Largest position sigma and the heading sigma: moves are proposed no wider than the prior.
  double position_sigma() const;
  double heading_sigma() const;

 private:
  void update_information();  // after every change of cov_

  Pose2 delta_;
  Eigen::Matrix3d cov_;
  Eigen::Matrix3d information_;  // the inverse of cov_ with a small floor: log_density's hot loop reads it
};

}  // namespace lineloc
