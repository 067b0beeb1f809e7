#include "sim/route/grid_astar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace lineloc::sim {

std::optional<std::vector<GridCell>> plan_grid_path(const ClearanceGrid& grid, const GridCell& start,
                                                    const GridCell& goal, const PathCost& cost) {
  if (!grid.inside(start) || !grid.inside(goal)) return std::nullopt;
  if (grid.clearance(goal) < cost.min_clearance) return std::nullopt;
  const int margin = static_cast<int>(std::ceil(cost.window_margin / grid.resolution()));
  const int c0 = std::max(0, std::min(start.col, goal.col) - margin);
  const int r0 = std::max(0, std::min(start.row, goal.row) - margin);
  const int c1 = std::min(grid.cols() - 1, std::max(start.col, goal.col) + margin);
  const int r1 = std::min(grid.rows() - 1, std::max(start.row, goal.row) + margin);
  const int w = c1 - c0 + 1, h = r1 - r0 + 1;
  auto index = [&](const GridCell& c) { return static_cast<std::size_t>((c.row - r0) * w + (c.col - c0)); };

  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> g(static_cast<std::size_t>(w) * h, kInf);
  std::vector<int> parent(g.size(), -1);
  std::vector<char> closed(g.size(), 0);
  struct Open {
    double f;
    int id;
    bool operator>(const Open& o) const { return f > o.f || (f == o.f && id > o.id); }  // deterministic ties
  };
  std::priority_queue<Open, std::vector<Open>, std::greater<Open>> open;
  const double res = grid.resolution();
  auto heuristic = [&](const GridCell& c) { return res * std::hypot(c.col - goal.col, c.row - goal.row); };
  auto step_factor = [&](const GridCell& c) {
    const double shortfall = std::max(0.0, cost.preferred_clearance - grid.clearance(c));
    return 1.0 + cost.clearance_weight * shortfall / cost.preferred_clearance;
  };

  g[index(start)] = 0;
  open.push({heuristic(start), static_cast<int>(index(start))});
  const int goal_id = static_cast<int>(index(goal));
  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    if (closed[top.id]) continue;
    closed[top.id] = 1;
    if (top.id == goal_id) break;
    const GridCell cur{c0 + top.id % w, r0 + top.id / w};
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if (dr == 0 && dc == 0) continue;
        const GridCell next{cur.col + dc, cur.row + dr};
        if (next.col < c0 || next.col > c1 || next.row < r0 || next.row > r1) continue;
        if (grid.clearance(next) < cost.min_clearance) continue;
        const std::size_t ni = index(next);
        if (closed[ni]) continue;
        const double length = res * ((dr != 0 && dc != 0) ? std::numbers::sqrt2 : 1.0);
        const double candidate = g[top.id] + length * step_factor(next);
        if (candidate < g[ni]) {
          g[ni] = candidate;
          parent[ni] = top.id;
          open.push({candidate + heuristic(next), static_cast<int>(ni)});
        }
      }
    }
  }
  if (!closed[goal_id]) return std::nullopt;
  std::vector<GridCell> path;
  for (int id = goal_id; id != -1; id = parent[id]) path.push_back({c0 + id % w, r0 + id / w});
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace lineloc::sim
