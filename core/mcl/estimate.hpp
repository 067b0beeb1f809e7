// What the filter reports: the weighted mean of the dominant mode (circular mean for theta), its 3x3
// covariance, a converged flag, and the top hypotheses when the posterior has several modes.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/types.hpp"
#include "core/mcl/particle_set.hpp"

namespace lineloc {

struct Hypothesis {
  Pose2 pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // over x, y, theta
  double weight = 0;                                     // share of the posterior, [0,1]
  int particles = 0;
};

struct EstimateOptions {
  double cluster_cell = 1.0;  // metres: particles in touching cells of this size form one mode
  int max_hypotheses = 5;
  double converged_weight = 0.8;           // the dominant mode holds at least this share...
  double converged_sigma_xy = 0.75;        // ...with a position sigma (largest axis) below this, metres...
  double converged_sigma_theta_deg = 5.0;  // ...and a heading sigma below this
};

struct Estimate {
  Pose2 pose;  // the dominant mode's mean
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  bool converged = false;
  std::vector<Hypothesis> hypotheses;  // best first; hypotheses[0] is `pose`
  int particles = 0;
  double neff = 0;
};

// Mean and covariance of the particles selected by `members` under normalized `weights`.
Hypothesis summarize(const ParticleSet& particles, const std::vector<double>& weights,
                     const std::vector<int>& members);

// The posterior's modes: connected components of the occupied `cell`-sized grid cells (8-neighbourhood,
// union-find over cells), each a list of particle indices.
std::vector<std::vector<int>> cluster_by_cells(const ParticleSet& particles, double cell);

Estimate estimate_posterior(const ParticleSet& particles, const EstimateOptions& options);

// When an estimate is sure enough that the odometry calibrations (heading and scale) learn from it: its
// dominant mode holds at least min_mode_weight of the posterior and its heading sigma is at most
// max_sigma_theta_deg. Stricter than `converged`: a heading a few degrees wrong would teach a drift.
struct CalibrationTrustOptions {
  double max_sigma_theta_deg = 3.0;
  double min_mode_weight = 0.8;
};

bool trusted_for_calibration(const Estimate& estimate, const CalibrationTrustOptions& options);

}  // namespace lineloc
