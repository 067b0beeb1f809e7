// The map the localizer is given differs from the world, as a hand-drawn or OpenStreetMap map differs from
// the real campus: every building (and free wall) carries a small drawing error (shifted and rotated about
// its centroid), a share of them is badly drawn (shifted up to a couple of metres, rotated up to a couple of
// degrees), and some are missing altogether. Traced maps are mostly right with a few bad outlines, rather
// than every outline equally wrong; the localizer has to notice and discount the bad ones.
#pragma once

#include <vector>

#include "core/common/result.hpp"
#include "core/map/line_map.hpp"
#include "sim/common/random_streams.hpp"

namespace lineloc::sim {

struct MapErrorOptions {
  double drawing_sigma = 0.2;  // metres per axis: every feature's Gaussian shift (clipped to max_shift)
  double drawing_rotation_deg = 0.3;   // sigma of every feature's rotation (clipped to max_rotation_deg)
  double badly_drawn_fraction = 0.05;  // features whose error is drawn from the large ranges below instead
  double max_shift = 2.0;              // metres: badly drawn features are shifted uniformly over this disc
  double max_rotation_deg = 2.0;       // badly drawn features are rotated uniformly in [-r, r]
  double missing_fraction = 0.05;      // of the buildings, and of the free walls (rounded to whole ones)
};

struct FeatureError {
  Vec2 shift = Vec2::Zero();
  double rotation = 0;  // radians, about `pivot`
  Vec2 pivot = Vec2::Zero();
  bool missing = false;
  bool badly_drawn = false;
};

struct MapErrorReport {
  std::vector<FeatureError> polygons;  // one per polygon of the true map
  std::vector<FeatureError> segments;  // one per free segment
};

Status check_map_error_options(const MapErrorOptions& options);

// `truth` keeps its origin, ids and heights (only what the source map had: the simulator's own random
// heights are not the localizer's business).
LineMap perturb_map(const LineMap& truth, const MapErrorOptions& options, Rng& rng,
                    MapErrorReport* report = nullptr);

// The area centroid of a ring (its vertex mean when the area vanishes).
Vec2 ring_centroid(const std::vector<Vec2>& ring);

}  // namespace lineloc::sim
