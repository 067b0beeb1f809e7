#include "core/mcl/map_correction.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <map>
#include <utility>

namespace lineloc {

namespace {

// The symmetric 2x2 matrix with the same eigenvectors and its eigenvalues clamped to [low, high].
Eigen::Matrix2d clamp_eigenvalues(const Eigen::Matrix2d& m, double low, double high) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(0.5 * (m + m.transpose()));
  const Eigen::Vector2d v = eig.eigenvalues().cwiseMax(low).cwiseMin(high);
  return eig.eigenvectors() * v.asDiagonal() * eig.eigenvectors().transpose();
}

}  // namespace

Status validate(const MapCorrectionOptions& o) {
  auto positive = [](double v, double high) { return v > 0 && v <= high; };
  if (!positive(o.prior_sigma, 20))
    return Error{"localization.map_correction.prior_sigma must be in (0, 20] metres"};
  if (!positive(o.prior_tail, 20))
    return Error{"localization.map_correction.prior_tail must be in (0, 20] metres"};
  if (!positive(o.scan_sigma, 20))
    return Error{"localization.map_correction.scan_sigma must be in (0, 20] metres"};
  if (!positive(o.min_sigma, 20))
    return Error{"localization.map_correction.min_sigma must be in (0, 20] metres"};
  if (!positive(o.pose_sigma, 20))
    return Error{"localization.map_correction.pose_sigma must be in (0, 20] metres"};
  if (!positive(o.max_position_sigma, 20)) {
    return Error{"localization.map_correction.max_position_sigma must be in (0, 20] metres"};
  }
  if (!positive(o.match_distance, 20)) {
    return Error{"localization.map_correction.match_distance must be in (0, 20] metres"};
  }
  if (!positive(o.max_offset, 20))
    return Error{"localization.map_correction.max_offset must be in (0, 20] metres"};
  if (!(o.min_weight >= 0 && std::isfinite(o.min_weight))) {
    return Error{"localization.map_correction.min_weight must be >= 0"};
  }
  if (!(o.apply_step >= 0 && o.apply_step <= 5)) {
    return Error{"localization.map_correction.apply_step must be in [0, 5] metres"};
  }
  return ok_status();
}

Result<MapCorrection> MapCorrection::build(const LineMap& map, const MapCorrectionOptions& options) {
  if (Status s = validate(options); !s.ok()) return s.error();
  MapCorrection c;
  c.options_ = options;
  c.original_ = map;
  c.corrected_ = map;
  c.state_.resize(map.polygons.size());
  c.in_journal_.assign(map.polygons.size(), false);
  c.owner_ = map.wall_polygons();
  auto index = SegmentIndex::build(map.walls());
  if (!index.ok()) return index.error();
  c.index_ = std::move(*index);
  return c;
}

void MapCorrection::mark() {
  for (const auto& entry : journal_) in_journal_[entry.first] = false;
  journal_.clear();
}

std::vector<Box2> MapCorrection::revert() {
  std::vector<Box2> moved;
  for (auto it = journal_.rbegin(); it != journal_.rend(); ++it) {
    const Vec2 before = state_[it->first].applied;
    state_[it->first] = it->second;
    if (before != it->second.applied) moved.push_back(move_to_applied(it->first, before));
  }
  mark();
  return moved;
}

Box2 MapCorrection::move_to_applied(std::uint32_t building, const Vec2& before) {
  moved_count_ += (state_[building].applied.isZero() ? 0 : 1) - (before.isZero() ? 0 : 1);
  MapPolygon& polygon = corrected_.polygons[building];
  Box2 region = polygon.bounds();
  const std::vector<Vec2>& from = original_.polygons[building].points;
  for (std::size_t i = 0; i < from.size(); ++i) polygon.points[i] = from[i] + state_[building].applied;
  region.extend(polygon.bounds());
  return region;
}

Vec2 MapCorrection::learnt(std::size_t polygon) const { return state_[polygon].mean; }

std::vector<Box2> MapCorrection::learn(const ScanSamples& samples, const Pose2& pose,
                                       const Eigen::Matrix2d& position_cov,
                                       const std::function<double(const ScanSample&)>& sigma_of) {
  if (!options_.enabled || samples.samples.empty()) return {};
  // Per building in view: the normal equations of its samples, r = n . (t_b - delta), where r is a
  // sample's offset from its wall as the original map draws it.
  struct Tally {
    Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    double weight = 0;
  };
  std::map<std::uint32_t, Tally> tally;  // ordered: the solve sums in a fixed order
  std::vector<IndexedSegment> near;
  for (const ScanSample& s : samples.samples) {
    const Vec2 p = pose.apply({s.x, s.y});
    index_.segments_near(p, options_.match_distance + options_.max_offset, near);
    double best = options_.match_distance;
    std::uint32_t building = LineMap::kFreeWall;
    Vec2 normal = Vec2::Zero();
    double residual = 0;
    for (const IndexedSegment& seg : near) {
      const std::uint32_t b = owner_[seg.id];
      if (b == LineMap::kFreeWall) continue;
      const Vec2 shift = state_[b].applied;
      const Segment moved{seg.segment.a + shift, seg.segment.b + shift};
      const Vec2 dir = moved.b - moved.a;
      if (dir.squaredNorm() < 1e-12) continue;
      const double d = std::sqrt(squared_distance(moved, p));
      if (d > best) continue;
      best = d;
      building = b;
      normal = Vec2(-dir.y(), dir.x()).normalized();
      residual = normal.dot(p - seg.segment.a);  // against the original wall's line
    }
    if (building == LineMap::kFreeWall) continue;
    const double sigma = sigma_of(s);
    const double w = s.weight / (sigma * sigma);
    Tally& t = tally[building];
    t.a += w * normal * normal.transpose();
    t.c += w * residual * normal;
    t.weight += s.weight;
  }
  const double cap = 1.0 / (options_.scan_sigma * options_.scan_sigma);
  struct Term {
    std::uint32_t building;
    Eigen::Matrix2d a;  // this scan's normal equations, capped
    Eigen::Vector2d c;
    Eigen::Matrix2d prior, m_inv;  // the robust prior used, (a + prior + learnt information)^-1
    Eigen::Vector2d offset;
  };
  std::vector<Term> terms;
  for (auto& [b, t] : tally) {
    if (t.weight < options_.min_weight) continue;
    const double largest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(t.a).eigenvalues().maxCoeff();
    if (!(largest > 0)) continue;
    const double scale = std::min(1.0, cap / largest);
    terms.push_back(
        {b, scale * t.a, scale * t.c, Eigen::Matrix2d::Zero(), Eigen::Matrix2d::Zero(), state_[b].mean});
  }
  if (terms.empty()) return {};
  // The pose's translation error delta, with every building's offset eliminated (Schur complement). The
  // buildings' prior is robust (Cauchy, by iterative reweighting): most buildings are drawn well, a few
  // are metres off, and a building whose offset has grown large is no longer held back by the prior that
  // keeps the others, and the pose, where they are.
  const double floor = options_.pose_sigma * options_.pose_sigma;
  const Eigen::Matrix2d pose_information = clamp_eigenvalues(position_cov, floor, 1e6).inverse();
  const double prior_information = 1.0 / (options_.prior_sigma * options_.prior_sigma);
  const double tail2 = options_.prior_tail * options_.prior_tail;
  Eigen::Matrix2d s_inv = Eigen::Matrix2d::Zero();
  for (int round = 0; round < 5; ++round) {
    Eigen::Matrix2d s = pose_information;
    Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
    for (Term& t : terms) {
      const BuildingState& state = state_[t.building];
      t.prior = Eigen::Matrix2d::Identity() * prior_information / (1.0 + t.offset.squaredNorm() / tail2);
      t.m_inv = (t.a + t.prior + state.information).inverse();
      s += t.a - t.a * t.m_inv * t.a;
      rhs += -t.c + t.a * t.m_inv * (t.c + state.eta);
    }
    s_inv = s.inverse();
    const Eigen::Vector2d delta = s_inv * rhs;
    for (Term& t : terms) {
      t.offset = t.m_inv * (t.c + state_[t.building].eta + t.a * delta);
      if (t.offset.norm() > options_.max_offset) t.offset *= options_.max_offset / t.offset.norm();
    }
  }
  std::vector<Box2> moved;
  const double most = 1.0 / (options_.min_sigma * options_.min_sigma);
  for (const Term& t : terms) {
    BuildingState& state = state_[t.building];
    if (!in_journal_[t.building]) {
      in_journal_[t.building] = true;
      journal_.emplace_back(t.building, state);
    }
    // The building's marginal: its own covariance plus what the shared pose error adds to it. What the
    // data say is kept in information form without the prior, which is reweighted at every scan.
    const Eigen::Matrix2d k = t.m_inv * t.a;
    const Eigen::Matrix2d covariance = t.m_inv + k * s_inv * k.transpose();
    const Eigen::Matrix2d total = clamp_eigenvalues(covariance.inverse(), 0.0, most);
    state.information = clamp_eigenvalues(total - t.prior, 0.0, most);
    state.eta = total * t.offset;  // the prior's mean is zero
    state.mean = t.offset;
    if ((state.mean - state.applied).norm() < options_.apply_step) continue;
    const Vec2 before = state.applied;
    state.applied = state.mean;
    moved.push_back(move_to_applied(t.building, before));
  }
  return moved;
}

}  // namespace lineloc
