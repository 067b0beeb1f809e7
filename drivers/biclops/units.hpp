// Degrees <-> encoder counts, soft limits, and the Navigator's fixed-point profile registers. Pure.
#pragma once

#include <cstdint>

#include "drivers/biclops/protocol.hpp"

namespace lineloc::drivers::biclops {

constexpr double kCountsPerRev = 12000.0;
constexpr double kCountsPerDeg = kCountsPerRev / 360.0;  // ~33.3
// Profile registers are in counts per servo cycle (velocity) and per cycle squared (acceleration), 16.16
// fixed point. The cycle time is the chip's configured servo rate: assumed here, to be checked on hardware;
// the simulator uses the same constant so the two agree by construction.
constexpr double kServoCycleS = 0.001;

int32_t deg_to_counts(double deg);
double counts_to_deg(int32_t counts);
// Velocity in deg/s and acceleration in deg/s^2 as register values (positive, saturated to int32).
int32_t velocity_register(double deg_per_s);
int32_t acceleration_register(double deg_per_s2);
// The inverse, in counts/s and counts/s^2, for the simulator's dynamics.
double register_to_counts_per_s(int32_t reg);
double register_to_counts_per_s2(int32_t reg);

struct SoftLimits {
  double pan_min_deg = -180, pan_max_deg = 180;
  double tilt_min_deg = -60, tilt_max_deg = 60;
  bool contains(Axis axis, double deg) const;
};

struct PanTilt {
  double pan_deg = 0, tilt_deg = 0;
};

}  // namespace lineloc::drivers::biclops
