#include "sim/world/ray_caster.hpp"

#include <algorithm>
#include <cmath>

#include "sim/world/grid_traversal.hpp"

namespace lineloc::sim {
namespace {

constexpr double kMinRange = 1e-6;  // a ray never hits the surface it starts on

}  // namespace

RayCaster::RayCaster(const World& world, double cell)
    : walls_(world.walls()), trees_(world.trees), cell_(cell) {
  Box2 box = world.extent;
  for (const WorldWall& w : walls_) {
    box.extend(w.segment.a);
    box.extend(w.segment.b);
  }
  for (const Tree& t : trees_) {
    const double r = std::max(t.crown_radius, t.trunk_radius);
    box.extend(t.position - Vec2::Constant(r));
    box.extend(t.position + Vec2::Constant(r));
  }
  box = box.inflated(cell);
  corner_ = box.min;
  cols_ = static_cast<long>(std::ceil(box.size().x() / cell_));
  rows_ = static_cast<long>(std::ceil(box.size().y() / cell_));
  cells_.resize(static_cast<std::size_t>(cols_ * rows_));

  auto add = [&](long ix, long iy, std::uint32_t id) {
    if (ix < 0 || iy < 0 || ix >= cols_ || iy >= rows_) return;
    std::vector<std::uint32_t>& c = cells_[static_cast<std::size_t>(iy * cols_ + ix)];
    if (c.empty() || c.back() != id) c.push_back(id);
  };
  for (std::uint32_t i = 0; i < walls_.size(); ++i) {
    const Segment& s = walls_[i].segment;
    traverse_cells(s.a - corner_, s.b - s.a, 1.0, cell_, [&](long ix, long iy, double, double) {
      add(ix, iy, i);
      return true;
    });
  }
  for (std::uint32_t i = 0; i < trees_.size(); ++i) {
    const Tree& t = trees_[i];
    const double r = std::max(t.crown_radius, t.trunk_radius);
    const Vec2 lo = t.position - Vec2::Constant(r) - corner_, hi = t.position + Vec2::Constant(r) - corner_;
    for (long iy = static_cast<long>(std::floor(lo.y() / cell_)); iy <= static_cast<long>(hi.y() / cell_);
         ++iy) {
      for (long ix = static_cast<long>(std::floor(lo.x() / cell_)); ix <= static_cast<long>(hi.x() / cell_);
           ++ix) {
        add(ix, iy, i | kTreeBit);
      }
    }
  }
}

const std::vector<std::uint32_t>* RayCaster::cell(long ix, long iy) const {
  if (ix < 0 || iy < 0 || ix >= cols_ || iy >= rows_) return nullptr;
  return &cells_[static_cast<std::size_t>(iy * cols_ + ix)];
}

void RayCaster::test_wall(std::uint32_t index, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                          Candidate& best) const {
  const WorldWall& w = walls_[index];
  const Vec2 e = w.segment.b - w.segment.a;
  const Vec2 dxy(d.x(), d.y());
  const double denom = dxy.x() * e.y() - dxy.y() * e.x();
  if (std::abs(denom) < 1e-12) return;  // parallel: grazing rays see the wall edge-on, i.e. nothing
  const Vec2 ao = w.segment.a - Vec2(o.x(), o.y());
  const double t = (ao.x() * e.y() - ao.y() * e.x()) / denom;
  const double u = (ao.x() * dxy.y() - ao.y() * dxy.x()) / denom;
  if (t < kMinRange || t >= best.t || u < 0 || u > 1) return;
  const double z = o.z() + t * d.z();
  if (z < 0 || z > w.height) return;  // under the ground (the ground is hit first) or over the top
  best = {t, {Surface::kWall, t, w.building}};
}

void RayCaster::test_tree(std::uint32_t index, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                          Candidate& best) const {
  const Tree& tree = trees_[index];
  const Vec2 rel(o.x() - tree.position.x(), o.y() - tree.position.y());
  // Trunk: |rel + t dxy| = r, entry root, within [0, trunk_height].
  const double a2 = d.x() * d.x() + d.y() * d.y();
  if (a2 > 1e-18) {
    const double b = rel.x() * d.x() + rel.y() * d.y();
    const double c = rel.squaredNorm() - tree.trunk_radius * tree.trunk_radius;
    const double disc = b * b - a2 * c;
    if (disc >= 0 && c > 0) {
      const double t = (-b - std::sqrt(disc)) / a2;
      const double z = o.z() + t * d.z();
      if (t >= kMinRange && t < best.t && z >= 0 && z <= tree.trunk_height) {
        best = {t, {Surface::kTrunk, t, static_cast<int>(index)}};
      }
    }
  }
  // Crown: scale z so the ellipsoid becomes a sphere of radius crown_radius.
  const double k = tree.crown_radius / tree.crown_half_height;
  const Eigen::Vector3d oc(rel.x(), rel.y(), (o.z() - tree.crown_centre_z) * k);
  const Eigen::Vector3d ds(d.x(), d.y(), d.z() * k);
  const double A = ds.squaredNorm();
  const double B = oc.dot(ds);
  const double C = oc.squaredNorm() - tree.crown_radius * tree.crown_radius;
  const double disc = B * B - A * C;
  if (disc < 0) return;
  const double sq = std::sqrt(disc);
  // From outside, the near root; from inside the foliage (never for a camera under it), the far one.
  const double t = C > 0 ? (-B - sq) / A : (-B + sq) / A;
  if (t >= kMinRange && t < best.t) best = {t, {Surface::kCrown, t, static_cast<int>(index)}};
}

WorldHit RayCaster::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                         double max_range) const {
  double t_end = max_range;
  const bool reaches_ground = direction.z() < 0 && origin.z() > 0;
  const double t_ground = reaches_ground ? -origin.z() / direction.z() : max_range + 1;
  t_end = std::min(t_end, t_ground);

  Candidate best{t_end, {}};
  const Vec2 start = Vec2(origin.x(), origin.y()) - corner_;
  traverse_cells(
      start, Vec2(direction.x(), direction.y()), t_end, cell_, [&](long ix, long iy, double, double t_exit) {
        const std::vector<std::uint32_t>* ids = cell(ix, iy);
        if (ids == nullptr) {
          // Outside the grid there is nothing to hit; stop once the ray has left it for good.
          const bool leaving = (ix < 0 && direction.x() <= 0) || (iy < 0 && direction.y() <= 0) ||
                               (ix >= cols_ && direction.x() >= 0) || (iy >= rows_ && direction.y() >= 0);
          return !leaving;
        }
        for (const std::uint32_t id : *ids) {
          if (id & kTreeBit) {
            test_tree(id & ~kTreeBit, origin, direction, best);
          } else {
            test_wall(id, origin, direction, best);
          }
        }
        // A hit inside this cell is final: whatever lies in later cells is farther along the ray.
        return best.t > t_exit;
      });
  if (best.hit.surface != Surface::kSky) return best.hit;
  if (reaches_ground && t_ground <= max_range) return {Surface::kGround, t_ground, -1};
  return {};
}

}  // namespace lineloc::sim
