// The simulated axis on its own: profile timing, encoder offset at power-on, home capture, limit switches.
#include <gtest/gtest.h>

#include "drivers/biclops/units.hpp"
#include "drivers/sim/biclops_sim_axis.hpp"

namespace lineloc::drivers::sim {
namespace {

namespace bc = biclops;

BiclopsSimAxis powered_axis(double start_deg) {
  BiclopsSimAxis a(SimAxisSpec{start_deg, -185, 185, 30});
  a.set_motor_on(true);
  a.set_velocity(bc::velocity_register(90));
  a.set_acceleration(bc::acceleration_register(360));
  return a;
}

// Steps in servo cycles until MotionComplete; seconds taken (or -1 after `limit_s`).
double run_to_complete(BiclopsSimAxis& a, double limit_s = 10) {
  for (double t = 0; t < limit_s; t += 0.001) {
    if (a.event_status() & bc::event::kMotionComplete) return t;
    a.step(0.001);
  }
  return -1;
}

TEST(BiclopsSimAxis, TrapezoidalMoveTakesDistanceOverSpeedPlusSpeedOverAcceleration) {
  BiclopsSimAxis a = powered_axis(0);
  a.set_position(bc::deg_to_counts(90));
  a.update();
  EXPECT_EQ(a.activity_status(), bc::activity::kInMotion);
  EXPECT_NEAR(run_to_complete(a), 90.0 / 90 + 90.0 / 360, 0.02);  // 1.25 s
  EXPECT_EQ(a.actual(), 3000);
  EXPECT_EQ(a.activity_status(), 0);
}

TEST(BiclopsSimAxis, NoMotionWithTheMotorOff) {
  BiclopsSimAxis a(SimAxisSpec{});
  a.set_velocity(bc::velocity_register(90));
  a.set_acceleration(bc::acceleration_register(360));
  a.set_position(1000);
  a.update();
  EXPECT_LT(run_to_complete(a, 1), 0);
  EXPECT_EQ(a.actual(), 0);
}

TEST(BiclopsSimAxis, EncoderStartsAtZeroAndCaptureLatchesTheHomeEdge) {
  BiclopsSimAxis a = powered_axis(40);  // 40 deg above the home edge, reading 0
  EXPECT_EQ(a.actual(), 0);
  EXPECT_EQ(a.signal_status(), bc::signal::kHome);
  a.set_capture_source(static_cast<uint16_t>(bc::CaptureSource::kHome));
  a.set_position(bc::deg_to_counts(-60));
  a.update();
  run_to_complete(a);
  ASSERT_TRUE(a.event_status() & bc::event::kCaptureReceived);
  // The edge is at encoder -40 deg, latched within one servo cycle of travel (90 deg/s * 1 ms).
  EXPECT_NEAR(bc::counts_to_deg(a.read_capture()), -40, 0.1);
  EXPECT_EQ(a.signal_status(), 0);
  a.adjust_actual(bc::deg_to_counts(40));
  EXPECT_NEAR(bc::counts_to_deg(a.actual()), -20, 0.05);
  EXPECT_NEAR(a.true_deg(), -20, 1e-9);  // re-zeroing moves the encoder, not the head
}

TEST(BiclopsSimAxis, LimitSwitchStopsTheAxisAndRaisesItsEvent) {
  BiclopsSimAxis a = powered_axis(170);
  a.set_position(bc::deg_to_counts(40));  // would end at true 210 deg, past the 185 deg switch
  a.update();
  run_to_complete(a);
  EXPECT_TRUE(a.event_status() & bc::event::kPositiveLimit);
  EXPECT_NEAR(a.true_deg(), 185, 0.05);
  a.reset_event_status(static_cast<uint16_t>(~(bc::event::kPositiveLimit | bc::event::kMotionComplete)));
  EXPECT_EQ(a.event_status() & bc::event::kPositiveLimit, 0);
}

}  // namespace
}  // namespace lineloc::drivers::sim
