#include "core/classifier/platt_scaling.hpp"

#include <cmath>

namespace lineloc {

double PlattSigmoid::probability(double f) const {
  // The two forms avoid overflow of exp for large |A f + B|.
  const double z = a * f + b;
  return z >= 0 ? std::exp(-z) / (1.0 + std::exp(-z)) : 1.0 / (1.0 + std::exp(z));
}

Result<PlattSigmoid> fit_platt_sigmoid(const std::vector<double>& f, const std::vector<bool>& positive) {
  if (f.size() != positive.size() || f.empty()) return Error{"Platt fit: no decision values"};
  double n_pos = 0, n_neg = 0;
  for (bool p : positive) (p ? n_pos : n_neg) += 1;
  if (n_pos == 0 || n_neg == 0) return Error{"Platt fit: needs held-out windows of both classes"};
  const double hi = (n_pos + 1) / (n_pos + 2), lo = 1 / (n_neg + 2);
  const std::size_t n = f.size();
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = positive[i] ? hi : lo;

  const auto objective = [&](double a, double b) {
    double value = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double z = f[i] * a + b;
      value += z >= 0 ? t[i] * z + std::log1p(std::exp(-z)) : (t[i] - 1) * z + std::log1p(std::exp(z));
    }
    return value;
  };
  double a = 0, b = std::log((n_neg + 1) / (n_pos + 1));
  double value = objective(a, b);
  constexpr double kSigma = 1e-12, kMinStep = 1e-10, kEps = 1e-5;
  for (int iter = 0; iter < 100; ++iter) {
    double h11 = kSigma, h22 = kSigma, h21 = 0, g1 = 0, g2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double z = f[i] * a + b;
      double p, q;
      if (z >= 0) {
        p = std::exp(-z) / (1 + std::exp(-z));
        q = 1 / (1 + std::exp(-z));
      } else {
        p = 1 / (1 + std::exp(z));
        q = std::exp(z) / (1 + std::exp(z));
      }
      const double d2 = p * q, d1 = t[i] - p;
      h11 += f[i] * f[i] * d2;
      h22 += d2;
      h21 += f[i] * d2;
      g1 += f[i] * d1;
      g2 += d1;
    }
    if (std::abs(g1) < kEps && std::abs(g2) < kEps) break;
    const double det = h11 * h22 - h21 * h21;
    const double da = -(h22 * g1 - h21 * g2) / det, db = -(-h21 * g1 + h11 * g2) / det;
    const double gd = g1 * da + g2 * db;
    double step = 1;
    while (step >= kMinStep) {
      const double na = a + step * da, nb = b + step * db;
      const double nv = objective(na, nb);
      if (nv < value + 1e-4 * step * gd) {
        a = na;
        b = nb;
        value = nv;
        break;
      }
      step /= 2;
    }
    if (step < kMinStep) break;  // line search failed: keep the best point so far
  }
  if (!std::isfinite(a) || !std::isfinite(b)) return Error{"Platt fit diverged"};
  return PlattSigmoid{a, b};
}

}  // namespace lineloc
