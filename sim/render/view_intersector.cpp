#include "sim/render/view_intersector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace lineloc::sim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kBinWidth = 0.1 * std::numbers::pi / 180.0;  // radians
constexpr float kMinT = 1e-4f;
constexpr float kInf = std::numeric_limits<float>::infinity();

double positive_angle(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0 ? a + kTwoPi : a;
}

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double len2 = e.squaredNorm();
  const double u = len2 > 0 ? std::clamp((p - a).dot(e) / len2, 0.0, 1.0) : 0.0;
  return (a + u * e - p).norm();
}

}  // namespace

ViewIntersector::ViewIntersector(const std::vector<WorldWall>& walls, const std::vector<Tree>& trees,
                                 const Eigen::Vector3d& origin, const AzimuthRange& range, double max_range)
    : z0_(static_cast<float>(origin.z())), lo_(range.lo), bin_width_(kBinWidth) {
  const double span = std::min(range.span, kTwoPi);
  bins_ = std::max(1, static_cast<int>(std::ceil(span / bin_width_)));
  const Eigen::Vector2d o = origin.head<2>();
  std::vector<std::pair<int, Entry>> pending;

  walls_.reserve(walls.size());
  for (std::uint32_t i = 0; i < walls.size(); ++i) {
    const WorldWall& w = walls[i];
    const Eigen::Vector2d a = w.segment.a - o, b = w.segment.b - o;
    walls_.push_back({a.cast<float>(), (b - a).cast<float>(), static_cast<float>(w.height)});
    const double near = distance_to_segment(Eigen::Vector2d::Zero(), a, b);
    if (near > max_range || near < 1e-3) continue;  // out of range, or seen edge-on from inside its plane
    const double far = std::max(a.norm(), b.norm());
    const double rise = w.height - origin.z();
    const double slope = rise / (rise >= 0 ? near : far);
    const double alpha = std::atan2(a.y(), a.x());
    double turn = std::atan2(b.y(), b.x()) - alpha;
    turn = std::remainder(turn, kTwoPi);
    add(turn >= 0 ? alpha : alpha + turn, std::abs(turn),
        {static_cast<float>(near), static_cast<float>(slope), i}, pending);
  }
  trees_.reserve(trees.size());
  for (std::uint32_t i = 0; i < trees.size(); ++i) {
    const Tree& t = trees[i];
    const Eigen::Vector2d c = t.position - o;
    trees_.push_back({c.cast<float>(), static_cast<float>(t.trunk_radius), static_cast<float>(t.trunk_height),
                      static_cast<float>(t.crown_radius),
                      static_cast<float>(t.crown_radius / t.crown_half_height),
                      static_cast<float>(t.crown_centre_z - origin.z())});
    const double r = std::max(t.crown_radius, t.trunk_radius);
    const double dist = c.norm();
    if (dist - r > max_range) continue;
    const double top = t.crown_centre_z + t.crown_half_height - origin.z();
    if (dist <= r + 0.05) {  // the camera stands under the crown: it can be anywhere around
      add(lo_, kTwoPi, {0.0f, kInf, i | kTreeBit}, pending);
      continue;
    }
    const double half = std::asin(r / dist);
    const double near = dist - r;
    const double slope = top / (top >= 0 ? near : dist + r);
    add(std::atan2(c.y(), c.x()) - half, 2 * half,
        {static_cast<float>(near), static_cast<float>(slope), i | kTreeBit}, pending);
  }

  // Counting sort into bins, then each bin by distance, then the suffix maxima of the slopes.
  bin_start_.assign(static_cast<std::size_t>(bins_) + 1, 0);
  for (const auto& [bin, e] : pending) ++bin_start_[static_cast<std::size_t>(bin) + 1];
  for (int b = 0; b < bins_; ++b) bin_start_[b + 1] += bin_start_[b];
  entries_.resize(pending.size());
  std::vector<std::uint32_t> fill(bin_start_.begin(), bin_start_.end() - 1);
  for (const auto& [bin, e] : pending) entries_[fill[static_cast<std::size_t>(bin)]++] = e;
  for (int b = 0; b < bins_; ++b) {
    const auto first = entries_.begin() + bin_start_[b], last = entries_.begin() + bin_start_[b + 1];
    // Ties broken by id, so the order (and so the rendering) never depends on the sort's stability.
    std::sort(first, last, [](const Entry& x, const Entry& y) {
      return x.near < y.near || (x.near == y.near && x.id < y.id);
    });
    float steepest = -kInf;
    for (auto it = last; it != first;) {
      --it;
      steepest = std::max(steepest, it->max_slope);
      it->max_slope = steepest;
    }
  }
}

void ViewIntersector::add(double start, double span, const Entry& entry,
                          std::vector<std::pair<int, Entry>>& out) const {
  // Bins are counted from lo_; an interval may start before lo_ (negative offsets wrap around the circle).
  const double offset = positive_angle(start - lo_);
  const long first = static_cast<long>(std::floor(offset / bin_width_));
  const long last = static_cast<long>(std::floor((offset + std::min(span, kTwoPi)) / bin_width_));
  const long circle = static_cast<long>(std::ceil(kTwoPi / bin_width_));
  for (long k = first; k <= last && k < first + circle; ++k) {
    const long bin = k % circle;
    if (bin < bins_) out.emplace_back(static_cast<int>(bin), entry);
  }
}

int ViewIntersector::bin_of(float azimuth) const {
  const double offset = positive_angle(static_cast<double>(azimuth) - lo_);
  return std::min(bins_ - 1, static_cast<int>(offset / bin_width_));
}

void ViewIntersector::test_wall(std::uint32_t i, const Eigen::Vector3f& d, SceneHit& best) const {
  const LocalWall& w = walls_[i];
  const float denom = d.x() * w.e.y() - d.y() * w.e.x();
  if (std::abs(denom) < 1e-12f) return;  // parallel: the wall is seen edge-on
  const float t = (w.a.x() * w.e.y() - w.a.y() * w.e.x()) / denom;
  const float u = (w.a.x() * d.y() - w.a.y() * d.x()) / denom;
  if (t < kMinT || t >= best.t || u < 0 || u > 1) return;
  const float z = z0_ + t * d.z();
  if (z < 0 || z > w.height) return;
  best = {Surface::kWall, t, static_cast<int>(i), u};
}

void ViewIntersector::test_tree(std::uint32_t i, const Eigen::Vector3f& d, SceneHit& best) const {
  const LocalTree& tree = trees_[i];
  const Eigen::Vector2f rel = -tree.centre;  // the camera relative to the tree
  const float a2 = d.x() * d.x() + d.y() * d.y();
  if (a2 > 1e-12f) {
    const float b = rel.x() * d.x() + rel.y() * d.y();
    const float c = rel.squaredNorm() - tree.trunk_radius * tree.trunk_radius;
    const float disc = b * b - a2 * c;
    if (disc >= 0 && c > 0) {
      const float t = (-b - std::sqrt(disc)) / a2;
      const float z = z0_ + t * d.z();
      if (t >= kMinT && t < best.t && z >= 0 && z <= tree.trunk_height) {
        best = {Surface::kTrunk, t, static_cast<int>(i), 0};
      }
    }
  }
  // Crown: scale z so the ellipsoid becomes a sphere of radius crown_radius.
  const Eigen::Vector3f oc(rel.x(), rel.y(), -tree.crown_z * tree.crown_scale);
  const Eigen::Vector3f ds(d.x(), d.y(), d.z() * tree.crown_scale);
  const float A = ds.squaredNorm();
  const float B = oc.dot(ds);
  const float C = oc.squaredNorm() - tree.crown_radius * tree.crown_radius;
  const float disc = B * B - A * C;
  if (disc < 0) return;
  const float sq = std::sqrt(disc);
  const float t = C > 0 ? (-B - sq) / A : (-B + sq) / A;
  if (t >= kMinT && t < best.t) best = {Surface::kCrown, t, static_cast<int>(i), 0};
}

SceneHit ViewIntersector::intersect(const Eigen::Vector3f& d) const {
  SceneHit best{Surface::kSky, kInf, -1, 0};
  if (d.z() < 0 && z0_ > 0) best = {Surface::kGround, -z0_ / d.z(), -1, 0};
  const float h = std::sqrt(d.x() * d.x() + d.y() * d.y());
  if (h < 1e-6f) return best;  // straight up or down: nothing but sky or ground
  const float slope = d.z() / h;
  const int b = bin_of(std::atan2(d.y(), d.x()));
  for (std::uint32_t k = bin_start_[b], end = bin_start_[b + 1]; k < end; ++k) {
    const Entry& e = entries_[k];
    if (e.near > best.t * h || slope > e.max_slope) break;
    if (e.id & kTreeBit) {
      test_tree(e.id & ~kTreeBit, d, best);
    } else {
      test_wall(e.id, d, best);
    }
  }
  return best;
}

AzimuthRange azimuth_range(const std::vector<Eigen::Vector3f>& border_rays, const Eigen::Matrix3f& rotation,
                           double margin) {
  const Eigen::Vector3f axis = rotation.col(2);
  const double centre = std::atan2(axis.y(), axis.x());
  double lo = 0, hi = 0;
  for (const Eigen::Vector3f& r : border_rays) {
    const Eigen::Vector3f d = rotation * r;
    if (std::hypot(d.x(), d.y()) < 1e-4) return {centre - std::numbers::pi, kTwoPi};
    const double rel = std::remainder(std::atan2(d.y(), d.x()) - centre, kTwoPi);
    lo = std::min(lo, rel);
    hi = std::max(hi, rel);
  }
  // Border azimuths spanning more than half a turn mean the zenith or nadir is inside the image.
  if (hi - lo + 2 * margin >= std::numbers::pi) return {centre - std::numbers::pi, kTwoPi};
  return {centre + lo - margin, hi - lo + 2 * margin};
}

}  // namespace lineloc::sim
