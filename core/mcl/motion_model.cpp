#include "core/mcl/motion_model.hpp"

#include <cmath>

namespace lineloc {

Status validate(const MotionNoise& n) {
  if (!(n.x_per_metre >= 0 && n.y_per_metre >= 0 && n.theta_deg_per_metre >= 0 &&
        n.theta_deg_per_degree >= 0 && n.min_xy >= 0 && n.min_theta_deg >= 0)) {
    return Error{"motion noise: every sigma must be >= 0"};
  }
  return ok_status();
}

MotionSigmas motion_sigmas(const Pose2& delta, const MotionNoise& n) {
  const double root_dist = std::sqrt(std::hypot(delta.x, delta.y));
  const double turn_deg = std::abs(rad2deg(delta.theta));
  return {n.min_xy + n.x_per_metre * root_dist, n.min_xy + n.y_per_metre * root_dist,
          deg2rad(n.min_theta_deg + n.theta_deg_per_metre * root_dist + n.theta_deg_per_degree * turn_deg)};
}

void apply_motion(ParticleSet& particles, const Pose2& delta, const MotionNoise& n, std::mt19937_64& rng) {
  const MotionSigmas s = motion_sigmas(delta, n);
  std::normal_distribution<double> g(0.0, 1.0);
  for (Pose2& p : particles.poses) {
    const Pose2 noisy{delta.x + s.x * g(rng), delta.y + s.y * g(rng), delta.theta + s.theta * g(rng)};
    p = p.compose(noisy);
  }
}

}  // namespace lineloc
