#include "core/protocol/particle_samples.hpp"

#include <random>
#include <vector>

#include "core/mcl/resampling.hpp"

namespace lineloc::protocol {
namespace {

// Appends the chosen samples of (x, y, theta) with normalized `weights` to `out`.
template <typename PoseAt>
void select_into(const std::vector<double>& weights, int max_samples, uint64_t seed, PoseAt pose_at,
                 ParticlesMessage& out) {
  const int n = static_cast<int>(weights.size());
  if (max_samples <= 0 || n == 0) return;
  auto push = [&out, &pose_at](int i, double w) {
    const Pose2 p = pose_at(i);
    out.x.push_back(p.x);
    out.y.push_back(p.y);
    out.theta.push_back(p.theta);
    out.w.push_back(w);
  };
  if (n <= max_samples) {
    for (int i = 0; i < n; ++i) push(i, weights[static_cast<std::size_t>(i)]);
    return;
  }
  std::mt19937_64 rng(seed);
  const std::vector<int> draws = low_variance_indices(weights, max_samples, rng);  // ascending
  const double share = 1.0 / static_cast<double>(max_samples);
  for (std::size_t k = 0; k < draws.size();) {
    std::size_t end = k;
    while (end < draws.size() && draws[end] == draws[k]) ++end;
    push(draws[k], share * static_cast<double>(end - k));
    k = end;
  }
}

}  // namespace

ParticlesMessage sample_particles(const ParticleSet& set, int max_samples, uint64_t seed) {
  ParticlesMessage m;
  m.total = set.size();
  if (max_samples <= 0 || set.poses.empty()) return m;
  std::vector<double> weights;
  normalized_weights(set.log_weights, weights);
  select_into(
      weights, max_samples, seed, [&set](int i) { return set.poses[static_cast<std::size_t>(i)]; }, m);
  return m;
}

ParticlesMessage thin_particles(const ParticlesMessage& message, int max_samples, uint64_t seed) {
  ParticlesMessage m;
  m.t = message.t;
  m.t_mono = message.t_mono;
  m.scan = message.scan;
  m.total = message.total;
  double sum = 0;
  for (const double w : message.w) sum += w;
  std::vector<double> weights(message.w.size());
  for (std::size_t i = 0; i < weights.size(); ++i) {
    weights[i] = sum > 0 ? message.w[i] / sum : 1.0 / static_cast<double>(weights.size());
  }
  select_into(
      weights, max_samples, seed,
      [&message](int i) {
        const auto k = static_cast<std::size_t>(i);
        return Pose2{message.x[k], message.y[k], message.theta[k]};
      },
      m);
  return m;
}

}  // namespace lineloc::protocol
