#include "core/calib/stereo_calibration.hpp"

#include <gtest/gtest.h>

#include "tests/unit/calib/synthetic_rig.hpp"

namespace lineloc::calib {
namespace {

using testing::BoardPose;
using testing::Rig;

// A rig unlike the defaults: different focal lengths, distortion, a slightly rotated right camera.
Rig known_rig() {
  Rig rig;
  rig.image_size = {1280, 960};
  rig.K1 = cv::Matx33d(980.0, 0, 640.5, 0, 978.0, 487.0, 0, 0, 1);
  rig.K2 = cv::Matx33d(990.0, 0, 630.0, 0, 989.0, 495.5, 0, 0, 1);
  rig.D1 = (cv::Mat_<double>(1, 5) << -0.12, 0.05, 0.0005, -0.0003, 0.0);
  rig.D2 = (cv::Mat_<double>(1, 5) << -0.10, 0.04, -0.0004, 0.0002, 0.0);
  cv::Rodrigues(cv::Vec3d(0.004, -0.01, 0.003), rig.R);
  rig.T = {-0.24, 0.002, 0.001};
  return rig;
}

CalibrationOptions board_options() {
  CalibrationOptions o;
  o.board_size = {9, 6};
  o.square_size = 0.05;
  return o;
}

// Views of `rig` with Gaussian corner noise of `sigma` pixels.
std::vector<CalibrationView> synthetic_views(const Rig& rig, const CalibrationOptions& o, int count,
                                             double sigma, uint64_t seed) {
  const std::vector<BoardPose> poses = testing::board_poses(rig, o, count, 1.2, 2.5, seed);
  const std::vector<cv::Point3f> board = chessboard_object_points(o);
  cv::RNG rng(seed + 1);
  std::vector<CalibrationView> views;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    CalibrationView v{"view" + std::to_string(i), testing::project_left(rig, board, poses[i]),
                      testing::project_right(rig, board, poses[i])};
    testing::add_noise(v.left, rng, sigma);
    testing::add_noise(v.right, rng, sigma);
    views.push_back(std::move(v));
  }
  return views;
}

void expect_intrinsics_near(const cv::Matx33d& got, const cv::Matx33d& truth, double focal_tol,
                            double centre_tol) {
  EXPECT_NEAR(got(0, 0), truth(0, 0), focal_tol);
  EXPECT_NEAR(got(1, 1), truth(1, 1), focal_tol);
  EXPECT_NEAR(got(0, 2), truth(0, 2), centre_tol);
  EXPECT_NEAR(got(1, 2), truth(1, 2), centre_tol);
}

TEST(StereoCalibration, RecoversAKnownRig) {
  const Rig rig = known_rig();
  const CalibrationOptions o = board_options();
  const std::vector<CalibrationView> views = synthetic_views(rig, o, 15, 0.1, 7);
  ASSERT_EQ(views.size(), 15u);
  auto c = calibrate_stereo(views, rig.image_size, o);
  ASSERT_TRUE(c.ok()) << c.error().message;
  // 0.1 px of noise per coordinate is 0.1 * sqrt(2) = 0.141 px per point; the fit absorbs a little of it.
  EXPECT_LT(c->rms, 0.15);
  EXPECT_GT(c->rms, 0.12);
  ASSERT_TRUE(c->camera.rms.has_value());
  EXPECT_DOUBLE_EQ(*c->camera.rms, c->rms);
  EXPECT_EQ(c->used_views, 15);
  EXPECT_EQ(c->rounds, 1);
  expect_intrinsics_near(c->camera.K1, rig.K1, 2.0, 2.0);
  expect_intrinsics_near(c->camera.K2, rig.K2, 2.0, 2.0);
  EXPECT_NEAR(c->camera.D1.at<double>(0), rig.D1.at<double>(0), 0.01);
  EXPECT_NEAR(c->camera.baseline(), cv::norm(rig.T), 0.002);  // under 1%
  EXPECT_NEAR(c->camera.T[0], rig.T[0], 0.002);
  EXPECT_LT(cv::norm(cv::Mat(c->camera.R), cv::Mat(rig.R)), 2e-3);
  EXPECT_EQ(c->camera.image_size, rig.image_size);
  EXPECT_EQ(c->camera.D1.rows, 1);
  EXPECT_TRUE(validate_camera_description(c->camera, "test").ok());
}

TEST(StereoCalibration, JointRefinementIsNoWorseThanFixedIntrinsics) {
  const Rig rig = known_rig();
  CalibrationOptions o = board_options();
  const std::vector<CalibrationView> views = synthetic_views(rig, o, 10, 0.2, 11);
  auto refined = calibrate_stereo(views, rig.image_size, o);
  o.refine_intrinsics = false;
  auto fixed = calibrate_stereo(views, rig.image_size, o);
  ASSERT_TRUE(refined.ok() && fixed.ok());
  EXPECT_LE(refined->rms, fixed->rms + 1e-9);
  // Each reports the other's figure as its alternative.
  EXPECT_NEAR(refined->alternative_rms, fixed->rms, 1e-9);
  EXPECT_NEAR(fixed->alternative_rms, refined->rms, 1e-9);
}

TEST(StereoCalibration, DropsACorruptedViewAndRecalibrates) {
  const Rig rig = known_rig();
  const CalibrationOptions o = board_options();
  std::vector<CalibrationView> views = synthetic_views(rig, o, 12, 0.1, 3);
  ASSERT_EQ(views.size(), 12u);
  // View 5's right corners are off by a few pixels each: a mislabelled or blurred detection.
  cv::RNG rng(99);
  testing::add_noise(views[5].right, rng, 3.0);
  auto c = calibrate_stereo(views, rig.image_size, o);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->used_views, 11);
  EXPECT_EQ(c->rounds, 2);
  EXPECT_FALSE(c->views[5].used);
  EXPECT_NE(c->views[5].rejection.find("reprojection error"), std::string::npos) << c->views[5].rejection;
  EXPECT_GT(c->views[5].right_px, 5 * c->views[5].left_px);
  for (std::size_t i = 0; i < c->views.size(); ++i) {
    if (i == 5) continue;
    EXPECT_TRUE(c->views[i].used) << c->views[i].name << ": " << c->views[i].rejection;
  }
  EXPECT_LT(c->rms, 0.15);
  expect_intrinsics_near(c->camera.K2, rig.K2, 2.5, 2.5);
}

TEST(StereoCalibration, KeepsEveryViewWithoutOutlierRejection) {
  const Rig rig = known_rig();
  CalibrationOptions o = board_options();
  std::vector<CalibrationView> views = synthetic_views(rig, o, 12, 0.1, 3);
  cv::RNG rng(99);
  testing::add_noise(views[5].right, rng, 3.0);
  o.max_rejection_rounds = 0;
  auto c = calibrate_stereo(views, rig.image_size, o);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->used_views, 12);
  EXPECT_GT(c->rms, 0.5);  // the corrupted view dominates the error it is not allowed to drop
}

TEST(StereoCalibration, IsDeterministic) {
  const Rig rig = known_rig();
  const CalibrationOptions o = board_options();
  const std::vector<CalibrationView> views = synthetic_views(rig, o, 8, 0.2, 5);
  auto a = calibrate_stereo(views, rig.image_size, o);
  auto b = calibrate_stereo(views, rig.image_size, o);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->rms, b->rms);
  EXPECT_EQ(cv::norm(cv::Mat(a->camera.K1), cv::Mat(b->camera.K1)), 0.0);
  EXPECT_EQ(cv::norm(a->camera.T, b->camera.T), 0.0);
}

TEST(StereoCalibration, TooFewViewsIsAnError) {
  const Rig rig = known_rig();
  const CalibrationOptions o = board_options();
  std::vector<CalibrationView> views = synthetic_views(rig, o, 2, 0.1, 1);
  auto c = calibrate_stereo(views, rig.image_size, o);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("too few usable views: 2 (at least 3 needed)"), std::string::npos)
      << c.error().message;
}

TEST(StereoCalibration, CornerCountMismatchNamesTheView) {
  const Rig rig = known_rig();
  const CalibrationOptions o = board_options();
  std::vector<CalibrationView> views = synthetic_views(rig, o, 4, 0.1, 1);
  views[2].right.pop_back();
  auto c = calibrate_stereo(views, rig.image_size, o);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("view2: 54 left and 53 right corners, the board has 54"),
            std::string::npos)
      << c.error().message;
}

}  // namespace
}  // namespace lineloc::calib
