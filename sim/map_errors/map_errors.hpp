// The map the localizer is given differs from the world, as a hand-drawn or OpenStreetMap map differs from
// the real campus: every building (and free wall) is shifted and rotated a little about its centroid, and
// some are missing altogether.
#pragma once

#include <vector>

#include "core/common/result.hpp"
#include "core/map/line_map.hpp"
#include "sim/common/random_streams.hpp"

namespace lineloc::sim {

struct MapErrorOptions {
  double max_shift = 1.5;          // metres, uniform over the disc
  double max_rotation_deg = 2.0;   // uniform in [-r, r]
  double missing_fraction = 0.05;  // of the buildings, and of the free walls (rounded to whole ones)
};

struct FeatureError {
  Vec2 shift = Vec2::Zero();
  double rotation = 0;  // radians, about `pivot`
  Vec2 pivot = Vec2::Zero();
  bool missing = false;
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
