// An omnidirectional scan: the stereo points of the six views of one standing stop, in the robot base frame
// (x forward, y left, z up, metres), each with the classifier's probability that it lies on a building and,
// when the scan comes from stereo, its depth uncertainty. A session's PLY holds x, y, z and building
// (DESIGN.md §5); range_sigma is not stored there, so points read back from a PLY carry 0 (unknown).
#pragma once

#include <vector>

namespace lineloc {

struct ScanPoint {
  float x = 0;
  float y = 0;
  float z = 0;
  float building = 1.0f;  // [0,1]; 1 when no classifier ran
  // Standard deviation of the point's depth, metres (Z^2 sigma_d / (f B) with the f and B the disparity was
  // measured at); 0 = unknown: the sensor models then assume their own range-error model.
  float range_sigma = 0.0f;
};

struct OmniScan {
  double t = 0;  // seconds (unix time in sessions)
  std::vector<ScanPoint> points;
};

}  // namespace lineloc
