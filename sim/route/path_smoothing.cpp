#include "sim/route/path_smoothing.hpp"

#include <algorithm>

namespace lineloc::sim {

constexpr std::size_t kMaxLookahead = 80;

std::vector<Vec2> smooth_path(const ClearanceGrid& grid, const std::vector<GridCell>& cells,
                              const Vec2& start, double clearance_cap) {
  std::vector<Vec2> points;
  for (const GridCell& c : cells) points.push_back(grid.centre_of(c));
  if (points.empty()) return points;
  points.front() = start;
  if (points.size() < 2) return points;

  // Greedy shortcutting: from each kept point, jump to the farthest later point still in plain sight.
  std::vector<Vec2> kept{points.front()};
  std::size_t i = 0;
  while (i + 1 < points.size()) {
    std::size_t best = i + 1;
    double least = std::min(grid.clearance_at(points[i]), grid.clearance_at(points[i + 1]));
    // Looking at most kMaxLookahead cells ahead bounds the cost; long straights are then a few segments.
    const std::size_t last = std::min(points.size() - 1, i + kMaxLookahead);
    for (std::size_t j = i + 2; j <= last; ++j) {
      least = std::min(least, grid.clearance_at(points[j]));
      if (grid.line_clear(points[i], points[j], std::min(clearance_cap, least))) best = j;
    }
    kept.push_back(points[best]);
    i = best;
  }
  return kept;
}

}  // namespace lineloc::sim
