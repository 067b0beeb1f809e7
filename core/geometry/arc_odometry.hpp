// Differential-drive dead reckoning with the exact arc model: between two encoder readings each wheel is
// assumed to roll at constant speed, so the base moves on a circular arc (or a straight line, or turns in
// place). Shared by the simulator and the CAN odometry driver so both integrate identically.
#pragma once

#include "core/geometry/types.hpp"

namespace lineloc {

// Moves `pose` by the wheel travels `d_left`, `d_right` (metres, signed, forward positive) of wheels
// `track_width` metres apart (must be > 0). Exact for constant wheel speeds over the increment: the base
// follows the arc of length (d_left + d_right) / 2 and turns by (d_right - d_left) / track_width.
Pose2 integrate_arc(const Pose2& pose, double d_left, double d_right, double track_width);

}  // namespace lineloc
