// One simulated Biclops axis: a trapezoidal profile (velocity limit, acceleration and deceleration) toward
// the target taken at Update, an encoder that read 0 wherever the axis stood at power-on (the true zero is
// the home edge, offset by an unknown amount), a half-range home switch (active above the edge), index
// pulses, a capture register that latches the encoder at the selected edge, event bits and hard limit
// switches. Pure state and arithmetic: the pty shell in biclops_sim.hpp drives it.
#pragma once

#include <cstdint>

#include "drivers/biclops/protocol.hpp"

namespace lineloc::drivers::sim {

struct SimAxisSpec {
  double start_true_deg = 0;  // where the axis stands at power-on, relative to the home edge
  double hard_min_deg = -185, hard_max_deg = 185;  // the limit switches
  double index_period_deg = 30;                    // index pulses (motor revolutions) in true degrees
};

class BiclopsSimAxis {
 public:
  explicit BiclopsSimAxis(const SimAxisSpec& spec);

  // Registers that take effect at update(), like the chip's double-buffered profile registers.
  void set_position(int32_t counts) { pending_target_ = counts; }
  void set_velocity(int32_t reg) { pending_velocity_ = reg; }
  void set_acceleration(int32_t reg) { pending_acceleration_ = reg; }
  void set_deceleration(int32_t reg) { pending_deceleration_ = reg; }
  void update();

  void set_motor_on(bool on);
  void set_actual(int32_t counts);
  void adjust_actual(int32_t delta);
  void set_capture_source(uint16_t source) { capture_source_ = source; }
  // Reads the capture register and re-arms it.
  int32_t read_capture();
  void reset_event_status(uint16_t mask) { events_ &= mask; }

  uint16_t event_status() const { return events_; }
  uint16_t signal_status() const;
  uint16_t activity_status() const;
  int32_t actual() const;
  // Position relative to the home edge, degrees (what a protractor on the head would show).
  double true_deg() const;

  // Advances the profile by dt seconds.
  void step(double dt);

 private:
  void latch_crossings(double old_true, double new_true);

  SimAxisSpec spec_;
  double pos_ = 0;          // encoder counts (fractional: the profile's exact position)
  double zero_offset_ = 0;  // true counts = pos_ + zero_offset_
  double velocity_ = 0;     // counts/s
  bool moving_ = false, motor_on_ = false;
  int32_t pending_target_ = 0, target_ = 0;
  int32_t pending_velocity_ = 0, pending_acceleration_ = 0, pending_deceleration_ = 0;
  double vmax_ = 0, accel_ = 0, decel_ = 0;  // counts/s, counts/s^2
  uint16_t capture_source_ = 0;
  bool capture_armed_ = true;
  int32_t capture_value_ = 0;
  uint16_t events_ = 0;
};

}  // namespace lineloc::drivers::sim
