#include "core/likelihood/shape_weighting.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace lineloc {

Status validate(const ShapeWeightOptions& o) {
  if (!(o.radius >= 0)) return Error{"samples.shape.radius must be >= 0 (0 disables shape weighting)"};
  if (!(o.wall_thickness >= 0)) return Error{"samples.shape.wall_thickness must be >= 0"};
  if (!(o.range_noise_per_m2 >= 0)) return Error{"samples.shape.range_noise_per_m2 must be >= 0"};
  if (!(o.tolerance > 0)) return Error{"samples.shape.tolerance must be positive"};
  if (o.min_neighbours < 2) return Error{"samples.shape.min_neighbours must be at least 2"};
  return ok_status();
}

namespace {

uint64_t cell_key(int32_t kx, int32_t ky) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(kx)) << 32) | static_cast<uint32_t>(ky);
}

}  // namespace

std::vector<float> apply_shape_weights(std::vector<ScanSample>& samples, const ShapeWeightOptions& o) {
  std::vector<float> factors(samples.size(), 1.0f);
  if (o.radius <= 0 || samples.empty()) return factors;
  // Bucket the samples on a grid of the radius, so each neighbourhood is a 3x3 block of buckets.
  const double inv = 1.0 / o.radius;
  std::unordered_map<uint64_t, std::vector<uint32_t>> buckets;
  buckets.reserve(samples.size() / 4 + 16);
  auto cell_of = [&](const ScanSample& s) {
    return std::pair<int32_t, int32_t>{static_cast<int32_t>(std::floor(s.x * inv)),
                                       static_cast<int32_t>(std::floor(s.y * inv))};
  };
  for (uint32_t i = 0; i < samples.size(); ++i) {
    const auto [kx, ky] = cell_of(samples[i]);
    buckets[cell_key(kx, ky)].push_back(i);
  }
  const double r2 = o.radius * o.radius;
  for (size_t i = 0; i < samples.size(); ++i) {
    const ScanSample& s = samples[i];
    const auto [kx, ky] = cell_of(s);
    double n = 0, mx = 0, my = 0, sxx = 0, syy = 0, sxy = 0;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        const auto it = buckets.find(cell_key(kx + dx, ky + dy));
        if (it == buckets.end()) continue;
        for (uint32_t j : it->second) {
          const double ex = samples[j].x - s.x, ey = samples[j].y - s.y;
          if (ex * ex + ey * ey > r2) continue;
          n += 1;
          mx += ex;
          my += ey;
          sxx += ex * ex;
          syy += ey * ey;
          sxy += ex * ey;
        }
      }
    }
    if (n < o.min_neighbours) continue;
    mx /= n;
    my /= n;
    const double cxx = sxx / n - mx * mx, cyy = syy / n - my * my, cxy = sxy / n - mx * my;
    // Smaller eigenvalue of the 2x2 covariance: the spread across the neighbourhood's main direction.
    const double half_trace = 0.5 * (cxx + cyy);
    const double det_term = std::sqrt(std::max(0.0, 0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy));
    const double thickness = std::sqrt(std::max(0.0, half_trace - det_term));
    // The sample's own depth sigma when its points carry one (image path), else the range formula.
    const double depth_noise =
        s.range_sigma > 0 ? static_cast<double>(s.range_sigma) : o.range_noise_per_m2 * s.range * s.range;
    const double expected = o.wall_thickness + depth_noise;
    const double excess = std::max(0.0, thickness - expected) / o.tolerance;
    factors[i] = static_cast<float>(std::exp(-0.5 * excess * excess));
  }
  for (size_t i = 0; i < samples.size(); ++i) samples[i].weight *= factors[i];
  return factors;
}

}  // namespace lineloc
