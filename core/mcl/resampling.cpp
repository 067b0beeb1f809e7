#include "core/mcl/resampling.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace lineloc {

std::vector<int> low_variance_indices(const std::vector<double>& weights, int count, std::mt19937_64& rng) {
  std::vector<int> idx;
  idx.reserve(count);
  if (weights.empty() || count <= 0) return idx;
  std::uniform_real_distribution<double> u(0.0, 1.0 / count);
  const double r = u(rng);
  double c = weights[0];
  int i = 0;
  const int n = static_cast<int>(weights.size());
  for (int m = 0; m < count; ++m) {
    const double target = r + static_cast<double>(m) / count;
    while (target > c && i < n - 1) c += weights[++i];
    idx.push_back(i);
  }
  return idx;
}

int kld_particle_count(int k, const KldOptions& o) {
  if (k <= 1) return o.min_particles;
  const double a = 2.0 / (9.0 * (k - 1));
  const double b = 1.0 - a + std::sqrt(a) * o.z_quantile;
  const double n = (k - 1) / (2.0 * o.epsilon) * b * b * b;
  return std::clamp(static_cast<int>(std::ceil(n)), o.min_particles, o.max_particles);
}

int occupied_bins(const ParticleSet& particles, const std::vector<int>& indices, const KldOptions& o) {
  std::unordered_set<uint64_t> bins;
  bins.reserve(indices.size());
  const double inv_xy = 1.0 / o.bin_xy, inv_t = 1.0 / deg2rad(o.bin_theta_deg);
  for (int i : indices) {
    const Pose2& p = particles.poses[i];
    const auto bx = static_cast<uint64_t>(static_cast<int64_t>(std::floor(p.x * inv_xy)) & 0x1FFFFF);
    const auto by = static_cast<uint64_t>(static_cast<int64_t>(std::floor(p.y * inv_xy)) & 0x1FFFFF);
    const auto bt =
        static_cast<uint64_t>(static_cast<int64_t>(std::floor((p.theta + M_PI) * inv_t)) & 0x3FFFFF);
    bins.insert((bx << 43) | (by << 22) | bt);
  }
  return static_cast<int>(bins.size());
}

}  // namespace lineloc
