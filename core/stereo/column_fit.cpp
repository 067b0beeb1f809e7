#include "core/stereo/column_fit.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace lineloc {

Status validate(const ColumnFitOptions& o) {
  if (!(o.max_jump_px > 0) || !std::isfinite(o.max_jump_px))
    return Error{"max_jump_px: must be finite and > 0"};
  if (o.max_gap_px < 0 || o.max_gap_px > 64) return Error{"max_gap_px: must be in 0..64"};
  if (o.min_run_px < 3 || o.min_run_px > 4096) return Error{"min_run_px: must be in 3..4096"};
  if (!(o.max_rms_px > 0) || !std::isfinite(o.max_rms_px)) return Error{"max_rms_px: must be finite and > 0"};
  if (!(o.correlation_px >= 1) || !std::isfinite(o.correlation_px))
    return Error{"correlation_px: must be finite and >= 1"};
  if (!(o.min_sigma_factor > 0 && o.min_sigma_factor <= 1))
    return Error{"min_sigma_factor: must be in (0, 1]"};
  if (!(o.max_slant > 0) || !std::isfinite(o.max_slant)) return Error{"max_slant: must be finite and > 0"};
  return ok_status();
}

namespace {

// Prefix sums over one run's pixels (v counted from the run's first pixel), so that the least-squares
// line of any sub-range and its residual sum of squares cost O(1).
class RunSums {
 public:
  void reset(const std::vector<float>& v, const std::vector<float>& d) {
    const size_t n = v.size();
    sv_.assign(n + 1, 0.0);
    sd_.assign(n + 1, 0.0);
    svv_.assign(n + 1, 0.0);
    svd_.assign(n + 1, 0.0);
    sdd_.assign(n + 1, 0.0);
    for (size_t i = 0; i < n; ++i) {
      const double x = v[i] - v[0], y = d[i];
      sv_[i + 1] = sv_[i] + x;
      sd_[i + 1] = sd_[i] + y;
      svv_[i + 1] = svv_[i] + x * x;
      svd_[i + 1] = svd_[i] + x * y;
      sdd_[i + 1] = sdd_[i] + y * y;
    }
    v0_ = v.empty() ? 0.0 : v[0];
  }

  struct Line {
    double n, mean_v, cvv, slope, intercept_at_mean, sse;
    double at(double v) const { return intercept_at_mean + slope * (v - mean_v); }
  };

  // The least-squares line of pixels [b, e) (at least two, with distinct v).
  Line fit(size_t b, size_t e) const {
    const double n = static_cast<double>(e - b);
    const double sv = sv_[e] - sv_[b], sd = sd_[e] - sd_[b];
    const double cvv = (svv_[e] - svv_[b]) - sv * sv / n;
    const double cvd = (svd_[e] - svd_[b]) - sv * sd / n;
    const double cdd = (sdd_[e] - sdd_[b]) - sd * sd / n;
    const double slope = cvv > 0 ? cvd / cvv : 0.0;
    const double sse = std::max(0.0, cdd - slope * cvd);
    return {n, v0_ + sv / n, cvv, slope, sd / n, sse};
  }

 private:
  std::vector<double> sv_, sd_, svv_, svd_, sdd_;
  double v0_ = 0;
};

// The median of a run's last three disparities (fewer at its start): a step is measured against it, so
// that one noisy pixel neither ends a run nor hides a step.
float recent_median(const std::vector<float>& ds) {
  const size_t n = ds.size();
  if (n < 3) return ds.back();
  const float a = ds[n - 3], b = ds[n - 2], c = ds[n - 1];
  return std::max(std::min(a, b), std::min(std::max(a, b), c));
}

// True when the line's points between rows v0 and v1 of column u rise at least 1 per max_slant of
// horizontal run (see ColumnFitOptions::max_slant); always true without a geometry.
bool steep_enough(const ColumnGeometry* g, double max_slant, int u, double v0, double d0, double v1,
                  double d1) {
  if (!g) return true;
  if (!(d0 > 0 && d1 > 0)) return false;
  auto point = [&](double v, double d) {
    const double z = g->f * g->baseline / d;
    return cv::Vec3d((u - g->cx) * z / g->f, (v - g->cy) * z / g->f, z);
  };
  const cv::Vec3d delta = point(v1, d1) - point(v0, d0);
  const double rise = delta.dot(g->up);
  const double run = cv::norm(delta - rise * g->up);
  return run <= max_slant * std::abs(rise);
}

struct Range {
  size_t b, e;
};

// Fits one run of a column: a line where one fits, else the run is cut where two lines fit it best and each
// part is tried again. Writes fitted disparities and sigma factors for the pixels of accepted lines.
void fit_run(const std::vector<float>& vs, const std::vector<float>& ds, const RunSums& sums,
             const ColumnFitOptions& o, const ColumnGeometry* g, int u, cv::Mat& fitted, cv::Mat& factor,
             std::vector<Range>& stack) {
  const size_t min_run = static_cast<size_t>(o.min_run_px);
  stack.clear();
  stack.push_back({0, vs.size()});
  while (!stack.empty()) {
    const Range r = stack.back();
    stack.pop_back();
    if (r.e - r.b < min_run) continue;
    const RunSums::Line line = sums.fit(r.b, r.e);
    double worst = 0;
    for (size_t i = r.b; i < r.e; ++i) worst = std::max(worst, std::abs(ds[i] - line.at(vs[i])));
    const double rms = std::sqrt(line.sse / line.n);
    const double v0 = vs[r.b], v1 = vs[r.e - 1];
    if (rms <= o.max_rms_px && worst <= 3 * o.max_rms_px && line.cvv > 0 &&
        steep_enough(g, o.max_slant, u, v0, line.at(v0), v1, line.at(v1))) {
      for (size_t i = r.b; i < r.e; ++i) {
        const double dv = vs[i] - line.mean_v;
        const double f = std::sqrt(o.correlation_px * (1.0 / line.n + dv * dv / line.cvv));
        const int v = static_cast<int>(vs[i]);
        fitted.at<float>(v, u) = static_cast<float>(line.at(vs[i]));
        factor.at<float>(v, u) = static_cast<float>(std::clamp(f, o.min_sigma_factor, 1.0));
      }
      continue;
    }
    // The cut that leaves the least residual in two lines (each part at least two pixels).
    size_t best_k = 0;
    double best_sse = INFINITY;
    for (size_t k = r.b + 2; k + 2 <= r.e; ++k) {
      const double sse = sums.fit(r.b, k).sse + sums.fit(k, r.e).sse;
      if (sse < best_sse) best_sse = sse, best_k = k;
    }
    if (best_k == 0) continue;
    stack.push_back({r.b, best_k});
    stack.push_back({best_k, r.e});
  }
}

}  // namespace

Status fit_disparity_columns(const cv::Mat& measured, const ColumnFitOptions& o, int stride, cv::Mat& fitted,
                             cv::Mat& sigma_factor, const ColumnGeometry* geometry) {
  if (Status s = validate(o); !s.ok()) return Error{"column fit options: " + s.error().message};
  if (measured.type() != CV_32FC1) return Error{"column fit: disparity must be CV_32FC1"};
  if (stride < 1) return Error{"column fit: stride must be >= 1"};
  measured.copyTo(fitted);
  sigma_factor.create(measured.size(), CV_32FC1);
  sigma_factor.setTo(cv::Scalar(1.0f));
  if (!o.enabled) return ok_status();
  std::vector<float> vs, ds;
  std::vector<Range> stack;
  RunSums sums;
  auto flush = [&](int u) {
    if (vs.size() >= static_cast<size_t>(o.min_run_px)) {
      sums.reset(vs, ds);
      fit_run(vs, ds, sums, o, geometry, u, fitted, sigma_factor, stack);
    }
    vs.clear();
    ds.clear();
  };
  for (int u = 0; u < measured.cols; u += stride) {
    for (int v = 0; v < measured.rows; ++v) {
      const float d = measured.at<float>(v, u);
      if (!(std::isfinite(d) && d > 0)) continue;
      if (!vs.empty() && (v - static_cast<int>(vs.back()) - 1 > o.max_gap_px ||
                          std::abs(d - recent_median(ds)) > o.max_jump_px))
        flush(u);
      vs.push_back(static_cast<float>(v));
      ds.push_back(d);
    }
    flush(u);
  }
  return ok_status();
}

}  // namespace lineloc
