// A small synthetic city (irregular blocks, so no two places look alike) and an ideal scan of it, for
// sensor-model and filter tests that must not depend on the simulator.
#pragma once

#include <random>

#include "core/map/line_map.hpp"
#include "core/scan/omni_scan.hpp"

namespace lineloc::testing {

inline LineMap synthetic_city() {
  LineMap map;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> size(6.0, 16.0);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double x0 = i * 25.0, y0 = j * 25.0, w = size(rng), h = size(rng);
      map.polygons.push_back({{{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}}, 10.0, ""});
    }
  }
  return map;
}

// Points every `step` metres along the walls within `range` of the pose (no occlusion), at two heights,
// expressed in the robot frame of `pose`.
inline OmniScan ideal_scan(const LineMap& map, const Pose2& pose, double range = 35.0, double step = 0.2) {
  OmniScan scan;
  const Pose2 inv = pose.inverse();
  for (const Segment& s : map.walls()) {
    const int n = std::max(1, static_cast<int>(s.length() / step));
    for (int k = 0; k <= n; ++k) {
      const Vec2 p = s.a + (s.b - s.a) * (static_cast<double>(k) / n);
      if ((p - pose.translation()).norm() > range) continue;
      const Vec2 r = inv.apply(p);
      for (float z : {1.5f, 4.0f})
        scan.points.push_back({static_cast<float>(r.x()), static_cast<float>(r.y()), z, 1.0f});
    }
  }
  // Ground points that the height band must remove.
  for (int k = 0; k < 200; ++k)
    scan.points.push_back({static_cast<float>(k % 20), static_cast<float>(k / 20), 0.0f, 0.1f});
  return scan;
}

}  // namespace lineloc::testing
