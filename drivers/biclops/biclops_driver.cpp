#include "drivers/biclops/biclops_driver.hpp"

#include <cmath>
#include <cstdio>

namespace lineloc::drivers::biclops {

namespace {

constexpr std::array<Axis, kAxisCount> kAxes{Axis::kPan, Axis::kTilt};
constexpr uint16_t kBothAxes = axis_mask(Axis::kPan) | axis_mask(Axis::kTilt);

}  // namespace

Status check_options(const BiclopsOptions& o) {
  if (Status st = check_link_options(o.link); !st) return st;
  const SoftLimits& l = o.limits;
  if (!(l.pan_min_deg < l.pan_max_deg && l.pan_min_deg >= -360 && l.pan_max_deg <= 360))
    return Error{"biclops: pan limits must satisfy -360 <= min < max <= 360"};
  if (!(l.tilt_min_deg < l.tilt_max_deg && l.tilt_min_deg >= -90 && l.tilt_max_deg <= 90))
    return Error{"biclops: tilt limits must satisfy -90 <= min < max <= 90"};
  if (!(o.velocity_deg_s > 0 && o.velocity_deg_s <= 1000 && o.homing_velocity_deg_s > 0 &&
        o.homing_velocity_deg_s <= 1000 && o.acceleration_deg_s2 > 0 && o.acceleration_deg_s2 <= 100000))
    return Error{"biclops: velocity and acceleration must be positive (and sane)"};
  if (!(o.settle_s >= 0 && o.poll_interval_s > 0 && o.motion_timeout_s > 0 && o.position_tolerance_deg > 0 &&
        o.move_attempts >= 1))
    return Error{"biclops: bad timing or tolerance settings"};
  if (!l.contains(Axis::kTilt, o.sweep_tilt_deg)) return Error{"biclops: sweep tilt outside the tilt limits"};
  for (double pan : kSweepPansDeg)
    if (!l.contains(Axis::kPan, pan))
      return Error{"biclops: the sweep needs pan -120..180 inside the limits"};
  return ok_status();
}

Status BiclopsDriver::configure(const BiclopsOptions& options) {
  if (lifecycle_.load() == Lifecycle::kRunning) return Error{"biclops: stop before configuring again"};
  if (Status st = check_options(options); !st) return st;
  o_ = options;
  link_.emplace(o_.link);
  homed_ = false;
  lifecycle_.store(Lifecycle::kConfigured);
  return ok_status();
}

Status BiclopsDriver::start() {
  const Lifecycle state = lifecycle_.load();
  if (state == Lifecycle::kUnconfigured) return Error{"biclops: configure before start"};
  if (state == Lifecycle::kRunning) return ok_status();
  if (Status st = link_->open(); !st) return st;
  lifecycle_.store(Lifecycle::kRunning);
  Result<Reply> v = req(Axis::kPan, Opcode::kGetVersion);
  if (!v) {
    stop();
    return v.error();
  }
  version_ = static_cast<uint32_t>(v->value32());
  for (Axis a : kAxes) {
    Status st = set16(a, Opcode::kSetMotorMode, 1);
    if (st) st = set16(a, Opcode::kSetProfileMode, kProfileTrapezoidal);
    if (st) st = set_profile(a, o_.velocity_deg_s);
    if (!st) {
      stop();
      return st;
    }
  }
  return ok_status();
}

void BiclopsDriver::stop() {
  if (!link_) return;
  link_->cancel();
  link_->close();
  homed_ = false;  // a new connection cannot trust the old zero without homing again
  if (lifecycle_.load() != Lifecycle::kUnconfigured) lifecycle_.store(Lifecycle::kStopped);
}

const DriverCounters& BiclopsDriver::counters() const { return link_ ? link_->counters() : no_counters_; }

std::string BiclopsDriver::health_json(int64_t now_ns) const {
  return drivers::health_json("biclops", lifecycle(), health(), counters(), now_ns);
}

Status BiclopsDriver::require_running() const {
  if (lifecycle_.load() != Lifecycle::kRunning) return Error{"biclops: not running (start it first)"};
  return ok_status();
}

Result<Reply> BiclopsDriver::req(Axis axis, Opcode op, std::span<const uint16_t> words) {
  return link_->request(axis, op, words);
}

Status BiclopsDriver::set32(Axis axis, Opcode op, int32_t value) {
  const std::array<uint16_t, 2> w = split32(value);
  Result<Reply> r = req(axis, op, w);
  return r ? ok_status() : Status(r.error());
}

Status BiclopsDriver::set16(Axis axis, Opcode op, uint16_t value) {
  const std::array<uint16_t, 1> w{value};
  Result<Reply> r = req(axis, op, w);
  return r ? ok_status() : Status(r.error());
}

Status BiclopsDriver::set_profile(Axis axis, double velocity_deg_s) {
  Status st = set32(axis, Opcode::kSetVelocity, velocity_register(velocity_deg_s));
  if (st) st = set32(axis, Opcode::kSetAcceleration, acceleration_register(o_.acceleration_deg_s2));
  if (st) st = set32(axis, Opcode::kSetDeceleration, acceleration_register(o_.acceleration_deg_s2));
  return st;
}

Result<int32_t> BiclopsDriver::actual_counts(Axis axis) {
  Result<Reply> r = req(axis, Opcode::kGetActualPosition);
  if (!r) return r.error();
  return r->value32();
}

Result<int32_t> BiclopsDriver::stable_counts(Axis axis) {
  // Two equal readings in a row: an 8-bit checksum lets one garbled reply in 256 through, and the zero must
  // not be set from one of those.
  Result<int32_t> prev = actual_counts(axis);
  for (int i = 0; i < 5 && prev; ++i) {
    Result<int32_t> next = actual_counts(axis);
    if (!next) return next;
    if (std::abs(*next - *prev) <= 1) return next;
    prev = next;
  }
  if (!prev) return prev;
  return Error{"biclops: position readback does not settle"};
}

Result<std::array<uint16_t, kAxisCount>> BiclopsDriver::wait_events(uint16_t mask, uint16_t bits,
                                                                    uint16_t despite) {
  std::array<uint16_t, kAxisCount> seen{};
  uint16_t pending = mask;
  const int64_t deadline = monotonic_ns() + static_cast<int64_t>(o_.motion_timeout_s * 1e9);
  while (pending != 0) {
    for (Axis a : kAxes) {
      if (!(pending & axis_mask(a))) continue;
      Result<Reply> r = req(a, Opcode::kGetEventStatus);
      if (!r) return r.error();
      seen[static_cast<int>(a)] = r->value16();
      if ((r->value16() & event::kFailures) && !(r->value16() & despite)) {
        char msg[96];
        std::snprintf(msg, sizeof msg, "biclops: %s axis stopped by a limit or motion error (events 0x%02x)",
                      a == Axis::kPan ? "pan" : "tilt", r->value16());
        return Error{msg};
      }
      if (r->value16() & bits) pending &= static_cast<uint16_t>(~axis_mask(a));
    }
    if (pending == 0) break;
    if (monotonic_ns() > deadline) return Error{"biclops: motion did not complete in time"};
    sleep_for_s(o_.poll_interval_s);
  }
  return seen;
}

Result<PanTilt> BiclopsDriver::move_once(const std::array<int32_t, kAxisCount>& counts) {
  for (Axis a : kAxes) {
    if (Status st = set32(a, Opcode::kSetPosition, counts[static_cast<int>(a)]); !st) return st.error();
    // ResetEventStatus clears the bits that are 0 in its mask: forget the last move's completion and limits.
    const auto keep = static_cast<uint16_t>(~(event::kMotionComplete | event::kFailures));
    if (Status st = set16(a, Opcode::kResetEventStatus, keep); !st) return st.error();
  }
  if (Status st = set16(Axis::kPan, Opcode::kMultiUpdate, kBothAxes); !st) return st.error();
  if (auto ev = wait_events(kBothAxes, event::kMotionComplete); !ev) return ev.error();
  sleep_for_s(o_.settle_s);
  return position();
}

Result<PanTilt> BiclopsDriver::move_to(PanTilt target) {
  if (Status st = require_running(); !st) return st.error();
  if (!homed_) return Error{"biclops: not homed (home first: the encoders' zero is unknown until then)"};
  if (!o_.limits.contains(Axis::kPan, target.pan_deg) || !o_.limits.contains(Axis::kTilt, target.tilt_deg)) {
    char msg[160];
    std::snprintf(msg, sizeof msg, "biclops: target pan %.2f tilt %.2f deg is outside the soft limits",
                  target.pan_deg, target.tilt_deg);
    return Error{msg};
  }
  const std::array<int32_t, kAxisCount> counts{deg_to_counts(target.pan_deg), deg_to_counts(target.tilt_deg)};
  for (int attempt = 0; attempt < o_.move_attempts; ++attempt) {
    Result<PanTilt> last = move_once(counts);
    if (!last) return last;
    if (std::fabs(last->pan_deg - target.pan_deg) <= o_.position_tolerance_deg &&
        std::fabs(last->tilt_deg - target.tilt_deg) <= o_.position_tolerance_deg)
      return last;
  }
  return Error{"biclops: the head did not reach the target within tolerance"};
}

Result<PanTilt> BiclopsDriver::position() {
  if (Status st = require_running(); !st) return st.error();
  Result<int32_t> pan = actual_counts(Axis::kPan);
  if (!pan) return pan.error();
  Result<int32_t> tilt = actual_counts(Axis::kTilt);
  if (!tilt) return tilt.error();
  return PanTilt{counts_to_deg(*pan), counts_to_deg(*tilt)};
}

Result<std::array<PanTilt, 6>> BiclopsDriver::sweep(const StopCallback& at_stop) {
  std::array<PanTilt, 6> stops{};
  for (std::size_t i = 0; i < kSweepPansDeg.size(); ++i) {
    Result<PanTilt> at = move_to({kSweepPansDeg[i], o_.sweep_tilt_deg});
    if (!at) return Error{"sweep stop " + std::to_string(i + 1) + " of 6: " + at.error().message};
    stops[i] = *at;
    if (at_stop) at_stop(static_cast<int>(i), *at);
  }
  return stops;
}

}  // namespace lineloc::drivers::biclops
