#include "core/mcl/mode_floor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/mcl/resampling.hpp"

namespace lineloc {
namespace {

// Two places 100 m apart: `major` particles near the origin and `minor` near (100, 0), the minor ones
// together holding `minor_share` of the weight.
struct TwoModes {
  ParticleSet particles;
  std::vector<double> weights;
};
TwoModes two_modes(int major, int minor, double minor_share) {
  TwoModes t;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 0.2);
  for (int i = 0; i < major; ++i) {
    t.particles.push_back({g(rng), g(rng), 0.1 * g(rng)});
    t.weights.push_back((1 - minor_share) / major);
  }
  for (int i = 0; i < minor; ++i) {
    t.particles.push_back({100 + g(rng), g(rng), 0.1 * g(rng)});
    t.weights.push_back(minor_share / minor);
  }
  return t;
}

ModeFloorOptions floor_of(int n) {
  ModeFloorOptions o;
  o.floor = n;
  return o;
}

// Share of the drawn weight that lies beyond x = 50 (the minor place), and how many particles it has.
std::pair<double, int> minor_part(const ParticleSet& in, const Resampled& r) {
  double top = -1e300;
  for (double lw : r.log_weights) top = std::max(top, lw);
  double all = 0, minor = 0;
  int count = 0;
  for (size_t k = 0; k < r.indices.size(); ++k) {
    const double w = std::exp(r.log_weights[k] - top);
    all += w;
    if (in.poses[r.indices[k]].x > 50) {
      minor += w;
      ++count;
    }
  }
  return {minor / all, count};
}

TEST(ModeFloor, OffIsPlainLowVarianceResampling) {
  const TwoModes t = two_modes(900, 100, 0.01);
  std::mt19937_64 a(3), b(3);
  const Resampled r = resample_keeping_modes(t.particles, t.weights, 1000, floor_of(0), a);
  EXPECT_EQ(r.indices, low_variance_indices(t.weights, 1000, b));
  for (double lw : r.log_weights) EXPECT_EQ(lw, 0.0);
}

TEST(ModeFloor, AMinorityModeKeepsItsFloorAndItsShare) {
  const TwoModes t = two_modes(900, 100, 0.002);
  std::mt19937_64 rng(5);
  const Resampled plain = resample_keeping_modes(t.particles, t.weights, 1000, floor_of(0), rng);
  EXPECT_LE(minor_part(t.particles, plain).second, 3);  // plain resampling: about two copies
  const Resampled kept = resample_keeping_modes(t.particles, t.weights, 1000, floor_of(50), rng);
  EXPECT_EQ(kept.indices.size(), 1000u);
  const auto [share, count] = minor_part(t.particles, kept);
  EXPECT_EQ(count, 50);
  EXPECT_NEAR(share, 0.002, 1e-9);  // the posterior is unchanged
}

TEST(ModeFloor, ModesAboveTheFloorOrBelowTheShareAreLeftAlone) {
  std::mt19937_64 rng(9);
  // 20% of the weight: 200 particles anyway, no floor needed, equal weights.
  const TwoModes big = two_modes(800, 200, 0.2);
  const Resampled r = resample_keeping_modes(big.particles, big.weights, 1000, floor_of(50), rng);
  for (double lw : r.log_weights) EXPECT_DOUBLE_EQ(lw, r.log_weights.front());
  // 1e-6 of the weight is below min_share (1e-4): not kept.
  const TwoModes tiny = two_modes(900, 100, 1e-6);
  const Resampled s = resample_keeping_modes(tiny.particles, tiny.weights, 1000, floor_of(50), rng);
  EXPECT_EQ(minor_part(tiny.particles, s).second, 0);
}

TEST(ModeFloor, FlooredModesNeverTakeMoreThanHalf) {
  // Twenty small places around a dominant one, each 0.1% of the weight; floor 100 of 1000 particles.
  ParticleSet p;
  std::vector<double> w;
  for (int i = 0; i < 500; ++i) p.push_back({0.01 * i, 0, 0}), w.push_back(0.98 / 500);
  for (int m = 0; m < 20; ++m) p.push_back({50.0 + 10 * m, 0, 0}), w.push_back(0.001);
  ModeFloorOptions o = floor_of(100);
  o.max_modes = 20;
  std::mt19937_64 rng(1);
  const Resampled r = resample_keeping_modes(p, w, 1000, o, rng);
  EXPECT_EQ(r.indices.size(), 1000u);
  std::vector<int> per_place(21, 0);  // 0: the dominant place, 1..20: the small ones
  for (int i : r.indices)
    ++per_place[p.poses[i].x < 10 ? 0 : 1 + static_cast<int>((p.poses[i].x - 50) / 10 + 0.5)];
  int floored = 0;
  for (int m = 1; m <= 20; ++m) floored += per_place[m] >= 100 ? 1 : 0;
  EXPECT_EQ(floored, 5);  // 5 x 100 is half of the 1000
  EXPECT_GE(per_place[0], 450);
}

TEST(ModeFloor, OptionsAreCheckedByName) {
  ModeFloorOptions o;
  EXPECT_TRUE(validate(o).ok());
  o.floor = -1;
  EXPECT_NE(validate(o).error().message.find("mode_floor.floor"), std::string::npos);
  o = ModeFloorOptions{};
  o.min_share = 0;
  EXPECT_NE(validate(o).error().message.find("mode_floor.min_share"), std::string::npos);
  o = ModeFloorOptions{};
  o.cell = 0;
  EXPECT_NE(validate(o).error().message.find("mode_floor.cell"), std::string::npos);
}

}  // namespace
}  // namespace lineloc
