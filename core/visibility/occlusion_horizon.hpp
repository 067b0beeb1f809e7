// Internal to the visibility sweep (not a public API): a coarse, conservative record of what is already
// hidden, used to drop wall pieces before the sweep.
//
// For each of 256 angular bins it keeps a distance beyond which everything in the bin is behind a piece
// already taken into the sweep (one that spans the whole bin). A piece lying beyond that distance in
// every bin it touches is hidden, and cannot hide anything visible either (whatever is behind it is
// behind the nearer piece too), so leaving it out changes no result. Walls are offered nearest first,
// which makes this effective in dense maps where most walls in range stand behind the first row.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace lineloc::sweep {

class OcclusionHorizon {
 public:
  void reset() { beyond_.fill(std::numeric_limits<double>::infinity()); }

  // True when everything at distance >= min_distance between the pseudo-angles start < end is hidden.
  bool hides(double start, double end, double min_distance) const {
    const int lo = bin_floor(position(start) - kMargin), hi = bin_floor(position(end) + kMargin);
    for (int b = lo; b <= hi; ++b)
      if (!(beyond_[b] < min_distance)) return false;
    return true;
  }

  // Takes in a piece spanning the pseudo-angles [start, end] whose points all lie within max_distance.
  void add(double start, double end, double max_distance) {
    const double d = max_distance * (1 + 1e-12) + 1e-12;  // rounding margin: never claim too much
    const int lo = bin_floor(std::ceil(position(start) + kMargin)),
              hi = bin_floor(position(end) - kMargin) - 1;
    for (int b = lo; b <= hi; ++b) beyond_[b] = std::min(beyond_[b], d);  // the bins wholly inside
  }

 private:
  static constexpr int kBins = 256;
  static constexpr double kMargin = 1e-9;  // in bins; far above the pseudo-angles' rounding

  static double position(double angle) { return (angle + 2.0) * (kBins / 4.0); }  // (-2, 2] -> (0, 256]
  static int bin_floor(double x) { return std::clamp(static_cast<int>(std::floor(x)), 0, kBins - 1); }

  std::array<double, kBins> beyond_{};
};

}  // namespace lineloc::sweep
