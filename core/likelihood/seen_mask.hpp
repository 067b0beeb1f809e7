// Where the current scan has building samples: a robot-frame bitmap, set within `radius` of every sample.
// Used to ask how much of the map wall a pose should see the scan confirms (likelihood.unseen_wall_cost):
// a yes/no per wall sample, so a far wall whose few points are sparse counts as seen as fully as a near
// dense one (the paper's smoothed local grid reads low there, which pulled poses away from far walls).
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry/types.hpp"
#include "core/likelihood/scan_samples.hpp"

namespace lineloc {

class SeenMask {
 public:
  SeenMask() = default;
  SeenMask(const ScanSamples& samples, double half_extent, double cell, double radius);

  // Share of the world-frame points (xs[i], ys[i]) that fall on set cells when the robot stands at `pose`;
  // 0 when there are none.
  double share_seen(const std::vector<float>& xs, const std::vector<float>& ys, const Pose2& pose) const;

 private:
  std::vector<uint8_t> bits_;
  int size_ = 0;
  float inv_cell_ = 1.0f;
  float centre_ = 0.0f;
};

}  // namespace lineloc
