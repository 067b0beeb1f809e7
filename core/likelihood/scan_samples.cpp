#include "core/likelihood/scan_samples.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/likelihood/shape_weighting.hpp"

namespace lineloc {

Status validate(const ScanSampleOptions& o) {
  if (!(o.min_height < o.max_height)) return Error{"scan_samples: min_height must be below max_height"};
  if (!(o.min_range >= 0 && o.min_range < o.max_range)) {
    return Error{"scan_samples: need 0 <= min_range < max_range"};
  }
  if (!(o.voxel > 0)) return Error{"scan_samples: voxel must be positive"};
  if (o.max_samples < 10) return Error{"scan_samples: max_samples must be at least 10"};
  if (!(o.min_building >= 0 && o.min_building <= 1))
    return Error{"scan_samples: min_building must be in [0,1]"};
  return validate(o.shape);
}

double spread_weight(double sigma, double voxel) {
  const double band =
      std::sqrt(2.0 * M_PI) * sigma;  // depth of the band a Gaussian fills at its peak density
  return voxel / std::max(voxel, band);
}

ScanSamples make_scan_samples(const OmniScan& scan, const ScanSampleOptions& o) {
  struct Cell {
    double sx = 0, sy = 0, sw = 0;
    double ss2 = 0;  // sum of squared range sigmas
    int n = 0;
    bool sigma_known = true;
    uint32_t order = 0;
  };
  ScanSamples out;
  out.points_in = static_cast<int>(scan.points.size());
  std::unordered_map<uint64_t, Cell> cells;
  cells.reserve(scan.points.size() / 4 + 16);
  const double inv = 1.0 / o.voxel;
  for (const ScanPoint& p : scan.points) {
    if (!(p.z >= o.min_height && p.z <= o.max_height)) continue;
    const double r = std::hypot(p.x, p.y);
    if (!(r >= o.min_range && r <= o.max_range)) continue;
    ++out.points_in_band;
    const auto kx = static_cast<int32_t>(std::floor(p.x * inv));
    const auto ky = static_cast<int32_t>(std::floor(p.y * inv));
    const uint64_t key = (static_cast<uint64_t>(static_cast<uint32_t>(kx)) << 32) | static_cast<uint32_t>(ky);
    auto [it, inserted] = cells.try_emplace(key);
    Cell& c = it->second;
    if (inserted) c.order = static_cast<uint32_t>(cells.size());
    c.sx += p.x;
    c.sy += p.y;
    c.sw += o.use_building ? std::clamp(p.building, 0.0f, 1.0f) : 1.0f;
    c.ss2 += static_cast<double>(p.range_sigma) * p.range_sigma;
    c.sigma_known = c.sigma_known && p.range_sigma > 0;
    ++c.n;
  }
  // Sort by insertion order so the result does not depend on the hash table's iteration order.
  std::vector<const Cell*> ordered;
  ordered.reserve(cells.size());
  for (const auto& kv : cells) ordered.push_back(&kv.second);
  std::sort(ordered.begin(), ordered.end(), [](const Cell* a, const Cell* b) { return a->order < b->order; });
  std::vector<ScanSample> all;
  all.reserve(ordered.size());
  for (const Cell* c : ordered) {
    const double w = c->sw / c->n;
    if (w < o.min_building) continue;
    ScanSample s;
    s.x = static_cast<float>(c->sx / c->n);
    s.y = static_cast<float>(c->sy / c->n);
    s.weight = static_cast<float>(w);
    s.range = std::hypot(s.x, s.y);
    // RMS rather than the sigma of the voxel's mean: neighbouring stereo pixels share their matching
    // error (one SGBM window, one smoothness path), so averaging them does not shrink it.
    s.range_sigma = c->sigma_known ? static_cast<float>(std::sqrt(c->ss2 / c->n)) : 0.0f;
    if (o.spread_weighting) {
      const double sigma = s.range_sigma > 0 ? static_cast<double>(s.range_sigma)
                                             : o.shape.range_noise_per_m2 * s.range * s.range;
      s.spread = static_cast<float>(spread_weight(sigma, o.voxel));
      s.weight = static_cast<float>(w) * s.spread;
    }
    all.push_back(s);
  }
  // Before the stride, so that every neighbourhood is seen at full density.
  apply_shape_weights(all, o.shape);
  if (static_cast<int>(all.size()) > o.max_samples) {
    // Sort by azimuth first so the stride keeps an even angular coverage.
    std::sort(all.begin(), all.end(), [](const ScanSample& a, const ScanSample& b) {
      return std::atan2(a.y, a.x) < std::atan2(b.y, b.x);
    });
    std::vector<ScanSample> kept;
    kept.reserve(o.max_samples);
    const double stride = static_cast<double>(all.size()) / o.max_samples;
    for (int i = 0; i < o.max_samples; ++i) kept.push_back(all[static_cast<size_t>(i * stride)]);
    all.swap(kept);
  }
  for (const ScanSample& s : all) out.total_weight += s.weight;
  out.samples = std::move(all);
  return out;
}

}  // namespace lineloc
