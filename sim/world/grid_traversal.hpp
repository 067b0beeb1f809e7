// Visits, in order, the square cells a 2D ray crosses (Amanatides & Woo): exact, so a wall registered in
// every cell its segment crosses can never be skipped by a ray through one of those cells.
#pragma once

#include <cmath>
#include <limits>

#include "core/geometry/types.hpp"

namespace lineloc::sim {

// Cells are integer (ix, iy) with cell (0, 0) covering [0, size)^2 in the frame where `origin` is given.
// `visit(ix, iy, t_enter, t_exit)` returns false to stop; t runs along `direction` (any length, may be 0).
template <typename Visit>
void traverse_cells(const Vec2& origin, const Vec2& direction, double t_max, double size, Visit&& visit) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  long ix = static_cast<long>(std::floor(origin.x() / size));
  long iy = static_cast<long>(std::floor(origin.y() / size));
  const int step_x = direction.x() > 0 ? 1 : -1;
  const int step_y = direction.y() > 0 ? 1 : -1;
  auto first_boundary = [&](double o, double d, long i, int step) {
    if (d == 0) return kInf;
    const double boundary = (step > 0 ? i + 1 : i) * size;
    return (boundary - o) / d;
  };
  double next_x = first_boundary(origin.x(), direction.x(), ix, step_x);
  double next_y = first_boundary(origin.y(), direction.y(), iy, step_y);
  const double delta_x = direction.x() == 0 ? kInf : size / std::abs(direction.x());
  const double delta_y = direction.y() == 0 ? kInf : size / std::abs(direction.y());
  double t = 0;
  while (t <= t_max) {
    const double t_exit = std::min(next_x, next_y);
    if (!visit(ix, iy, t, t_exit)) return;
    if (t_exit == kInf) return;
    t = t_exit;
    if (next_x < next_y) {
      ix += step_x;
      next_x += delta_x;
    } else {
      iy += step_y;
      next_y += delta_y;
    }
  }
}

}  // namespace lineloc::sim
