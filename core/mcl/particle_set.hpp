// Particles as parallel arrays: poses (what the sensor model scores) and log-weights (what resampling reads).
#pragma once

#include <vector>

#include "core/geometry/types.hpp"

namespace lineloc {

struct ParticleSet {
  std::vector<Pose2> poses;
  std::vector<double> log_weights;  // unnormalized

  int size() const { return static_cast<int>(poses.size()); }
  void clear() {
    poses.clear();
    log_weights.clear();
  }
  void push_back(const Pose2& p, double log_weight = 0) {
    poses.push_back(p);
    log_weights.push_back(log_weight);
  }
};

// Normalized weights exp(lw - max) / sum, into `out` (resized). Returns the log of the normalizer, so that
// log(sum_i exp(lw_i)) = returned value.
double normalized_weights(const std::vector<double>& log_weights, std::vector<double>& out);

// Kish's effective sample size of normalized weights: 1 / sum w_i^2.
double effective_sample_size(const std::vector<double>& weights);

}  // namespace lineloc
