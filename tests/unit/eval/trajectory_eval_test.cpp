#include "core/eval/trajectory_eval.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lineloc {
namespace {

// Ground truth: 1 m/s along x, heading 0, stamps 0..10.
std::vector<StampedPose> straight_groundtruth() {
  std::vector<StampedPose> gt;
  for (int i = 0; i <= 10; ++i) gt.push_back({double(i), {double(i), 0, 0}});
  return gt;
}

// Estimates between the ground-truth stamps (so association must interpolate) with known errors:
// position 5, 0.8, 0.6, 0.5 m and yaw 0, 10, -3, 2 deg.
std::vector<StampedPose> hand_made_estimate() {
  return {{0.5, {3.5, 4, 0}},
          {1.5, {1.5, 0.8, deg2rad(10)}},
          {2.5, {2.5, -0.6, deg2rad(-3)}},
          {3.5, {3.8, 0.4, deg2rad(2)}}};
}

TEST(TrajectoryEval, HandComputedFigures) {
  auto r = evaluate_trajectory(straight_groundtruth(), hand_made_estimate());
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->per_scan.size(), 4u);
  EXPECT_DOUBLE_EQ(r->per_scan[0].groundtruth.x, 0.5);  // interpolated at t = 0.5
  EXPECT_NEAR(r->per_scan[0].position_m, 5.0, 1e-12);
  EXPECT_NEAR(r->per_scan[3].position_m, 0.5, 1e-12);
  EXPECT_NEAR(r->per_scan[2].yaw_deg, -3.0, 1e-12);

  EXPECT_EQ(r->all.n, 4);
  EXPECT_NEAR(r->all.ate_rmse_m, std::sqrt((25 + 0.64 + 0.36 + 0.25) / 4), 1e-12);
  EXPECT_NEAR(r->all.mean_m, (5 + 0.8 + 0.6 + 0.5) / 4, 1e-12);
  EXPECT_NEAR(r->all.max_m, 5.0, 1e-12);
  EXPECT_NEAR(r->all.yaw_rmse_deg, std::sqrt((0 + 100 + 9 + 4) / 4.0), 1e-9);

  // Position < 1 m from scan 1 on; yaw < 5 deg as well only from scan 2 on (scan 1 is 10 deg off).
  EXPECT_EQ(r->converged_at, 1);
  EXPECT_EQ(r->converged_at_strict, 2);
  EXPECT_EQ(r->after.n, 3);
  EXPECT_NEAR(r->after.ate_rmse_m, std::sqrt((0.64 + 0.36 + 0.25) / 3), 1e-12);
  EXPECT_NEAR(r->after.yaw_rmse_deg, std::sqrt(113.0 / 3), 1e-9);
  EXPECT_EQ(r->after_strict.n, 2);
  EXPECT_NEAR(r->after_strict.ate_rmse_m, std::sqrt((0.36 + 0.25) / 2), 1e-12);
  EXPECT_NEAR(r->after_strict.yaw_rmse_deg, std::sqrt(13.0 / 2), 1e-9);
}

TEST(TrajectoryEval, ThresholdsAreOptions) {
  TrajectoryEvalOptions o;
  o.converged_position_m = 0.55;
  o.converged_yaw_deg = 1.0;
  auto r = evaluate_trajectory(straight_groundtruth(), hand_made_estimate(), o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->converged_at, 3);
  EXPECT_EQ(r->converged_at_strict, -1);  // the last scan is 2 deg off
  EXPECT_EQ(r->after_strict.n, 0);
  EXPECT_TRUE(std::isnan(r->after_strict.ate_rmse_m));
  EXPECT_TRUE(std::isnan(r->after_strict.yaw_rmse_deg));
}

TEST(TrajectoryEval, ConvergenceMustHoldToTheEnd) {
  // Good, bad, good, good: converged only from scan 2, not from scan 0.
  auto est = hand_made_estimate();
  est[0].pose = {0.5, 0.1, 0};
  est[1].pose = {1.5, 3.0, 0};
  auto r = evaluate_trajectory(straight_groundtruth(), est);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->converged_at, 2);
  // Diverging at the end: never converged.
  est.push_back({4.5, {4.5, 1.5, 0}});
  r = evaluate_trajectory(straight_groundtruth(), est);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->converged_at, -1);
  EXPECT_EQ(r->after.n, 0);
}

TEST(TrajectoryEval, YawErrorIsWrapped) {
  // Ground truth turns from 170 to -170 deg through 180; the estimate says -178 deg at the midpoint,
  // 2 deg past the interpolated 180 deg, not 358 deg off.
  const std::vector<StampedPose> gt = {{0, {0, 0, deg2rad(170)}}, {1, {0, 0, deg2rad(-170)}}};
  auto r = evaluate_trajectory(gt, {{0.5, {0, 0, deg2rad(-178)}}, {1.0, {0, 0, deg2rad(175)}}});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_NEAR(r->per_scan[0].yaw_deg, 2.0, 1e-9);
  EXPECT_NEAR(r->per_scan[1].yaw_deg, -15.0, 1e-9);
  EXPECT_NEAR(r->all.yaw_rmse_deg, std::sqrt((4.0 + 225.0) / 2), 1e-9);
}

TEST(TrajectoryEval, AssociationOutsideGroundTruth) {
  const auto gt = straight_groundtruth();
  // Within the tolerance the end pose is used.
  auto r = evaluate_trajectory(gt, {{-0.01, {0, 0, 0}}, {10.02, {10, 0, 0}}});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_NEAR(r->all.max_m, 0.0, 1e-12);
  // Beyond it: an error naming the estimate.
  auto late = evaluate_trajectory(gt, {{5, {5, 0, 0}}, {10.5, {10, 0, 0}}});
  ASSERT_FALSE(late.ok());
  EXPECT_NE(late.error().message.find("estimate 1"), std::string::npos) << late.error().message;
  EXPECT_NE(late.error().message.find("after the ground truth ends"), std::string::npos);
  auto early = evaluate_trajectory(gt, {{-1, {0, 0, 0}}});
  ASSERT_FALSE(early.ok());
  EXPECT_NE(early.error().message.find("before the ground truth starts"), std::string::npos);
  TrajectoryEvalOptions wide;
  wide.time_tolerance_s = 1.0;
  EXPECT_TRUE(evaluate_trajectory(gt, {{-1, {0, 0, 0}}}, wide).ok());
}

TEST(TrajectoryEval, BadInputs) {
  EXPECT_FALSE(evaluate_trajectory({}, hand_made_estimate()).ok());
  EXPECT_FALSE(evaluate_trajectory(straight_groundtruth(), {}).ok());
  EXPECT_FALSE(evaluate_trajectory({{1, {}}, {0, {}}}, {{0.5, {}}}).ok());
  TrajectoryEvalOptions o;
  o.converged_position_m = 0;
  EXPECT_FALSE(evaluate_trajectory(straight_groundtruth(), hand_made_estimate(), o).ok());
}

TEST(TrajectoryEval, SummaryOfARange) {
  auto r = evaluate_trajectory(straight_groundtruth(), hand_made_estimate());
  ASSERT_TRUE(r.ok());
  const ErrorSummary last = summarize_errors(r->per_scan, 3);
  EXPECT_EQ(last.n, 1);
  EXPECT_NEAR(last.ate_rmse_m, 0.5, 1e-12);
  EXPECT_EQ(summarize_errors(r->per_scan, 4).n, 0);
  EXPECT_EQ(summarize_errors(r->per_scan, -1).n, 0);
}

}  // namespace
}  // namespace lineloc
