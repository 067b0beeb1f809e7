// Resampling: low-variance (systematic) selection and the KLD bound on how many particles a posterior
// needs (Fox 2003), so that a focused posterior runs on few particles and a spread one on many.
#pragma once

#include <random>
#include <vector>

#include "core/mcl/particle_set.hpp"

namespace lineloc {

// Indices of `count` draws from normalized `weights` with one random offset (low variance resampling).
std::vector<int> low_variance_indices(const std::vector<double>& weights, int count, std::mt19937_64& rng);

struct KldOptions {
  double epsilon = 0.05;      // bound on the KL divergence between sample-based and true posterior
  double z_quantile = 2.326;  // upper (1 - delta) quantile of N(0,1); 2.326 = 99%
  double bin_xy = 0.5;        // metres
  double bin_theta_deg = 10.0;
  int min_particles = 500;
  int max_particles = 50000;
};

// Number of particles the KLD bound asks for, given the number of occupied histogram bins.
int kld_particle_count(int occupied_bins, const KldOptions& options);

// Occupied (x, y, theta) bins of the resampled set drawn by `indices`, counted with a hash set.
int occupied_bins(const ParticleSet& particles, const std::vector<int>& indices, const KldOptions& options);

}  // namespace lineloc
