#include "core/mcl/resampling.hpp"

#include <gtest/gtest.h>

#include <map>

namespace lineloc {
namespace {

TEST(LowVarianceResampling, DrawsInProportionToWeight) {
  std::mt19937_64 rng(3);
  const std::vector<double> w{0.1, 0.6, 0.0, 0.3};
  const std::vector<int> idx = low_variance_indices(w, 1000, rng);
  std::map<int, int> count;
  for (int i : idx) ++count[i];
  // Systematic resampling is within one draw of the expected count.
  EXPECT_NEAR(count[0], 100, 1);
  EXPECT_NEAR(count[1], 600, 1);
  EXPECT_EQ(count[2], 0);
  EXPECT_NEAR(count[3], 300, 1);
}

TEST(Kld, MoreBinsNeedMoreParticlesWithinBounds) {
  KldOptions o;
  EXPECT_EQ(kld_particle_count(1, o), o.min_particles);
  const int a = kld_particle_count(50, o), b = kld_particle_count(500, o);
  EXPECT_LT(a, b);
  EXPECT_EQ(kld_particle_count(1000000, o), o.max_particles);
}

TEST(Kld, CountsOccupiedBins) {
  ParticleSet ps;
  ps.push_back({0.1, 0.1, 0.0});
  ps.push_back({0.2, 0.2, 0.01});  // same bin
  ps.push_back({5.0, 0.1, 0.0});   // other bin
  EXPECT_EQ(occupied_bins(ps, {0, 1, 2}, KldOptions{}), 2);
}

TEST(Weights, NormalizeAndEss) {
  std::vector<double> w;
  normalized_weights({-1000.0, -1000.0}, w);  // huge negative log-weights must not underflow
  EXPECT_NEAR(w[0], 0.5, 1e-12);
  EXPECT_NEAR(effective_sample_size(w), 2.0, 1e-12);
  normalized_weights({0.0, -800.0}, w);
  EXPECT_NEAR(effective_sample_size(w), 1.0, 1e-9);
}

}  // namespace
}  // namespace lineloc
