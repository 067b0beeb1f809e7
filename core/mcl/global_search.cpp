#include "core/mcl/global_search.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lineloc {

Status validate(const GlobalSearchOptions& o) {
  if (!(o.position_step > 0)) return Error{"global_search.position_step must be positive"};
  if (!(o.heading_step_deg > 0 && o.heading_step_deg <= 90)) {
    return Error{"global_search.heading_step_deg must be in (0, 90]"};
  }
  if (!(o.sigma > 0)) return Error{"global_search.sigma must be positive"};
  if (o.max_samples < 10) return Error{"global_search.max_samples must be at least 10"};
  if (o.top_k < 1) return Error{"global_search.top_k must be at least 1"};
  return ok_status();
}

namespace {

std::vector<Vec2> candidate_positions(const DistanceField& field, const SearchRegion& region, double step) {
  std::vector<Vec2> out;
  if (region.box.empty()) return out;
  const int nx = static_cast<int>(std::floor(region.box.size().x() / step)) + 1;
  const int ny = static_cast<int>(std::floor(region.box.size().y() / step)) + 1;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Vec2 p = region.box.min + Vec2(i * step, j * step);
      if (region.centre && (p - *region.centre).norm() > region.radius) continue;
      if (field.deep_inside(p.x(), p.y())) continue;
      out.push_back(p);
    }
  }
  return out;
}

// The search scores few samples, so it takes the most building-like ones: of the samples ranked by building
// weight (building_like), the best third (at least max_samples), then an even stride over them in their
// original (angular) order. Trees the classifier half-believes are what make a coarse search pick far places.
// The building weight without the spread weighting: ranking by the spread-weighted one would keep only
// the nearest walls, too few to tell places apart.
float building_like(const ScanSample& s) { return s.weight / s.spread; }

}  // namespace

ScanSamples search_samples(const ScanSamples& in, int max_samples) {
  if (static_cast<int>(in.samples.size()) <= max_samples) return in;
  std::vector<size_t> order(in.samples.size());
  std::iota(order.begin(), order.end(), size_t{0});
  const size_t pool = std::max(static_cast<size_t>(max_samples), in.samples.size() / 3);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return building_like(in.samples[a]) > building_like(in.samples[b]);
  });
  order.resize(pool);
  std::sort(order.begin(), order.end());
  ScanSamples out;
  const double stride = static_cast<double>(pool) / max_samples;
  for (int i = 0; i < max_samples; ++i)
    out.samples.push_back(in.samples[order[static_cast<size_t>(i * stride)]]);
  for (const ScanSample& s : out.samples) out.total_weight += s.weight;
  return out;
}

std::vector<Candidate> global_search(const FieldLikelihood& likelihood, const ScanSamples& scan,
                                     const SearchRegion& region, const GlobalSearchOptions& o,
                                     const Executor& executor) {
  return global_search(likelihood, likelihood.prepare(search_samples(scan, o.max_samples), o.sigma), region,
                       o, executor);
}

std::vector<Candidate> global_search(const FieldLikelihood& likelihood, const PreparedScan& prepared,
                                     const SearchRegion& region, const GlobalSearchOptions& o,
                                     const Executor& executor) {
  const DistanceField& field = likelihood.field();
  const std::vector<Vec2> positions = candidate_positions(field, region, o.position_step);
  const int n_headings = std::max(1, static_cast<int>(std::lround(360.0 / o.heading_step_deg)));
  const int n_pos = static_cast<int>(positions.size());
  const int n_samples = prepared.size();
  if (n_pos == 0 || n_samples == 0) return {};
  std::vector<float> scores(static_cast<size_t>(n_headings) * n_pos);

  const double inv_res = field.inv_resolution();
  const long w = field.width(), h = field.height();
  const uint8_t* cells = field.cells();
  executor.parallel_for(n_headings, [&](int begin, int end) {
    std::vector<float> rx(n_samples), ry(n_samples);
    for (int k = begin; k < end; ++k) {
      const double theta = -M_PI + k * 2.0 * M_PI / n_headings;
      const double c = std::cos(theta), s = std::sin(theta);
      for (int i = 0; i < n_samples; ++i) {
        rx[i] = static_cast<float>((c * prepared.x[i] - s * prepared.y[i]) * inv_res);
        ry[i] = static_cast<float>((s * prepared.x[i] + c * prepared.y[i]) * inv_res);
      }
      float* out = scores.data() + static_cast<size_t>(k) * n_pos;
      for (int p = 0; p < n_pos; ++p) {
        const float px = static_cast<float>((positions[p].x() - field.origin().x()) * inv_res);
        const float py = static_cast<float>((positions[p].y() - field.origin().y()) * inv_res);
        float acc = 0;
        for (int i = 0; i < n_samples; ++i) {
          const float gx = px + rx[i], gy = py + ry[i];
          const long ix = static_cast<long>(gx), iy = static_cast<long>(gy);
          const bool inside = gx >= 0 && gy >= 0 && ix < w && iy < h;
          const uint8_t q = inside ? cells[iy * w + ix] : DistanceField::kOutsideField;
          acc += prepared.weight[i] * prepared.lut[prepared.lut_offset[i] + q];
        }
        out[p] = acc * static_cast<float>(prepared.inv_total_weight);
      }
    }
  });

  const size_t total = scores.size();
  const size_t k = std::min<size_t>(static_cast<size_t>(o.top_k), total);
  std::vector<uint32_t> order(total);
  std::iota(order.begin(), order.end(), 0u);
  // Ties broken by index so the result is the same for any executor.
  auto better = [&](uint32_t a, uint32_t b) {
    return scores[a] > scores[b] || (scores[a] == scores[b] && a < b);
  };
  std::nth_element(order.begin(), order.begin() + static_cast<long>(k - 1), order.end(), better);
  order.resize(k);
  std::sort(order.begin(), order.end(), better);
  std::vector<Candidate> result;
  result.reserve(k);
  for (uint32_t idx : order) {
    const int heading = static_cast<int>(idx / n_pos), p = static_cast<int>(idx % n_pos);
    result.push_back(
        {Pose2{positions[p].x(), positions[p].y(), -M_PI + heading * 2.0 * M_PI / n_headings}, scores[idx]});
  }
  return result;
}

}  // namespace lineloc
