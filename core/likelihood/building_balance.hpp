// One badly drawn building must not outvote the well drawn ones around it. The likelihood field treats
// every sample as independent, but a building's drawing error moves all of its walls together: the
// hundreds of samples on the wall beside the robot repeat one piece of evidence about where that building
// was drawn, and their sharp, near Gaussians outweigh buildings farther off. With one drawing error of
// sigma b per building, a building whose samples carry information I (sum of weight / sigma^2) can tell
// the pose at most I / (1 + I b^2): about 1 / b^2 however many samples it holds. This rescales each
// building's samples by 1 / (1 + I b^2), and then all matched samples by one factor so that their total
// weight (and the scan's evidence) is unchanged: the weight moves from buildings that are seen in detail
// to those seen in less, so each building in view pulls the pose about as hard as the others.
//
// Which building a sample belongs to is decided at one pose (the filter's predicted estimate): the nearest
// map wall within match_distance. Samples near no wall (trees, missing buildings) keep their weight.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/common/result.hpp"
#include "core/geometry/types.hpp"
#include "core/likelihood/scan_samples.hpp"
#include "core/map/line_map.hpp"
#include "core/map/segment_index.hpp"

namespace lineloc {

struct BuildingBalanceOptions {
  bool enabled = false;
  double building_sigma = 0.3;  // metres: how far one building's outline may be off as a whole
  double match_distance = 2.0;  // metres: a sample this close to a wall belongs to that wall's building
};

Status validate(const BuildingBalanceOptions& options);

class BuildingBalance {
 public:
  static Result<BuildingBalance> build(const LineMap& map, const BuildingBalanceOptions& options);

  // Rescales the weights of `samples` (robot frame) placed at `pose`; `sigma_of` gives a sample's
  // likelihood width in metres. Returns how many buildings the samples were matched to.
  int apply(ScanSamples& samples, const Pose2& pose,
            const std::function<double(const ScanSample&)>& sigma_of) const;

 private:
  BuildingBalanceOptions options_;
  SegmentIndex index_;
  std::vector<std::uint32_t> owner_;  // per wall: its polygon (free segments are their own owners)
};

}  // namespace lineloc
