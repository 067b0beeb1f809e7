#include "core/mcl/odometry_calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "tests/unit/mcl/test_route.hpp"

namespace lineloc {
namespace {

OdometryCalibrationOptions enabled() {
  OdometryCalibrationOptions o;
  o.enabled = true;
  return o;
}

// What biased wheel odometry reports for a true increment: it sees `drift` rad/m less heading change
// than there was and scales turns by 1 / (1 + turn_scale).
Pose2 biased(const Pose2& truth, double drift, double turn_scale) {
  const double path = std::hypot(truth.x, truth.y);
  const double theta = (truth.theta - drift * path) / (1.0 + turn_scale);
  const double dtheta = theta - truth.theta;
  const double c = std::cos(0.5 * dtheta), s = std::sin(0.5 * dtheta);
  return {c * truth.x - s * truth.y, s * truth.x + c * truth.y, theta};
}

TEST(OdometryCalibration, LearnsDriftAndTurnScaleFromNoisyEstimates) {
  const double drift = deg2rad(0.4), turn_scale = 0.02;
  OdometryCalibration cal(enabled());
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, deg2rad(0.5));
  Pose2 truth, dead_reckoned;
  for (const Pose2& step : test::calibration_route(40)) {
    truth = truth.compose(step);
    dead_reckoned = dead_reckoned.compose(cal.correct(biased(step, drift, turn_scale)));
    cal.observe({truth.x, truth.y, wrap_angle(truth.theta + noise(rng))}, deg2rad(0.5), true, false);
  }
  EXPECT_EQ(cal.pairs(), 39);
  EXPECT_NEAR(rad2deg(cal.drift_per_metre()), 0.4, 0.05);
  EXPECT_NEAR(cal.turn_scale(), 0.02, 0.01);
  // Dead reckoning with the learnt correction over the next 30 m of straight road stays on the truth,
  // where the raw odometry's heading would be 12 degrees off.
  Pose2 t2, corrected, raw;
  for (int i = 0; i < 6; ++i) {
    const Pose2 step{5.0, 0.0, 0.0};
    t2 = t2.compose(step);
    corrected = corrected.compose(cal.correct(biased(step, drift, turn_scale)));
    raw = raw.compose(biased(step, drift, turn_scale));
  }
  EXPECT_LT(std::hypot(corrected.x - t2.x, corrected.y - t2.y), 0.4);
  EXPECT_GT(std::hypot(raw.x - t2.x, raw.y - t2.y), 3.0);
  EXPECT_NEAR(rad2deg(wrap_angle(corrected.theta - t2.theta)), 0.0, 1.5);
}

TEST(OdometryCalibration, AFlipOrAKidnapIsGatedNotFitted) {
  OdometryCalibration cal(enabled());
  Pose2 truth;
  for (int i = 0; i < 10; ++i) {
    const Pose2 step{5, 0, 0};
    truth = truth.compose(step);
    cal.correct(step);
    cal.observe(truth, deg2rad(0.5), true, false);
  }
  EXPECT_NEAR(cal.drift_per_metre(), 0.0, 1e-9);
  const int pairs = cal.pairs();
  // The estimate turns round by 180 degrees with no odometry turn: a flip, not a drift.
  cal.correct({5, 0, 0});
  cal.observe({truth.x + 5, truth.y, wrap_angle(truth.theta + M_PI)}, deg2rad(0.5), true, false);
  EXPECT_EQ(cal.pairs(), pairs);
  EXPECT_NEAR(cal.drift_per_metre(), 0.0, 1e-9);
}

TEST(OdometryCalibration, UntrustedEstimatesKeepTheIntervalOpenAndJumpsDropIt) {
  const double drift = deg2rad(0.3);
  OdometryCalibration cal(enabled());
  Pose2 truth;
  auto leg = [&](bool trusted) {
    const Pose2 step{5, 0, 0};
    truth = truth.compose(step);
    cal.correct(biased(step, drift, 0.0));
    cal.observe(truth, deg2rad(0.5), trusted, false);
  };
  leg(true);   // anchors
  leg(false);  // untrusted: the interval stays open
  leg(false);
  EXPECT_EQ(cal.pairs(), 0);
  leg(true);  // closes one 15 m interval
  EXPECT_EQ(cal.pairs(), 1);
  EXPECT_GT(cal.drift_per_metre(), 0.0);
  // A recovery injection in between: the interval across it is not a measurement.
  cal.correct(biased({5, 0, 0}, drift, 0.0));
  cal.observe({truth.x + 40, truth.y, truth.theta + 0.05}, deg2rad(0.5), true, true);
  EXPECT_EQ(cal.pairs(), 1);
  // An untrusted estimate does not anchor either.
  cal.correct({5, 0, 0});
  cal.observe(truth, deg2rad(0.5), false, false);
  cal.correct({5, 0, 0});
  cal.observe(truth, deg2rad(0.5), true, false);  // anchors only
  EXPECT_EQ(cal.pairs(), 1);
}

TEST(OdometryCalibration, DisabledPassesTheOdometryThroughAndClampsHold) {
  OdometryCalibrationOptions off;
  off.enabled = false;
  OdometryCalibration cal(off);
  Pose2 truth;
  for (int i = 0; i < 10; ++i) {
    truth = truth.compose({5, 0, 0});
    const Pose2 out = cal.correct(biased({5, 0, 0}, deg2rad(0.5), 0.0));
    EXPECT_DOUBLE_EQ(out.theta, biased({5, 0, 0}, deg2rad(0.5), 0.0).theta);
    cal.observe(truth, deg2rad(0.5), true, false);
  }
  EXPECT_GT(cal.drift_per_metre(), 0.0);  // it still learns (reported), it just does not apply

  OdometryCalibrationOptions tight = enabled();
  tight.max_drift_deg_per_m = 0.1;
  OdometryCalibration clamped(tight);
  Pose2 t2;
  for (int i = 0; i < 10; ++i) {
    t2 = t2.compose({5, 0, 0});
    clamped.correct(biased({5, 0, 0}, deg2rad(0.5), 0.0));
    clamped.observe(t2, deg2rad(0.5), true, false);
  }
  EXPECT_NEAR(rad2deg(clamped.drift_per_metre()), 0.1, 1e-9);
}

TEST(OdometryCalibration, BadOptionsAreRefusedByName) {
  OdometryCalibrationOptions o;
  EXPECT_TRUE(validate(o).ok());
  o.forget_metres = 0;
  ASSERT_FALSE(validate(o).ok());
  EXPECT_NE(validate(o).error().message.find("forget_metres"), std::string::npos);
  o = {};
  o.max_turn_scale = -0.1;
  EXPECT_FALSE(validate(o).ok());
  o = {};
  o.prior_drift_deg_per_m = std::nan("");
  EXPECT_FALSE(validate(o).ok());
}

}  // namespace
}  // namespace lineloc
