// sample_particles / thin_particles: at most N samples, weights summing to 1, and each region of the
// posterior keeping its weight mass.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/protocol/particle_samples.hpp"

namespace lineloc::protocol {
namespace {

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

// 10000 particles: 3000 near (0, 0), 7000 near (10, 0), all of equal weight except the first cluster's,
// which is given log-weights so that it holds `mass_a` of the total.
ParticleSet two_clusters(double mass_a) {
  ParticleSet set;
  const double per_a = mass_a / 3000, per_b = (1 - mass_a) / 7000;
  for (int i = 0; i < 3000; ++i) set.push_back({0.001 * i, 0, 0.1}, std::log(per_a) + 50);
  for (int i = 0; i < 7000; ++i) set.push_back({10 + 0.001 * i, 0, -0.1}, std::log(per_b) + 50);
  return set;
}

double mass_below(const ParticlesMessage& m, double x) {
  double mass = 0;
  for (std::size_t i = 0; i < m.x.size(); ++i) {
    if (m.x[i] < x) mass += m.w[i];
  }
  return mass;
}

TEST(SampleParticles, AtMostNAndWeightsSumToOne) {
  const ParticleSet set = two_clusters(0.5);
  const ParticlesMessage m = sample_particles(set, 200);
  EXPECT_EQ(m.total, 10000);
  EXPECT_LE(m.x.size(), 200u);
  EXPECT_GT(m.x.size(), 100u);
  EXPECT_EQ(m.y.size(), m.x.size());
  EXPECT_EQ(m.theta.size(), m.x.size());
  EXPECT_EQ(m.w.size(), m.x.size());
  EXPECT_NEAR(sum(m.w), 1.0, 1e-12);
}

TEST(SampleParticles, KeepsWeightMassPerRegion) {
  // 3000 particles with 80 % of the mass against 7000 with 20 %: a plain stride over the particles would
  // give the first cluster 30 %.
  const ParticlesMessage m = sample_particles(two_clusters(0.8), 100);
  EXPECT_NEAR(mass_below(m, 5), 0.8, 0.011);
  for (std::size_t i = 0; i < m.x.size(); ++i) EXPECT_DOUBLE_EQ(m.theta[i], m.x[i] < 5 ? 0.1 : -0.1);
}

TEST(SampleParticles, ADominantParticleBecomesOneHeavySample) {
  ParticleSet set;
  for (int i = 0; i < 1000; ++i) set.push_back({static_cast<double>(i), 0, 0}, i == 500 ? 0 : -1e3);
  const ParticlesMessage m = sample_particles(set, 50);
  ASSERT_EQ(m.x.size(), 1u);
  EXPECT_DOUBLE_EQ(m.x[0], 500);
  EXPECT_DOUBLE_EQ(m.w[0], 1.0);
}

TEST(SampleParticles, SmallSetsAreSentWhole) {
  ParticleSet set;
  set.push_back({1, 2, 0.5}, std::log(1.0));
  set.push_back({3, 4, -0.5}, std::log(3.0));
  const ParticlesMessage m = sample_particles(set, 10);
  ASSERT_EQ(m.x.size(), 2u);
  EXPECT_DOUBLE_EQ(m.w[0], 0.25);
  EXPECT_DOUBLE_EQ(m.w[1], 0.75);
  EXPECT_DOUBLE_EQ(m.y[1], 4);
  EXPECT_DOUBLE_EQ(m.theta[1], -0.5);
}

TEST(SampleParticles, NothingAskedOrNothingThere) {
  EXPECT_TRUE(sample_particles(two_clusters(0.5), 0).x.empty());
  EXPECT_EQ(sample_particles(two_clusters(0.5), 0).total, 10000);
  const ParticlesMessage empty = sample_particles(ParticleSet{}, 100);
  EXPECT_EQ(empty.total, 0);
  EXPECT_TRUE(empty.w.empty());
}

TEST(ThinParticles, FewerSamplesSameMassAndFields) {
  ParticlesMessage full = sample_particles(two_clusters(0.8), 2000);
  full.t = 5;
  full.scan = 9;
  const ParticlesMessage thin = thin_particles(full, 50);
  EXPECT_LE(thin.x.size(), 50u);
  EXPECT_EQ(thin.total, 10000);
  EXPECT_EQ(thin.scan, 9u);
  EXPECT_DOUBLE_EQ(thin.t, 5);
  EXPECT_NEAR(sum(thin.w), 1.0, 1e-12);
  EXPECT_NEAR(mass_below(thin, 5), 0.8, 0.021);
  EXPECT_EQ(thin_particles(full, 5000).x.size(), full.x.size());
}

}  // namespace
}  // namespace lineloc::protocol
