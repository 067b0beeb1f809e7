#include "core/mcl/odometry_scale.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "tests/unit/mcl/test_route.hpp"

namespace lineloc {
namespace {

OdometryScaleOptions scale_on() {
  OdometryScaleOptions o;
  o.enabled = true;
  return o;
}

// What odometry with tyres `scale` too small reports: every distance 1 / (1 + scale) of the truth.
Pose2 odometry_scaled(const Pose2& truth, double scale) {
  return {truth.x / (1 + scale), truth.y / (1 + scale), truth.theta};
}

const Eigen::Matrix2d kEstimateCov = Eigen::Matrix2d::Identity() * 0.2 * 0.2;

TEST(OdometryScale, LearnsTheScaleFromNoisyEstimates) {
  const double scale = 0.015;
  OdometryScaleCalibration cal(scale_on());
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.1);
  Pose2 truth;
  for (const Pose2& step : test::calibration_route(60)) {
    truth = truth.compose(step);
    cal.correct(odometry_scaled(step, scale));
    cal.observe({truth.x + noise(rng), truth.y + noise(rng), truth.theta}, kEstimateCov / 4, true, false);
  }
  EXPECT_EQ(cal.pairs(), 59);
  EXPECT_NEAR(cal.scale(), scale, 0.005);
  // Dead reckoning with the learnt scale over the next 50 m of a straight street stays within 0.25 m
  // along it, where the raw odometry is 0.74 m short.
  Pose2 t2, corrected, raw;
  for (int i = 0; i < 10; ++i) {
    const Pose2 step{5.0, 0.0, 0.0};
    t2 = t2.compose(step);
    corrected = corrected.compose(cal.correct(odometry_scaled(step, scale)));
    raw = raw.compose(odometry_scaled(step, scale));
  }
  EXPECT_LT(std::abs(corrected.x - t2.x), 0.25);
  EXPECT_GT(std::abs(raw.x - t2.x), 0.7);
}

TEST(OdometryScale, EstimatesThatFollowTheCorrectedOdometryRestateTheFit) {
  // Along a street the scans cannot place, the estimate moves as the corrected odometry does: such
  // intervals must not drag the fit towards zero (nor anywhere else).
  OdometryScaleCalibration cal(scale_on());
  Pose2 truth;
  for (int i = 0; i < 30; ++i) {
    truth = truth.compose({5, 0, 0});
    cal.correct(odometry_scaled({5, 0, 0}, 0.02));
    cal.observe(truth, kEstimateCov, true, false);
  }
  const double learnt = cal.scale();
  ASSERT_GT(learnt, 0.01);
  Pose2 estimate = truth;
  for (int i = 0; i < 30; ++i) {
    estimate = estimate.compose(cal.correct(odometry_scaled({5, 0, 0}, 0.02)));
    cal.observe(estimate, kEstimateCov, true, false);
  }
  EXPECT_NEAR(cal.scale(), learnt, 0.002);
}

TEST(OdometryScale, JumpsUncertainEstimatesAndFlipsAreNotFitted) {
  OdometryScaleCalibration cal(scale_on());
  Pose2 truth;
  auto leg = [&](const Pose2& shown, const Eigen::Matrix2d& cov, bool trusted, bool jumped) {
    truth = truth.compose({5, 0, 0});
    cal.correct({5, 0, 0});
    cal.observe(shown, cov, trusted, jumped);
  };
  leg(truth, kEstimateCov, true, false);  // anchors
  leg(truth, kEstimateCov, true, false);
  EXPECT_EQ(cal.pairs(), 1);
  leg(truth, Eigen::Matrix2d::Identity() * 4.0, true, false);  // 2 m sigma: not used, re-anchors
  EXPECT_EQ(cal.pairs(), 1);
  leg(truth, kEstimateCov, false, false);  // untrusted: the interval stays open
  EXPECT_EQ(cal.pairs(), 1);
  leg({truth.x + 40, truth.y, truth.theta}, kEstimateCov, true, true);  // an injection: dropped
  leg({truth.x + 3, truth.y, truth.theta}, kEstimateCov, true, false);  // a 3 m jump along the chord: gated
  EXPECT_EQ(cal.pairs(), 1);
  EXPECT_NEAR(cal.scale(), 0.0, 1e-12);
}

TEST(OdometryScale, DisabledPassesTheOdometryThroughAndTheClampHolds) {
  OdometryScaleOptions disabled;
  disabled.enabled = false;
  OdometryScaleCalibration off(disabled);
  Pose2 truth;
  for (int i = 0; i < 20; ++i) {
    truth = truth.compose({5, 0, 0});
    const Pose2 out = off.correct(odometry_scaled({5, 0, 0}, 0.03));
    EXPECT_DOUBLE_EQ(out.x, odometry_scaled({5, 0, 0}, 0.03).x);
    off.observe(truth, kEstimateCov, true, false);
  }
  EXPECT_GT(off.scale(), 0.0);  // it still learns (reported), it just does not apply

  OdometryScaleOptions tight = scale_on();
  tight.max_scale = 0.01;
  OdometryScaleCalibration clamped(tight);
  Pose2 t2;
  for (int i = 0; i < 20; ++i) {
    t2 = t2.compose({5, 0, 0});
    clamped.correct(odometry_scaled({5, 0, 0}, 0.03));
    clamped.observe(t2, kEstimateCov, true, false);
  }
  EXPECT_NEAR(clamped.scale(), 0.01, 1e-12);
}

TEST(OdometryScale, BadOptionsAreRefusedByName) {
  OdometryScaleOptions o;
  EXPECT_TRUE(validate(o).ok());
  o.forget_metres = 0;
  ASSERT_FALSE(validate(o).ok());
  EXPECT_NE(validate(o).error().message.find("odometry_scale.forget_metres"), std::string::npos);
  o = {};
  o.max_scale = 0.7;
  EXPECT_FALSE(validate(o).ok());
  o = {};
  o.prior_sigma = std::nan("");
  EXPECT_FALSE(validate(o).ok());
}

}  // namespace
}  // namespace lineloc
