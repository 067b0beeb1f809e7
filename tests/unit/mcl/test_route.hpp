// A route for the odometry calibrations' tests: 5 m legs with a 30 deg turn to the right and a 90 deg
// turn to the left every four legs, as true increments (each leg's chord turned by half its turn).
#pragma once

#include <cmath>
#include <vector>

#include "core/geometry/types.hpp"

namespace lineloc::test {

inline std::vector<Pose2> calibration_route(int legs) {
  std::vector<Pose2> out;
  for (int i = 0; i < legs; ++i) {
    const double turn = (i % 4 == 3) ? deg2rad(90.0) : (i % 4 == 1 ? deg2rad(-30.0) : 0.0);
    out.push_back({5.0 * std::cos(0.5 * turn), 5.0 * std::sin(0.5 * turn), turn});
  }
  return out;
}

}  // namespace lineloc::test
