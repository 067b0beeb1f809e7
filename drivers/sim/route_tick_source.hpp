// Wheel-tick frames for a simulated route: the cumulative tick counters a CAN odometry device would send
// while the robot drives the route of lineloc::sim::drive_run (its wheel encoders measure the travel with
// the simulator's scale errors and noise), one frame per simulator step (kSimStep, 100 Hz).
#pragma once

#include <cstdint>
#include <vector>

#include "core/common/result.hpp"
#include "core/map/line_map.hpp"
#include "drivers/can_odometry/can_odometry_config.hpp"
#include "drivers/sim/can_frame_source.hpp"
#include "sim/session/drive_run.hpp"

namespace lineloc::drivers::sim {

// A drive through a world built from `map` (no trees): `scans` stops `spacing` metres apart, standing
// `stand_time` seconds at each. Seeded like lineloc::sim::drive_run.
Result<lineloc::sim::DrivenRun> drive_route(const LineMap& map, int scans, double spacing, double stand_time,
                                            uint64_t seed);

// A 3 x 3 grid of 30 x 20 m blocks with 15 m streets: a small town to drive through without a map file.
LineMap block_town();

class RouteTickSource : public CanFrameSource {
 public:
  // Frame 0 carries the counters at the start (`start_left`, `start_right`, so tests can start near a wrap);
  // frame k those after step k. Counts are rounded from the cumulative travel, so no rounding error builds
  // up.
  RouteTickSource(const lineloc::sim::DrivenRun& run, const CanOdometryConfig& config, int64_t start_left = 0,
                  int64_t start_right = 0);
  bool next(can_frame& frame) override;

 private:
  std::vector<lineloc::sim::WheelOdometry::Travel> steps_;
  CanFrameLayout layout_;
  double tpm_left_, tpm_right_;
  int64_t start_left_, start_right_;
  std::size_t index_ = 0;        // frames sent so far
  double left_ = 0, right_ = 0;  // cumulative travel, metres
};

}  // namespace lineloc::drivers::sim
