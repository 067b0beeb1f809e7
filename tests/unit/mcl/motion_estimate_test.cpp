#include <gtest/gtest.h>

#include "core/mcl/estimate.hpp"
#include "core/mcl/motion_model.hpp"

namespace lineloc {
namespace {

TEST(MotionModel, AppliesIncrementInParticleFrameWithScaledNoise) {
  ParticleSet ps;
  for (int i = 0; i < 4000; ++i) ps.push_back({10.0, 0.0, M_PI / 2});
  std::mt19937_64 rng(1);
  apply_motion(ps, {2.0, 0.0, 0.0}, MotionNoise{}, rng);  // 2 m forward while facing north
  double mx = 0, my = 0, vy = 0;
  for (const Pose2& p : ps.poses) {
    mx += p.x;
    my += p.y;
  }
  mx /= ps.size();
  my /= ps.size();
  for (const Pose2& p : ps.poses) vy += (p.y - my) * (p.y - my);
  EXPECT_NEAR(mx, 10.0, 0.01);
  EXPECT_NEAR(my, 2.0, 0.01);
  // Along-track sigma = min_xy + 0.05 m * sqrt(2 m) = 0.0907 m.
  EXPECT_NEAR(std::sqrt(vy / ps.size()), 0.02 + 0.05 * std::sqrt(2.0), 0.005);
}

TEST(MotionModel, SpreadDoesNotDependOnHowTheMotionIsSplit) {
  MotionNoise noise;
  noise.min_xy = 0;
  noise.min_theta_deg = 0;
  auto along_track_sigma = [&](int steps) {
    ParticleSet ps;
    for (int i = 0; i < 4000; ++i) ps.push_back({0.0, 0.0, 0.0});
    std::mt19937_64 rng(2);
    for (int k = 0; k < steps; ++k) apply_motion(ps, {4.0 / steps, 0.0, 0.0}, noise, rng);
    double mx = 0, v = 0;
    for (const Pose2& p : ps.poses) mx += p.x;
    mx /= ps.size();
    for (const Pose2& p : ps.poses) v += (p.x - mx) * (p.x - mx);
    return std::sqrt(v / ps.size());
  };
  // 0.05 m * sqrt(4 m) = 0.1 m along track, whether in one step or in forty.
  EXPECT_NEAR(along_track_sigma(1), 0.1, 0.006);
  EXPECT_NEAR(along_track_sigma(40), 0.1, 0.006);
}

TEST(Estimate, CircularMeanAcrossThePiCut) {
  ParticleSet ps;
  ps.push_back({0, 0, M_PI - 0.05});
  ps.push_back({0, 0, -M_PI + 0.05});
  const Estimate e = estimate_posterior(ps, EstimateOptions{});
  EXPECT_NEAR(std::abs(e.pose.theta), M_PI, 1e-9);
  EXPECT_NEAR(e.covariance(2, 2), 0.05 * 0.05, 1e-6);
}

TEST(Estimate, DominantModeAndHypotheses) {
  ParticleSet ps;
  for (int i = 0; i < 300; ++i) ps.push_back({0.01 * (i % 10), 0.01 * (i / 30), 0.0}, 0.0);
  for (int i = 0; i < 100; ++i) ps.push_back({50.0 + 0.01 * (i % 10), 0.0, 1.0}, 0.0);
  const Estimate e = estimate_posterior(ps, EstimateOptions{});
  ASSERT_EQ(e.hypotheses.size(), 2u);
  EXPECT_NEAR(e.hypotheses[0].weight, 0.75, 1e-9);
  EXPECT_NEAR(e.hypotheses[1].weight, 0.25, 1e-9);
  EXPECT_NEAR(e.pose.x, 0.045, 1e-6);
  EXPECT_FALSE(e.converged);  // 0.75 < converged_weight 0.8
  ps.log_weights.assign(ps.size(), 0.0);
  for (int i = 300; i < 400; ++i) ps.log_weights[i] = -10.0;
  EXPECT_TRUE(estimate_posterior(ps, EstimateOptions{}).converged);
}

TEST(Estimate, CalibrationTrustNeedsADominantModeAndATightHeading) {
  Estimate e;
  e.covariance = Eigen::Matrix3d::Identity() * 0.01;
  e.covariance(2, 2) = std::pow(deg2rad(1.0), 2);
  const CalibrationTrustOptions o;              // 3 deg, 0.8
  EXPECT_FALSE(trusted_for_calibration(e, o));  // no mode at all
  e.hypotheses.push_back({e.pose, e.covariance, 0.9, 100});
  EXPECT_TRUE(trusted_for_calibration(e, o));
  e.hypotheses.front().weight = 0.7;
  EXPECT_FALSE(trusted_for_calibration(e, o));  // a second mode holds too much
  e.hypotheses.front().weight = 0.9;
  e.covariance(2, 2) = std::pow(deg2rad(4.0), 2);
  EXPECT_FALSE(trusted_for_calibration(e, o));  // the heading is too loose
  e.covariance(2, 2) = std::pow(deg2rad(1.0), 2);
  e.covariance(0, 0) = std::nan("");
  EXPECT_FALSE(trusted_for_calibration(e, o));  // a broken covariance teaches nothing
}

}  // namespace
}  // namespace lineloc
