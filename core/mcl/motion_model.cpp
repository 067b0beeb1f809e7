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

void apply_motion(ParticleSet& particles, const Pose2& delta, const MotionNoise& n, std::mt19937_64& rng) {
  const double root_dist = std::sqrt(std::hypot(delta.x, delta.y));
  const double turn_deg = std::abs(rad2deg(delta.theta));
  const double sx = n.min_xy + n.x_per_metre * root_dist;
  const double sy = n.min_xy + n.y_per_metre * root_dist;
  const double st =
      deg2rad(n.min_theta_deg + n.theta_deg_per_metre * root_dist + n.theta_deg_per_degree * turn_deg);
  std::normal_distribution<double> g(0.0, 1.0);
  for (Pose2& p : particles.poses) {
    const Pose2 noisy{delta.x + sx * g(rng), delta.y + sy * g(rng), delta.theta + st * g(rng)};
    p = p.compose(noisy);
  }
}

}  // namespace lineloc
