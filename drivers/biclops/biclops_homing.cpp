// Host-driven homing (DESIGN.md §3). The home switch is a half-range flag, so GetSignalStatus says on which
// side of the home edge the axis is; the axis moves toward the edge with the capture source on the home
// switch, the chip latches the encoder count at the edge (event CaptureReceived), a second slow crossing
// refines it, the axis returns to that count, and AdjustActualPosition shifts the encoder so the edge reads
// 0.
#include <algorithm>
#include <cmath>

#include "drivers/biclops/biclops_driver.hpp"

namespace lineloc::drivers::biclops {

namespace {

constexpr int32_t kZeroToleranceCounts = 2;
constexpr double kFineBackoffDeg = 2;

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

Status BiclopsDriver::move_axis_and_wait(Axis axis, int32_t counts) {
  const auto clear_motion = static_cast<uint16_t>(~(event::kMotionComplete | event::kFailures));
  if (Status st = set16(axis, Opcode::kResetEventStatus, clear_motion); !st) return st;
  if (Status st = set32(axis, Opcode::kSetPosition, counts); !st) return st;
  if (Result<Reply> u = req(axis, Opcode::kUpdate); !u) return u.error();
  if (auto done = wait_events(axis_mask(axis), event::kMotionComplete); !done) return done.error();
  return ok_status();
}

Result<int32_t> BiclopsDriver::capture_edge(Axis axis, int32_t toward_counts) {
  // Reading the capture register re-arms it; then forget any earlier CaptureReceived.
  if (Result<Reply> rearm = req(axis, Opcode::kGetCaptureValue); !rearm) return rearm.error();
  const auto clear =
      static_cast<uint16_t>(~(event::kMotionComplete | event::kCaptureReceived | event::kFailures));
  if (Status st = set16(axis, Opcode::kResetEventStatus, clear); !st) return st.error();
  if (Status st = set32(axis, Opcode::kSetPosition, toward_counts); !st) return st.error();
  if (Result<Reply> u = req(axis, Opcode::kUpdate); !u) return u.error();
  // The target lies beyond the travel (the zero is unknown): once the edge is latched, running on into the
  // limit switch is harmless, and the next move clears the limit event.
  auto ev =
      wait_events(axis_mask(axis), event::kCaptureReceived | event::kMotionComplete, event::kCaptureReceived);
  if (!ev) return ev.error();
  if (!((*ev)[static_cast<int>(axis)] & event::kCaptureReceived))
    return Error{"the home switch did not change state where it was expected"};
  Result<Reply> captured = req(axis, Opcode::kGetCaptureValue);
  if (!captured) return captured.error();
  return captured->value32();
}

Result<int32_t> BiclopsDriver::home_axis(Axis axis) {
  if (Status st = set16(axis, Opcode::kSetCaptureSource, static_cast<uint16_t>(CaptureSource::kHome)); !st)
    return st.error();
  Result<Reply> signals = req(axis, Opcode::kGetSignalStatus);
  if (!signals) return signals.error();
  const int32_t dir = (signals->value16() & signal::kHome) != 0 ? -1 : 1;  // toward the edge
  Result<int32_t> start = actual_counts(axis);
  if (!start) return start;

  // Coarse: more than the whole travel toward the edge at homing speed; the capture comes first.
  const SoftLimits& l = o_.limits;
  const double travel_deg =
      axis == Axis::kPan ? l.pan_max_deg - l.pan_min_deg : l.tilt_max_deg - l.tilt_min_deg;
  if (Status st = set_profile(axis, o_.homing_velocity_deg_s); !st) return st.error();
  Result<int32_t> coarse = capture_edge(axis, *start + dir * deg_to_counts(travel_deg + 10));
  if (!coarse) return coarse;
  // Fine: back off to the side we came from and cross again slowly. The chip latches once per servo cycle,
  // so the edge is known to (crossing speed x cycle): 0.18 deg at 180 deg/s, 0.02 deg at a tenth of it.
  const int32_t backoff = deg_to_counts(kFineBackoffDeg);
  if (Status st = move_axis_and_wait(axis, *coarse - dir * backoff); !st) return st.error();
  if (Status st = set_profile(axis, std::max(1.0, o_.homing_velocity_deg_s / 10)); !st) return st.error();
  Result<int32_t> edge = capture_edge(axis, *coarse + dir * backoff);
  if (!edge) return edge;

  // Back to the edge and stand still there, so the re-zeroing is exact.
  if (Status st = move_axis_and_wait(axis, *edge); !st) return st.error();
  sleep_for_s(o_.settle_s);
  if (Status st = zero_at(axis, *edge); !st) return st.error();
  if (Status st = set_profile(axis, o_.velocity_deg_s); !st) return st.error();
  return *edge;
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
