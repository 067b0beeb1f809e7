#include "drivers/sim/biclops_sim_axis.hpp"

#include <algorithm>
#include <cmath>

#include "drivers/biclops/units.hpp"

namespace lineloc::drivers::sim {

using biclops::kCountsPerDeg;

BiclopsSimAxis::BiclopsSimAxis(const SimAxisSpec& spec)
    : spec_(spec), zero_offset_(spec.start_true_deg * kCountsPerDeg) {}

void BiclopsSimAxis::update() {
  target_ = pending_target_;
  vmax_ = biclops::register_to_counts_per_s(pending_velocity_);
  accel_ = biclops::register_to_counts_per_s2(pending_acceleration_);
  decel_ = pending_deceleration_ > 0 ? biclops::register_to_counts_per_s2(pending_deceleration_) : accel_;
  if (!motor_on_) return;  // the chip accepts the update but an unpowered motor does not move
  moving_ = true;
  step(0);  // a target equal to the position completes at once
}

void BiclopsSimAxis::set_motor_on(bool on) {
  motor_on_ = on;
  if (!on) {
    moving_ = false;
    velocity_ = 0;
  }
}

void BiclopsSimAxis::set_actual(int32_t counts) { adjust_actual(counts - actual()); }

void BiclopsSimAxis::adjust_actual(int32_t delta) {
  // The encoder shifts, the head does not: the commanded target shifts with it so nothing moves.
  pos_ += delta;
  zero_offset_ -= delta;
  target_ += delta;
  pending_target_ += delta;
}

int32_t BiclopsSimAxis::read_capture() {
  capture_armed_ = true;
  return capture_value_;
}

uint16_t BiclopsSimAxis::signal_status() const { return true_deg() > 0 ? biclops::signal::kHome : 0; }

uint16_t BiclopsSimAxis::activity_status() const { return moving_ ? biclops::activity::kInMotion : 0; }

int32_t BiclopsSimAxis::actual() const { return static_cast<int32_t>(std::lround(pos_)); }

double BiclopsSimAxis::true_deg() const { return (pos_ + zero_offset_) / kCountsPerDeg; }

void BiclopsSimAxis::latch_crossings(double old_true, double new_true) {
  if (!capture_armed_) return;
  bool crossed = false;
  if (capture_source_ == static_cast<uint16_t>(biclops::CaptureSource::kHome)) {
    crossed = (old_true > 0) != (new_true > 0);
  } else {
    const double period = spec_.index_period_deg * kCountsPerDeg;
    crossed = std::floor(old_true / period) != std::floor(new_true / period);
  }
  if (!crossed) return;
  // The chip samples once per servo cycle: the latched count is the encoder at the first sample past the
  // edge.
  capture_value_ = actual();
  capture_armed_ = false;
  events_ |= biclops::event::kCaptureReceived;
}

void BiclopsSimAxis::step(double dt) {
  if (!moving_) return;
  const double d = target_ - pos_;
  if (std::fabs(d) < 0.5 && std::fabs(velocity_) * dt < 1.0) {
    pos_ = target_;
    velocity_ = 0;
    moving_ = false;
    events_ |= biclops::event::kMotionComplete;
    return;
  }
  const double dir = d > 0 ? 1.0 : -1.0;
  // Fastest speed from which the axis can still stop at the target.
  const double v_want = dir * std::min(vmax_, std::sqrt(2.0 * decel_ * std::fabs(d)));
  const bool speeding_up = std::fabs(v_want) > std::fabs(velocity_) && v_want * velocity_ >= 0;
  const double dv = (speeding_up ? accel_ : decel_) * dt;
  velocity_ = velocity_ < v_want ? std::min(velocity_ + dv, v_want) : std::max(velocity_ - dv, v_want);
  double next = pos_ + velocity_ * dt;
  bool arrived = false;
  if ((target_ - next) * dir <= 0 && velocity_ * dir > 0) {
    next = target_;
    arrived = true;
  }
  const double old_true = pos_ + zero_offset_;
  double new_true = next + zero_offset_;
  const double hard_min = spec_.hard_min_deg * kCountsPerDeg, hard_max = spec_.hard_max_deg * kCountsPerDeg;
  uint16_t limit = 0;
  if (new_true >= hard_max) limit = biclops::event::kPositiveLimit;
  if (new_true <= hard_min) limit = biclops::event::kNegativeLimit;
  if (limit) {
    new_true = std::clamp(new_true, hard_min, hard_max);
    next = new_true - zero_offset_;
    arrived = true;
  }
  latch_crossings(old_true, new_true);
  pos_ = next;
  if (arrived) {
    velocity_ = 0;
    moving_ = false;
    events_ |= static_cast<uint16_t>(biclops::event::kMotionComplete | limit);
  }
}

}  // namespace lineloc::drivers::sim
