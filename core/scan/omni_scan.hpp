// An omnidirectional scan: the stereo points of the six views of one standing stop, in the robot base frame
// (x forward, y left, z up, metres), each with the classifier's probability that it lies on a building.
// This is exactly what a session's PLY holds (DESIGN.md §5).
#pragma once

#include <vector>

namespace lineloc {

struct ScanPoint {
  float x = 0;
  float y = 0;
  float z = 0;
  float building = 1.0f;  // [0,1]; 1 when no classifier ran
};

struct OmniScan {
  double t = 0;  // seconds (unix time in sessions)
  std::vector<ScanPoint> points;
};

}  // namespace lineloc
