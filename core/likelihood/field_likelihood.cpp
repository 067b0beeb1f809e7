#include "core/likelihood/field_likelihood.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>
#include <utility>

#include "core/likelihood/lookup_kernels.hpp"

namespace lineloc {

namespace {
// Sigma bins are geometric from kSigmaMin by kSigmaRatio; enough to span 0.3 m .. 20 m.
constexpr double kSigmaMin = 0.3;
constexpr double kSigmaRatio = 1.08;
constexpr int kSigmaBins = 56;

int sigma_bin(double sigma) {
  const int b =
      static_cast<int>(std::lround(std::log(std::max(sigma, kSigmaMin) / kSigmaMin) / std::log(kSigmaRatio)));
  return std::clamp(b, 0, kSigmaBins - 1);
}
double bin_sigma(int b) { return kSigmaMin * std::pow(kSigmaRatio, b); }
}  // namespace

Status validate(const FieldLikelihoodOptions& o) {
  if (!(o.sigma_disparity_px > 0)) return Error{"likelihood.sigma_disparity_px must be positive"};
  if (!(o.focal_px > 0) || !(o.baseline_m > 0))
    return Error{"likelihood.focal_px and baseline_m must be positive"};
  if (!(o.min_sigma > 0)) return Error{"likelihood.min_sigma must be positive"};
  if (!(o.map_sigma >= 0)) return Error{"likelihood.map_sigma must be >= 0"};
  if (!(o.floor > 0 && o.floor < 1)) return Error{"likelihood.floor must be in (0,1)"};
  if (!(o.inside_penalty >= 0)) return Error{"likelihood.inside_penalty must be >= 0"};
  if (!(o.see_through_penalty >= 0)) return Error{"likelihood.see_through_penalty must be >= 0"};
  if (!(o.free_cell > 0)) return Error{"likelihood.free_cell must be positive"};
  if (!(o.free_clearance >= 0)) return Error{"likelihood.free_clearance must be >= 0"};
  if (!(o.free_ratio >= 0)) return Error{"likelihood.free_ratio must be >= 0"};
  if (!(o.unseen_wall_cost >= 0 && o.unseen_wall_cost <= 1))
    return Error{"likelihood.unseen_wall_cost must be in [0, 1]"};
  if (!(o.unseen_wall_spacing >= 0.05 && o.unseen_wall_spacing <= 5))
    return Error{"likelihood.unseen_wall_spacing must be in [0.05, 5] metres"};
  if (!(o.unseen_wall_seen_radius > 0 && o.unseen_wall_seen_radius <= 10))
    return Error{"likelihood.unseen_wall_seen_radius must be in (0, 10] metres"};
  if (Status s = validate(o.building_balance); !s.ok()) return s;
  return ok_status();
}

FieldLikelihood::FieldLikelihood(const DistanceField& field, const FieldLikelihoodOptions& options)
    : field_(field), options_(options) {}

double FieldLikelihood::combine_sigma(double range_sigma) const {
  if (options_.quadrature_sigma) return std::hypot(range_sigma, options_.map_sigma);
  return range_sigma + options_.map_sigma;
}

double FieldLikelihood::sigma_for_range(double range) const {
  const double stereo =
      range * range * options_.sigma_disparity_px / (options_.focal_px * options_.baseline_m);
  return combine_sigma(std::max(options_.min_sigma, stereo));
}

double FieldLikelihood::sigma_for_sample(const ScanSample& sample) const {
  if (!(sample.range_sigma > 0)) return sigma_for_range(sample.range);
  return combine_sigma(std::max(options_.min_sigma, static_cast<double>(sample.range_sigma)));
}

double FieldLikelihood::log_likelihood(double gaussian, bool inside) const {
  const double floor = options_.floor, match = (1.0 - floor) * gaussian;
  if (!inside) return std::log(floor + match);
  if (options_.inside_floor_only) return std::log(floor * std::exp(-options_.inside_penalty) + match);
  return std::log(floor + match) - options_.inside_penalty;
}

PreparedScan FieldLikelihood::prepare(const ScanSamples& samples, double min_sigma_override) const {
  PreparedScan p;
  const size_t n = samples.samples.size();
  p.x.reserve(n);
  p.y.reserve(n);
  p.weight.reserve(n);
  p.lut_offset.reserve(n);
  std::vector<int> bin_slot(kSigmaBins, -1);
  double total = 0;
  for (const ScanSample& s : samples.samples) {
    const double sigma = std::max(sigma_for_sample(s), min_sigma_override);
    const int b = sigma_bin(sigma);
    if (bin_slot[b] < 0) {
      bin_slot[b] = static_cast<int>(p.lut.size());
      const double bs = bin_sigma(b);
      for (int q = 0; q < 256; ++q) {
        const double d = (q & DistanceField::kDistanceMask) * field_.distance_step();
        const double g = std::exp(-0.5 * d * d / (bs * bs));
        p.lut.push_back(static_cast<float>(log_likelihood(g, (q & DistanceField::kInsideBit) != 0)));
      }
    }
    p.x.push_back(s.x);
    p.y.push_back(s.y);
    p.weight.push_back(s.weight);
    p.lut_offset.push_back(bin_slot[b]);
    total += s.weight;
  }
  p.inv_total_weight = total > 0 ? 1.0 / total : 0.0;
  p.samples = p.size();
  append_free_cells(samples, p);
  return p;
}

void FieldLikelihood::append_free_cells(const ScanSamples& samples, PreparedScan& p) const {
  const int budget = static_cast<int>(options_.free_ratio * static_cast<double>(samples.samples.size()));
  if (!(options_.see_through_penalty > 0) || budget <= 0) return;
  // Walk each ray at half a cell per step and keep each robot-frame cell once, in the order first met.
  const double cell = options_.free_cell, step = 0.5 * cell;
  std::unordered_set<uint64_t> seen;
  std::vector<std::pair<float, float>> cells;
  for (const ScanSample& s : samples.samples) {
    const double r = std::hypot(s.x, s.y);
    const double stop =
        r - std::max(options_.free_clearance, 3.0 * (sigma_for_sample(s) - options_.map_sigma));
    if (!(r > 0) || stop <= step) continue;
    const double ux = s.x / r, uy = s.y / r;
    for (double d = step; d <= stop; d += step) {
      const int64_t cx = static_cast<int64_t>(std::floor(d * ux / cell));
      const int64_t cy = static_cast<int64_t>(std::floor(d * uy / cell));
      if (!seen.insert((static_cast<uint64_t>(cx) << 32) ^ static_cast<uint32_t>(cy)).second) continue;
      cells.emplace_back(static_cast<float>((static_cast<double>(cx) + 0.5) * cell),
                         static_cast<float>((static_cast<double>(cy) + 0.5) * cell));
    }
  }
  if (cells.empty()) return;
  const int row = static_cast<int>(p.lut.size());
  for (int q = 0; q < 256; ++q)
    p.lut.push_back((q & DistanceField::kInsideBit) ? static_cast<float>(-options_.see_through_penalty)
                                                    : 0.0f);
  // An even stride over the cells when there are more than the budget: every direction keeps its share.
  const double stride = std::max(1.0, static_cast<double>(cells.size()) / budget);
  for (double i = 0; i < static_cast<double>(cells.size()); i += stride) {
    const auto& [x, y] = cells[static_cast<size_t>(i)];
    p.x.push_back(x);
    p.y.push_back(y);
    p.weight.push_back(1.0f);
    p.lut_offset.push_back(row);
  }
}

PreparedScan merge_prepared(std::span<const PreparedScan> parts, std::span<const Pose2> frames) {
  PreparedScan out;
  double total = 0;
  for (size_t k = 0; k < parts.size() && k < frames.size(); ++k) {
    const PreparedScan& part = parts[k];
    const double c = std::cos(frames[k].theta), s = std::sin(frames[k].theta);
    const int row = static_cast<int>(out.lut.size());
    out.lut.insert(out.lut.end(), part.lut.begin(), part.lut.end());
    for (int i = 0; i < part.size(); ++i) {
      out.x.push_back(static_cast<float>(frames[k].x + c * part.x[i] - s * part.y[i]));
      out.y.push_back(static_cast<float>(frames[k].y + s * part.x[i] + c * part.y[i]));
      out.weight.push_back(part.weight[i]);
      out.lut_offset.push_back(row + part.lut_offset[i]);
    }
    if (part.inv_total_weight > 0) total += 1.0 / part.inv_total_weight;
    out.samples += part.samples;
  }
  out.inv_total_weight = total > 0 ? 1.0 / total : 0.0;
  return out;
}

double FieldLikelihood::score(const PreparedScan& scan, const Pose2& pose) const {
  const float c = static_cast<float>(std::cos(pose.theta)), s = static_cast<float>(std::sin(pose.theta));
  const float inv_res = static_cast<float>(field_.inv_resolution());
  // Pose translation in field cell units, so the loop is 4 multiply-adds per sample.
  lookup::FieldSum a{};
  a.x = scan.x.data();
  a.y = scan.y.data();
  a.weight = scan.weight.data();
  a.lut_offset = scan.lut_offset.data();
  a.lut = scan.lut.data();
  a.n = scan.size();
  a.px = static_cast<float>((pose.x - field_.origin().x()) * field_.inv_resolution());
  a.py = static_cast<float>((pose.y - field_.origin().y()) * field_.inv_resolution());
  a.cr = c * inv_res;
  a.sr = s * inv_res;
  a.cells = field_.cells();
  a.width = field_.width();
  a.height = field_.height();
  a.outside_value = DistanceField::kOutsideField;
  return static_cast<double>(lookup::field_sum(a)) * scan.inv_total_weight;
}

void FieldLikelihood::score_all(const PreparedScan& scan, std::span<const Pose2> poses, std::span<double> out,
                                const Executor& executor) const {
  executor.parallel_for(static_cast<int>(poses.size()), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) out[i] = score(scan, poses[i]);
  });
}

}  // namespace lineloc
