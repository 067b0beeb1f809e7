#include "sim/world/tree_placement.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace lineloc::sim {
namespace {

// Accepted trunks hashed by coarse cell, to enforce a minimum spacing in O(1) per candidate.
class SpacingIndex {
 public:
  explicit SpacingIndex(double cell) : cell_(cell) {}

  bool far_from_all(const Vec2& p, double spacing) const {
    const long cx = key(p.x()), cy = key(p.y());
    const long reach = static_cast<long>(std::ceil(spacing / cell_));
    for (long dx = -reach; dx <= reach; ++dx) {
      for (long dy = -reach; dy <= reach; ++dy) {
        const auto it = cells_.find(pack(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (const Vec2& q : it->second) {
          if ((q - p).norm() < spacing) return false;
        }
      }
    }
    return true;
  }
  void add(const Vec2& p) { cells_[pack(key(p.x()), key(p.y()))].push_back(p); }

 private:
  long key(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static long long pack(long x, long y) { return (static_cast<long long>(x) << 32) ^ (y & 0xFFFFFFFFll); }

  double cell_;
  std::unordered_map<long long, std::vector<Vec2>> cells_;
};

Tree grow_tree(const Vec2& position, double clearance, Rng& rng) {
  Tree t;
  t.position = position;
  t.trunk_radius = uniform(rng, 0.15, 0.3);
  t.trunk_height = uniform(rng, 2.0, 4.0);
  // Crowns spread up to the facade but not through it (a ray should meet the wall, not a crown inside it).
  const double drawn = uniform(rng, 1.5, 4.0);
  t.crown_radius = std::clamp(clearance - 0.3, 1.0, drawn);
  t.crown_half_height = t.crown_radius * uniform(rng, 0.7, 1.2);
  // The crown starts a little below the top of the bare trunk, well above the camera (1.2 m).
  t.crown_centre_z = t.trunk_height + 0.9 * t.crown_half_height;
  return t;
}

}  // namespace

std::vector<Tree> place_trees(const ClearanceGrid& walls_only, const TreeOptions& options, Rng& rng) {
  std::vector<Tree> trees;
  if (!options.enabled || options.density <= 0) return trees;

  // Candidate cells in a seeded random order (dart throwing): the first accepted spot wins its
  // neighbourhood, which gives irregular rows with gaps rather than a lattice. Candidates are thinned to
  // a 1 m lattice in the narrow street bands and 2 m on open ground (a campus has square kilometres of
  // it), which keeps planting fast without visible regularity at spacings of 6 m and more.
  // The raster distance is accurate to about a cell and the trunk is jittered inside its cell: margin.
  const double margin = 1.5 * walls_only.resolution();
  const double min_clear = options.wall_clearance + 0.3 + margin;
  const int street_step = std::max(1, static_cast<int>(std::lround(1.0 / walls_only.resolution())));
  const int open_step = std::max(1, static_cast<int>(std::lround(2.0 / walls_only.resolution())));
  std::vector<GridCell> candidates;
  for (int row = 0; row < walls_only.rows(); row += street_step) {
    for (int col = 0; col < walls_only.cols(); col += street_step) {
      const double c = walls_only.clearance({col, row});
      const bool open_lattice = row % open_step == 0 && col % open_step == 0;
      if (c >= min_clear && (c <= options.street_band || (c >= options.open_clearance && open_lattice))) {
        candidates.push_back({col, row});
      }
    }
  }
  std::shuffle(candidates.begin(), candidates.end(), rng);

  SpacingIndex index(std::max(options.street_spacing, 1.0));
  for (const GridCell& cell : candidates) {
    const double clearance = walls_only.clearance(cell);
    const bool street = clearance <= options.street_band;
    const double spacing = street ? options.street_spacing : options.open_spacing;
    const double keep = std::min(1.0, (street ? options.street_keep : options.open_keep) * options.density);
    // Jitter inside the cell so trunks do not sit on the raster.
    const double h = 0.5 * walls_only.resolution();
    const Vec2 p = walls_only.centre_of(cell) + Vec2(uniform(rng, -h, h), uniform(rng, -h, h));
    if (!index.far_from_all(p, spacing)) continue;
    // Blocked spots are remembered too, so the keep probability thins rows instead of shifting them.
    index.add(p);
    if (!bernoulli(rng, keep)) continue;
    trees.push_back(grow_tree(p, clearance - h, rng));
  }
  return trees;
}

}  // namespace lineloc::sim
