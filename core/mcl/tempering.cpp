#include "core/mcl/tempering.hpp"

#include <algorithm>
#include <cmath>

namespace lineloc {

double conditional_ess(std::span<const double> weights, std::span<const double> ll, double scale) {
  if (ll.empty()) return 0.0;
  // Shifted by the largest log-likelihood so that exp() cannot overflow; the ratio does not change.
  const double top = *std::max_element(ll.begin(), ll.end());
  double a = 0, b = 0;
  for (size_t i = 0; i < ll.size(); ++i) {
    const double u = std::exp(scale * (ll[i] - top));
    a += weights[i] * u;
    b += weights[i] * u * u;
  }
  return b > 0 ? static_cast<double>(ll.size()) * a * a / b : 0.0;
}

double tempering_step(std::span<const double> weights, std::span<const double> increment, double remaining,
                      double target_fraction, double min_step) {
  const double target = target_fraction * static_cast<double>(increment.size());
  if (conditional_ess(weights, increment, remaining) >= target) return remaining;
  double lo = 0, hi = remaining;
  for (int it = 0; it < 30; ++it) {
    const double mid = 0.5 * (lo + hi);
    (conditional_ess(weights, increment, mid) >= target ? lo : hi) = mid;
  }
  return std::min(remaining, std::max(lo, min_step));
}

}  // namespace lineloc
