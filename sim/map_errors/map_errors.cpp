#include "sim/map_errors/map_errors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace lineloc::sim {
namespace {

FeatureError draw_error(const MapErrorOptions& o, const Vec2& pivot, Rng& rng) {
  FeatureError e;
  e.pivot = pivot;
  // Every draw is made whichever branch is taken, so one feature's kind does not shift the next one's draws.
  const bool bad = uniform(rng, 0, 1) < o.badly_drawn_fraction;
  const double r = o.max_shift * std::sqrt(uniform(rng, 0, 1));
  const double a = uniform(rng, -std::numbers::pi, std::numbers::pi);
  const double bad_rotation = uniform(rng, -o.max_rotation_deg, o.max_rotation_deg);
  Vec2 small(gaussian(rng, o.drawing_sigma), gaussian(rng, o.drawing_sigma));
  const double small_rotation =
      std::clamp(gaussian(rng, o.drawing_rotation_deg), -o.max_rotation_deg, o.max_rotation_deg);
  if (small.norm() > o.max_shift) small *= o.max_shift / small.norm();
  e.badly_drawn = bad;
  e.shift = bad ? Vec2(r * Vec2(std::cos(a), std::sin(a))) : small;
  e.rotation = deg2rad(bad ? bad_rotation : small_rotation);
  return e;
}

Vec2 apply(const FeatureError& e, const Vec2& p) {
  const double c = std::cos(e.rotation), s = std::sin(e.rotation);
  const Vec2 d = p - e.pivot;
  return e.pivot + Vec2(c * d.x() - s * d.y(), s * d.x() + c * d.y()) + e.shift;
}

// Exactly round(fraction * n) of n features, chosen at random.
std::vector<bool> choose_missing(std::size_t n, double fraction, Rng& rng) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  const auto count = static_cast<std::size_t>(std::llround(fraction * static_cast<double>(n)));
  std::vector<bool> missing(n, false);
  for (std::size_t i = 0; i < count && i < n; ++i) missing[order[i]] = true;
  return missing;
}

}  // namespace

Status check_map_error_options(const MapErrorOptions& o) {
  if (!(o.max_shift >= 0)) return Error{"map errors: the shift must be >= 0 m"};
  if (!(o.max_rotation_deg >= 0 && o.max_rotation_deg <= 180)) {
    return Error{"map errors: the rotation must be in [0, 180] degrees"};
  }
  if (!(o.drawing_sigma >= 0)) return Error{"map errors: the drawing sigma must be >= 0 m"};
  if (!(o.drawing_rotation_deg >= 0)) return Error{"map errors: the drawing rotation must be >= 0 degrees"};
  if (!(o.badly_drawn_fraction >= 0 && o.badly_drawn_fraction <= 1)) {
    return Error{"map errors: the badly drawn fraction must be in [0, 1]"};
  }
  if (!(o.missing_fraction >= 0 && o.missing_fraction <= 1)) {
    return Error{"map errors: the missing fraction must be in [0, 1]"};
  }
  return ok_status();
}

Vec2 ring_centroid(const std::vector<Vec2>& ring) {
  double area2 = 0;
  Vec2 acc = Vec2::Zero();
  Vec2 mean = Vec2::Zero();
  if (ring.empty()) return mean;
  // Relative to the first vertex, for precision far from the origin.
  const Vec2 o = ring.front();
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 a = ring[i] - o, b = ring[(i + 1) % ring.size()] - o;
    const double cross = a.x() * b.y() - a.y() * b.x();
    area2 += cross;
    acc += cross * (a + b);
    mean += ring[i];
  }
  if (std::abs(area2) < 1e-9) return mean / static_cast<double>(ring.size());
  return o + acc / (3.0 * area2);
}

LineMap perturb_map(const LineMap& truth, const MapErrorOptions& options, Rng& rng, MapErrorReport* report) {
  MapErrorReport local;
  MapErrorReport& r = report ? *report : local;
  r = {};
  const std::vector<bool> missing_polygons =
      choose_missing(truth.polygons.size(), options.missing_fraction, rng);
  const std::vector<bool> missing_segments =
      choose_missing(truth.segments.size(), options.missing_fraction, rng);

  LineMap out;
  out.origin = truth.origin;
  for (std::size_t i = 0; i < truth.polygons.size(); ++i) {
    const MapPolygon& p = truth.polygons[i];
    FeatureError e = draw_error(options, ring_centroid(p.points), rng);
    e.missing = missing_polygons[i];
    r.polygons.push_back(e);
    if (e.missing) continue;
    MapPolygon moved = p;
    for (Vec2& q : moved.points) q = apply(e, q);
    out.polygons.push_back(std::move(moved));
  }
  for (std::size_t i = 0; i < truth.segments.size(); ++i) {
    const Segment& s = truth.segments[i];
    FeatureError e = draw_error(options, 0.5 * (s.a + s.b), rng);
    e.missing = missing_segments[i];
    r.segments.push_back(e);
    if (e.missing) continue;
    out.segments.push_back({apply(e, s.a), apply(e, s.b)});
  }
  return out;
}

}  // namespace lineloc::sim
