// Odometry motion model (paper): the odometry increment, applied in each particle's own frame, plus
// independent Gaussian noise of sigma 0.05 m, 0.05 m, 1.0 deg per metre travelled. "Independent per metre"
// is read as a random walk: each metre adds that sigma in quadrature, so d metres give sigma * sqrt(d).
// That reading is the one that does not depend on how finely the motion is split (one 5 m step and fifty
// 10 cm steps spread the particles alike; a sigma linear in d would not). Beyond the paper: a term
// proportional to the angle turned (a track-width error scales every turn alike, so it does not average
// out) and a small floor per update.
#pragma once

#include <random>

#include "core/common/result.hpp"
#include "core/mcl/particle_set.hpp"

namespace lineloc {

struct MotionNoise {
  double x_per_metre = 0.05;         // metres of sigma along the robot's x per sqrt(metre) travelled
  double y_per_metre = 0.05;         // metres of sigma along y per sqrt(metre) travelled
  double theta_deg_per_metre = 1.0;  // degrees of sigma per sqrt(metre) travelled
  // Degrees of sigma per degree turned: a track-width error of a percent or two (the heading calibration
  // learns the systematic part). 0.05 until session 30; 0.02 lost nothing measured, and its kidnap gain
  // at filter seed 1 is within the filter's own variation (BENCHMARKS.md, session 30).
  double theta_deg_per_degree = 0.02;
  double min_xy = 0.02;        // metres, any motion
  double min_theta_deg = 0.2;  // degrees, any motion
};

Status validate(const MotionNoise& noise);

// The sigmas apply_motion samples one odometry increment's noise with (in the robot's frame at its start).
struct MotionSigmas {
  double x = 0, y = 0, theta = 0;  // metres, metres, radians
};
MotionSigmas motion_sigmas(const Pose2& delta, const MotionNoise& noise);

// Moves every particle by `delta` (the odometry increment in the robot frame) with sampled noise.
void apply_motion(ParticleSet& particles, const Pose2& delta, const MotionNoise& noise, std::mt19937_64& rng);

}  // namespace lineloc
