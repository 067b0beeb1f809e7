#include "core/mcl/tempering.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/mcl/particle_set.hpp"

namespace lineloc {
namespace {

double plain_ess_of(const std::vector<double>& ll, double scale) {
  std::vector<double> w(ll.size());
  double sum = 0, sq = 0;
  for (size_t i = 0; i < ll.size(); ++i) sum += (w[i] = std::exp(scale * ll[i]));
  for (double& x : w) {
    x /= sum;
    sq += x * x;
  }
  return 1.0 / sq;
}

TEST(ConditionalEss, WithUniformWeightsItIsTheEssOfTheIncrements) {
  const std::vector<double> ll{-1.0, -1.2, -0.7, -2.0, -1.1, -0.9};
  const std::vector<double> uniform(ll.size(), 1.0 / ll.size());
  for (double scale : {0.0, 1.0, 5.0, 30.0}) {
    EXPECT_NEAR(conditional_ess(uniform, ll, scale), plain_ess_of(ll, scale), 1e-9) << scale;
  }
  EXPECT_NEAR(conditional_ess(uniform, ll, 0.0), 6.0, 1e-12);
}

// 500 tracked particles that fit the scan at -2.5 per sample and 500 injected ones that start 12 nats
// behind but fit it at -0.6: the scan should hand the posterior to the injected ones.
struct Injection {
  static constexpr double kEvidence = 30.0;
  std::vector<double> prior, ll;
  Injection() {
    for (int i = 0; i < 1000; ++i) {
      const bool injected = i >= 500;
      prior.push_back(injected ? -12.0 : 0.0);
      ll.push_back((injected ? -0.6 : -2.5) - 0.001 * (i % 50));
    }
  }
  // Share of the weight on the injected particles after a first step from `start` weights by `increment`.
  static double injected_share(const std::vector<double>& start_log, const std::vector<double>& increment,
                               double step) {
    std::vector<double> after(start_log.size()), w;
    for (size_t i = 0; i < after.size(); ++i) after[i] = start_log[i] + step * increment[i];
    normalized_weights(after, w);
    double share = 0;
    for (size_t i = 500; i < w.size(); ++i) share += w[i];
    return share;
  }
};

TEST(TemperingStep, AnnealingFromUniformWeightsHandsTheScanToParticlesThatStartBehind) {
  const Injection s;
  // The localizer's scheme: uniform start, the particles' own weights tempered along with the scan.
  std::vector<double> increment(s.ll.size());
  for (size_t i = 0; i < increment.size(); ++i) increment[i] = Injection::kEvidence * s.ll[i] + s.prior[i];
  const std::vector<double> zeros(s.ll.size(), 0.0), uniform(s.ll.size(), 1.0 / s.ll.size());
  const double step = tempering_step(uniform, increment, 1.0, 0.5);
  EXPECT_GT(Injection::injected_share(zeros, increment, step), 0.5);
  // Starting from the penalised weights instead, the first step leaves the newcomers a sliver that the
  // resampling between stages all but discards.
  std::vector<double> w;
  normalized_weights(s.prior, w);
  std::vector<double> scan_only(s.ll.size());
  for (size_t i = 0; i < scan_only.size(); ++i) scan_only[i] = Injection::kEvidence * s.ll[i];
  const double naive = tempering_step(w, scan_only, 1.0, 0.5);
  EXPECT_LT(Injection::injected_share(s.prior, scan_only, naive), 0.01);
}

TEST(TemperingStep, KeepsTheConditionalEssAtTheTargetWhenTheScanIsSharp) {
  std::vector<double> ll;
  for (int i = 0; i < 400; ++i) ll.push_back(-0.01 * i);  // a spread of 4 nats per sample
  const std::vector<double> uniform(ll.size(), 1.0 / ll.size());
  const double evidence = 30.0;
  auto scaled = [&](double by) {
    std::vector<double> out;
    for (double x : ll) out.push_back(by * x);
    return out;
  };
  const double step = tempering_step(uniform, scaled(evidence), 1.0, 0.5);
  ASSERT_LT(step, 1.0);
  EXPECT_NEAR(conditional_ess(uniform, ll, step * evidence), 200.0, 1.0);
  // A flat scan is applied whole.
  const std::vector<double> flat(400, -1.0);
  EXPECT_EQ(tempering_step(uniform, flat, 0.7, 0.5), 0.7);
  // Never more than what remains, never less than the floor.
  EXPECT_LE(tempering_step(uniform, scaled(evidence), 5e-5, 0.5), 5e-5);
  EXPECT_GE(tempering_step(uniform, scaled(1e6), 1.0, 0.99), 1e-4);
}

}  // namespace
}  // namespace lineloc
