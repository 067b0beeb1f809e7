// Online correction of badly drawn buildings. A map drawn by hand or taken from OpenStreetMap has
// buildings a metre or two off, and the likelihood field pulls the pose towards them: where one such
// building fills the view (the one beside the robot, a lone wall) the estimate crosses the metre line,
// however well the filter tracks elsewhere. But the robot usually sees that building first from farther
// off, beside others that are drawn well, and there its samples sit off the drawn walls by the building's
// own error while the pose is held by the rest.
//
// At every trusted scan this solves, in least squares, for a translation of the pose and one of each
// building in view (the samples matched to their nearest wall, each wall constraining its normal only),
// under a prior on each building's offset (zero with a heavy tail, plus what it has learnt so far) and on
// the pose (the estimate's covariance, widened to at least pose_sigma). One building's offset is thus told
// apart from the pose's error by the other buildings in view; a building seen alone is only trusted as far as
// the priors allow. The per-building result is kept as a Gaussian (information form) and the building is
// moved in the corrected map once its offset has changed by apply_step; the caller rebuilds the field
// where it moved. Like SLAM with the map as prior, restricted to one 2D translation per building.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "core/common/result.hpp"
#include "core/geometry/types.hpp"
#include "core/likelihood/scan_samples.hpp"
#include "core/map/line_map.hpp"
#include "core/map/segment_index.hpp"

namespace lineloc {

struct MapCorrectionOptions {
  bool enabled = true;              // on by default since session 21 (BENCHMARKS.md)
  double prior_sigma = 0.3;         // metres: how far a building is drawn off, a priori...
  double prior_tail = 0.5;          // ...with a Cauchy tail of this scale (a few are metres off)
  double scan_sigma = 0.3;          // metres: the best one scan tells one building's offset (its samples
                                    // share the range and pose errors, so they are not independent)
  double min_sigma = 0.1;           // metres: the learnt offset is never trusted beyond this
  double pose_sigma = 1.0;          // metres: the pose prior is never narrower than this (the estimate
                                    // is what the badly drawn buildings bias)
  double max_position_sigma = 0.5;  // metres: scans whose estimate is less sure than this teach nothing
  double match_distance = 2.0;      // metres: a sample this close to a (corrected) wall belongs to it
  double max_offset = 3.0;          // metres: offsets are clamped to this
  double min_weight = 5.0;          // sample weight a building needs in one scan to be measured
  double apply_step = 0.1;          // metres: offset change that moves the building in the corrected map
};

Status validate(const MapCorrectionOptions& options);

class MapCorrection {
 public:
  static Result<MapCorrection> build(const LineMap& map, const MapCorrectionOptions& options);

  // Learns from `samples` (robot frame) placed at `pose`, whose position covariance is `position_cov`;
  // `sigma_of` gives a sample's range error in metres. Moves the buildings whose offset changed by
  // apply_step in corrected() and returns the world boxes they covered before and after (empty when
  // nothing moved).
  std::vector<Box2> learn(const ScanSamples& samples, const Pose2& pose, const Eigen::Matrix2d& position_cov,
                          const std::function<double(const ScanSample&)>& sigma_of);

  // Starts a new track: what is learnt from here on can be taken back by revert().
  void mark();
  // Takes back everything learnt since the last mark() (the track it was learnt on is in doubt: a track
  // on the wrong place would otherwise draw the map after that place and make it fit better still).
  // Returns the world boxes whose buildings moved back.
  std::vector<Box2> revert();

  const LineMap& corrected() const { return corrected_; }
  // The offset polygon i is moved by in corrected(), and what has been learnt (moved or not).
  Vec2 applied(std::size_t polygon) const { return state_[polygon].applied; }
  Vec2 learnt(std::size_t polygon) const;
  int buildings_moved() const { return moved_count_; }

 private:
  struct BuildingState {
    Eigen::Matrix2d information = Eigen::Matrix2d::Zero();  // what the scans said, without the prior
    Eigen::Vector2d eta = Eigen::Vector2d::Zero();          // ...and its information vector
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();         // the last solve's offset
    Vec2 applied = Vec2::Zero();
  };

  MapCorrectionOptions options_;
  LineMap original_;
  LineMap corrected_;
  SegmentIndex index_;                // the original map's walls
  std::vector<std::uint32_t> owner_;  // per wall: its polygon, or LineMap::kFreeWall
  std::vector<BuildingState> state_;  // per polygon
  // Per polygon touched since mark(): its state before (in the order touched).
  std::vector<std::pair<std::uint32_t, BuildingState>> journal_;
  std::vector<bool> in_journal_;
  // corrected_ follows state_[building].applied, which was `before`; returns the box it covered then and now.
  Box2 move_to_applied(std::uint32_t building, const Vec2& before);
  int moved_count_ = 0;  // polygons whose applied offset is not zero
};

}  // namespace lineloc
