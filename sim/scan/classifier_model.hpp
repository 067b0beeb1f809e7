// The imperfect building classifier, as a statistical model of what the real one (16x16-pixel windows,
// DESIGN.md §4) outputs: building points mostly high, trees often mistaken for buildings (foliage vs facade
// is the hard case: 30-65% with DESIGN.md's prototype features on CamVid), ground mostly low. The shipped
// classifier (config/classifier/camvid.yaml) measures 9.4% of tree windows called building and 21.2% of
// building windows missed on CamVid dev (BENCHMARKS.md, "Classifier"); `lineloc sim --tree-error 0.094
// --building-miss 0.212` simulates it. The defaults below are harsher on trees. A tree's mistakes are
// correlated: each tree gets its own "looks like a facade" propensity, so some trees are called building
// nearly everywhere and most nearly nowhere, as a window classifier with neighbourhood context behaves.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/common/random_streams.hpp"
#include "sim/world/ray_caster.hpp"

namespace lineloc::sim {

struct ClassifierOptions {
  double building_miss_rate = 0.1;  // building points given a low probability
  double tree_error = 0.2;          // mean rate of tree points given a high probability
  double tree_concentration = 2.0;  // Beta concentration of the per-tree rate (lower = more all-or-nothing)
  double ground_error = 0.02;       // ground points given a high probability
  double clutter_error = 0.05;      // stereo outliers (no surface behind them) given a high probability
  // Beta shapes of the probabilities handed out: "high" has mean 9/11 ~ 0.82, "low" 2/11 ~ 0.18.
  double high_a = 9.0, high_b = 2.0;
  double low_a = 2.0, low_b = 9.0;
};

class ClassifierModel {
 public:
  // Draws the per-tree propensities for `tree_count` trees from their own stream of `seed`.
  ClassifierModel(const ClassifierOptions& options, std::size_t tree_count, std::uint64_t seed);

  // The probability the classifier gives a point of `surface` (`object` = tree index for trees);
  // kSky means an outlier with no real surface behind it.
  float building_probability(Surface surface, int object, Rng& rng) const;

  double tree_rate(std::size_t tree) const { return tree_rates_[tree]; }

 private:
  ClassifierOptions options_;
  std::vector<double> tree_rates_;
};

}  // namespace lineloc::sim
