// Resampling that keeps the posterior's minority modes alive. Plain resampling gives a mode as many
// particles as its share of the weight: a place that fits the first scan of a global start a few nats
// worse than the best keeps a handful of copies, too few to find its own optimum, and is gone a scan or
// two later, even when the scans after would have favoured it (the true place of a global start, lost at
// scan 1 and found again by recovery at scan 19). With a floor, every mode that holds at least min_share of
// the weight (the max_modes best) is drawn with at least `floor` particles, each weighted so that the
// mode's share is what it was: the posterior is unchanged, only its representation is richer (in the
// spirit of the clustered particle filter, Milstein et al. 2002).
#pragma once

#include <random>
#include <vector>

#include "core/common/result.hpp"
#include "core/mcl/particle_set.hpp"

namespace lineloc {

struct ModeFloorOptions {
  int floor = 50;           // particles a minority mode keeps at least; 0 resamples plainly
  double min_share = 1e-4;  // modes below this share of the weight are left to plain resampling
  int max_modes = 8;        // at most this many modes (the best) are floored
  double cell = 1.0;        // metres: particles in touching cells of this size form one mode
};

Status validate(const ModeFloorOptions& options);

struct Resampled {
  std::vector<int> indices;         // particles drawn, by index into the input
  std::vector<double> log_weights;  // their unnormalized log weights (all equal without floored modes)
};

// Draws `count` particles from `particles` under normalized `weights`: low-variance resampling within
// each floored mode and over the rest. Floored modes take at most half of `count`.
Resampled resample_keeping_modes(const ParticleSet& particles, const std::vector<double>& weights, int count,
                                 const ModeFloorOptions& options, std::mt19937_64& rng);

}  // namespace lineloc
