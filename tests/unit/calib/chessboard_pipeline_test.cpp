// The whole chessboard pipeline (corner detection + calibration) on pictures: rendered views of the simulated
// XB3 wide pair (config/cameras/xb3_sim.yaml), and the OpenCV sample pairs when the shared data is there.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/calib/image_pairing.hpp"
#include "core/calib/stereo_calibration.hpp"
#include "core/camera/camera_description.hpp"
#include "tests/unit/calib/synthetic_rig.hpp"

namespace lineloc::calib {
namespace {

namespace fs = std::filesystem;

testing::Rig rig_from(const CameraDescription& c) {
  testing::Rig rig;
  rig.image_size = c.image_size;
  rig.K1 = c.K1;
  rig.K2 = c.K2;
  rig.R = c.R;
  rig.T = c.T;
  return rig;
}

TEST(ChessboardPipeline, CalibratesRenderedViewsOfTheSimulatedXb3) {
  auto sim = read_camera_description(fs::path(LINELOC_CONFIG_DIR) / "cameras/xb3_sim.yaml");
  ASSERT_TRUE(sim.ok()) << sim.error().message;
  ASSERT_EQ(cv::countNonZero(sim->D1), 0) << "the renderer below draws undistorted views";
  const testing::Rig rig = rig_from(*sim);
  CalibrationOptions o;
  o.board_size = {9, 6};
  // A board about 1 m wide at 1.5-3 m, filling a third to two thirds of the view: how one would calibrate.
  o.square_size = 0.1;
  const std::vector<testing::BoardPose> poses = testing::board_poses(rig, o, 12, 1.5, 3.0, 21);
  ASSERT_EQ(poses.size(), 12u);
  cv::RNG rng(4);
  std::vector<CalibrationView> views;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const cv::Mat left = testing::render_board(rig, o, poses[i], rig.K1, cv::Matx33d::eye(), {0, 0, 0}, rng);
    const cv::Mat right = testing::render_board(rig, o, poses[i], rig.K2, rig.R, rig.T, rng);
    const PairDetection d = detect_pair("pose" + std::to_string(i), left, right, rig.image_size, o);
    ASSERT_TRUE(d.view.has_value()) << d.name << ": " << d.rejection;
    views.push_back(*d.view);
  }
  auto c = calibrate_stereo(views, rig.image_size, o);
  ASSERT_TRUE(c.ok()) << c.error().message;
  // Rendered edges, blur and grey-level noise: the SB finder places corners to ~0.1 px per coordinate here
  // (0.16 px RMS measured); a wrong corner order or pixel convention between the views costs pixels.
  EXPECT_LT(c->rms, 0.25);
  EXPECT_EQ(c->used_views, 12);
  EXPECT_NEAR(c->camera.K1(0, 0), rig.K1(0, 0), 0.005 * rig.K1(0, 0));
  EXPECT_NEAR(c->camera.K2(1, 1), rig.K2(1, 1), 0.005 * rig.K2(1, 1));
  EXPECT_NEAR(c->camera.K1(0, 2), rig.K1(0, 2), 3.0);
  EXPECT_NEAR(c->camera.K1(1, 2), rig.K1(1, 2), 3.0);
  EXPECT_NEAR(c->camera.baseline(), sim->baseline(), 0.005 * sim->baseline());
  EXPECT_LT(cv::norm(c->camera.D1), 0.05);
}

TEST(ChessboardPipeline, RejectsPairsWithoutTheBoardOrOfTheWrongSize) {
  CalibrationOptions o;
  const cv::Mat blank(480, 640, CV_8U, cv::Scalar(128));
  const PairDetection none = detect_pair("blank", blank, blank, blank.size(), o);
  EXPECT_FALSE(none.view.has_value());
  EXPECT_EQ(none.rejection, "board 9x6 not found in either image");

  const cv::Mat small(240, 320, CV_8U, cv::Scalar(128));
  const PairDetection mismatch = detect_pair("mixed", blank, small, blank.size(), o);
  EXPECT_EQ(mismatch.rejection, "size mismatch: left 640x480, right 320x240");
  const PairDetection other = detect_pair("other", small, small, blank.size(), o);
  EXPECT_EQ(other.rejection, "image size 320x240 differs from the calibration's 640x480");
}

TEST(ChessboardPipeline, FindsTheBoardInOneImageOnlyAndSaysWhich) {
  testing::Rig rig;
  rig.image_size = {640, 480};
  rig.K1 = rig.K2 = cv::Matx33d(520, 0, 320, 0, 520, 240, 0, 0, 1);
  rig.T = {-0.1, 0, 0};
  CalibrationOptions o;
  const std::vector<testing::BoardPose> poses = testing::board_poses(rig, o, 1, 0.6, 0.9, 2);
  ASSERT_EQ(poses.size(), 1u);
  cv::RNG rng(1);
  const cv::Mat left = testing::render_board(rig, o, poses[0], rig.K1, cv::Matx33d::eye(), {0, 0, 0}, rng);
  const cv::Mat blank(rig.image_size, CV_8U, cv::Scalar(128));
  const PairDetection d = detect_pair("half", left, blank, rig.image_size, o);
  EXPECT_EQ(d.rejection, "board 9x6 not found in the right image");
  ASSERT_TRUE(d.left_corners.has_value());
  const cv::Mat picture = draw_pair_corners(left, blank, d, o.board_size, "half: rejected");
  EXPECT_EQ(picture.cols, 2 * rig.image_size.width);
  EXPECT_GT(picture.rows, rig.image_size.height);
  EXPECT_EQ(picture.type(), CV_8UC3);
}

// Issue 3 acceptance 3: RMS <= 0.5 px on OpenCV's 13 sample pairs. The board's square is 0.025 m, the size
// OpenCV's own left_intrinsics.yml beside the images records.
TEST(ChessboardPipeline, OpenCvSamplePairsCalibrateBelowHalfAPixel) {
  const fs::path dir = fs::path(LINELOC_SHARED_DATA) / "stereo";
  if (!fs::exists(dir / "left01.jpg")) GTEST_SKIP() << dir << " is absent (shared data not available)";
  std::vector<fs::path> left, right;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("left", 0) == 0 && e.path().extension() == ".jpg") left.push_back(e.path());
    if (name.rfind("right", 0) == 0 && e.path().extension() == ".jpg") right.push_back(e.path());
  }
  auto pairing = pair_images(left, right);
  ASSERT_TRUE(pairing.ok()) << pairing.error().message;
  ASSERT_EQ(pairing->pairs.size(), 13u);
  EXPECT_EQ(pairing->method, PairingMethod::kByNumber);
  CalibrationOptions o;
  o.square_size = 0.025;
  std::vector<CalibrationView> views;
  cv::Size size;
  for (const ImagePair& p : pairing->pairs) {
    const cv::Mat l = cv::imread(p.left.string()), r = cv::imread(p.right.string());
    ASSERT_FALSE(l.empty() || r.empty()) << p.left;
    if (size.area() == 0) size = l.size();
    const PairDetection d = detect_pair(p.left.filename().string(), l, r, size, o);
    if (d.view) views.push_back(*d.view);
  }
  auto c = calibrate_stereo(views, size, o);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_LE(c->rms, 0.5);
  EXPECT_GE(c->used_views, 10);
  // The right camera sits to the right: camera-1 x of camera 2's centre is positive, so T.x < 0.
  EXPECT_LT(c->camera.T[0], 0);
}

}  // namespace
}  // namespace lineloc::calib
