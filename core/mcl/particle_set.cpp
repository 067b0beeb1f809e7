#include "core/mcl/particle_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lineloc {

double normalized_weights(const std::vector<double>& log_weights, std::vector<double>& out) {
  out.resize(log_weights.size());
  if (log_weights.empty()) return -std::numeric_limits<double>::infinity();
  const double m = *std::max_element(log_weights.begin(), log_weights.end());
  double sum = 0;
  for (size_t i = 0; i < log_weights.size(); ++i) {
    out[i] = std::exp(log_weights[i] - m);
    sum += out[i];
  }
  for (double& w : out) w /= sum;
  return m + std::log(sum);
}

double effective_sample_size(const std::vector<double>& weights) {
  double s2 = 0;
  for (double w : weights) s2 += w * w;
  return s2 > 0 ? 1.0 / s2 : 0.0;
}

}  // namespace lineloc
