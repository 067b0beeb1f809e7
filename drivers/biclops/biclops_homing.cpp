// Host-driven homing (DESIGN.md §3). The home switch is a half-range flag, so GetSignalStatus says on which
// side of the home edge the axis is; the axis moves toward the edge with the capture source on the home
// switch, the chip latches the encoder count at the edge (event CaptureReceived), the axis returns to that
// count, and AdjustActualPosition shifts the encoder so the edge reads 0.
#include <cmath>

#include "drivers/biclops/biclops_driver.hpp"

namespace lineloc::drivers::biclops {

namespace {

constexpr uint16_t kFailureEvents = event::kMotionError | event::kPositiveLimit | event::kNegativeLimit;
constexpr int32_t kZeroToleranceCounts = 2;

}  // namespace

Result<HomingResult> BiclopsDriver::home() {
  if (Status st = require_running(); !st) return st.error();
  homed_ = false;
  HomingResult out;
  // Tilt first: the camera comes level before the long pan search.
  for (Axis a : {Axis::kTilt, Axis::kPan}) {
    Result<int32_t> edge = home_axis(a);
    if (!edge)
      return Error{std::string("homing ") + (a == Axis::kPan ? "pan" : "tilt") + ": " + edge.error().message};
    out.home_counts[static_cast<int>(a)] = *edge;
  }
  homed_ = true;
  Result<PanTilt> at = position();
  if (!at) return at.error();
  out.position = *at;
  return out;
}

Result<int32_t> BiclopsDriver::home_axis(Axis axis) {
  const uint16_t mask = axis_mask(axis);
  if (Status st = set16(axis, Opcode::kSetCaptureSource, static_cast<uint16_t>(CaptureSource::kHome)); !st)
    return st.error();
  if (Result<Reply> rearm = req(axis, Opcode::kGetCaptureValue); !rearm) return rearm.error();
  const auto clear_motion = static_cast<uint16_t>(~(event::kMotionComplete | kFailureEvents));
  const auto clear_all = static_cast<uint16_t>(clear_motion & ~event::kCaptureReceived);
  if (Status st = set16(axis, Opcode::kResetEventStatus, clear_all); !st) return st.error();
  Result<Reply> signals = req(axis, Opcode::kGetSignalStatus);
  if (!signals) return signals.error();
  const bool above_home = (signals->value16() & signal::kHome) != 0;
  if (Status st = set_profile(axis, o_.homing_velocity_deg_s); !st) return st.error();
  Result<int32_t> start = actual_counts(axis);
  if (!start) return start;

  // Search: more than the whole travel toward the edge; the capture comes first.
  const SoftLimits& l = o_.limits;
  const double travel_deg =
      axis == Axis::kPan ? l.pan_max_deg - l.pan_min_deg : l.tilt_max_deg - l.tilt_min_deg;
  const int32_t search = deg_to_counts(travel_deg + 10);
  if (Status st = set32(axis, Opcode::kSetPosition, *start + (above_home ? -search : search)); !st)
    return st.error();
  if (Result<Reply> u = req(axis, Opcode::kUpdate); !u) return u.error();
  auto ev = wait_events(mask, event::kCaptureReceived | event::kMotionComplete);
  if (!ev) return ev.error();
  if (!((*ev)[static_cast<int>(axis)] & event::kCaptureReceived))
    return Error{"the home switch never changed state over the whole travel"};
  Result<Reply> captured = req(axis, Opcode::kGetCaptureValue);
  if (!captured) return captured.error();
  const int32_t edge = captured->value32();

  // Back to the edge and stand still there, so the re-zeroing is exact.
  if (Status st = set16(axis, Opcode::kResetEventStatus, clear_motion); !st) return st.error();
  if (Status st = set32(axis, Opcode::kSetPosition, edge); !st) return st.error();
  if (Result<Reply> u = req(axis, Opcode::kUpdate); !u) return u.error();
  if (auto done = wait_events(mask, event::kMotionComplete); !done) return done.error();
  sleep_for_s(o_.settle_s);
  if (Status st = zero_at(axis, edge); !st) return st.error();
  if (Status st = set_profile(axis, o_.velocity_deg_s); !st) return st.error();
  return edge;
}

Status BiclopsDriver::zero_at(Axis axis, int32_t home_counts) {
  Result<int32_t> before = stable_counts(axis);
  if (!before) return before.error();
  const int32_t expected = *before - home_counts;
  if (Status st = set32(axis, Opcode::kAdjustActualPosition, -home_counts); !st) return st;
  // AdjustActualPosition is relative: a retry after a lost reply applies it twice. Measure and undo that.
  for (int i = 0; i < 3; ++i) {
    Result<int32_t> after = stable_counts(axis);
    if (!after) return after.error();
    const int32_t off = *after - expected;
    if (std::abs(off) <= kZeroToleranceCounts) return ok_status();
    if (Status st = set32(axis, Opcode::kAdjustActualPosition, -off); !st) return st;
  }
  return Error{"AdjustActualPosition did not take effect"};
}

}  // namespace lineloc::drivers::biclops
