// Plain reference geometry the simulator tests check their output with (deliberately not the code under
// test).
#pragma once

#include <algorithm>
#include <vector>

#include "core/geometry/types.hpp"

namespace lineloc::testing {

inline double distance_to_segment(const Vec2& p, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double t = std::clamp((p - s.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (s.a + t * e - p).norm();
}

// Even-odd rule.
inline bool inside_ring(const Vec2& p, const std::vector<Vec2>& ring) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 &a = ring[i], &b = ring[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      in = !in;
    }
  }
  return in;
}

}  // namespace lineloc::testing
