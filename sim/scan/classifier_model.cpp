#include "sim/scan/classifier_model.hpp"

#include <algorithm>

namespace lineloc::sim {

ClassifierModel::ClassifierModel(const ClassifierOptions& options, std::size_t tree_count, std::uint64_t seed)
    : options_(options) {
  Rng rng = make_stream(seed, "classifier/trees");
  const double mean = std::clamp(options.tree_error, 0.0, 1.0);
  tree_rates_.reserve(tree_count);
  for (std::size_t i = 0; i < tree_count; ++i) {
    // Beta with the requested mean; the degenerate rates 0 and 1 need no draw but still consume one, so
    // the tree error rate never shifts anything else.
    const double eps = 1e-9;
    const double a = std::max(eps, mean * options.tree_concentration);
    const double b = std::max(eps, (1.0 - mean) * options.tree_concentration);
    const double drawn = sample_beta(rng, a, b);
    tree_rates_.push_back(mean <= 0 ? 0.0 : mean >= 1 ? 1.0 : drawn);
  }
}

float ClassifierModel::building_probability(Surface surface, int object, Rng& rng) const {
  double high_rate = 0;
  switch (surface) {
    case Surface::kWall:
      high_rate = 1.0 - options_.building_miss_rate;
      break;
    case Surface::kTrunk:
    case Surface::kCrown:
      high_rate = tree_rates_[static_cast<std::size_t>(object)];
      break;
    case Surface::kGround:
      high_rate = options_.ground_error;
      break;
    case Surface::kSky:
      high_rate = options_.clutter_error;
      break;
  }
  const bool high = bernoulli(rng, high_rate);
  const double p = high ? sample_beta(rng, options_.high_a, options_.high_b)
                        : sample_beta(rng, options_.low_a, options_.low_b);
  return static_cast<float>(std::clamp(p, 0.0, 1.0));
}

}  // namespace lineloc::sim
