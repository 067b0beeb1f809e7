#include "drivers/biclops/units.hpp"

#include <cmath>
#include <limits>

namespace lineloc::drivers::biclops {

namespace {

int32_t saturate(double v) {
  constexpr double kMax = std::numeric_limits<int32_t>::max(), kMin = std::numeric_limits<int32_t>::min();
  if (!(v == v)) return 0;  // NaN
  return static_cast<int32_t>(std::lround(v < kMin ? kMin : (v > kMax ? kMax : v)));
}

}  // namespace

int32_t deg_to_counts(double deg) { return saturate(deg * kCountsPerDeg); }
double counts_to_deg(int32_t counts) { return counts / kCountsPerDeg; }

int32_t velocity_register(double deg_per_s) {
  return saturate(std::fabs(deg_per_s) * kCountsPerDeg * kServoCycleS * 65536.0);
}
int32_t acceleration_register(double deg_per_s2) {
  return saturate(std::fabs(deg_per_s2) * kCountsPerDeg * kServoCycleS * kServoCycleS * 65536.0);
}
double register_to_counts_per_s(int32_t reg) { return reg / 65536.0 / kServoCycleS; }
double register_to_counts_per_s2(int32_t reg) { return reg / 65536.0 / (kServoCycleS * kServoCycleS); }

bool SoftLimits::contains(Axis axis, double deg) const {
  if (!std::isfinite(deg)) return false;
  return axis == Axis::kPan ? deg >= pan_min_deg && deg <= pan_max_deg
                            : deg >= tilt_min_deg && deg <= tilt_max_deg;
}

}  // namespace lineloc::drivers::biclops
