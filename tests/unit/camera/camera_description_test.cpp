#include "core/camera/camera_description.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgproc.hpp>

namespace lineloc {
namespace {

// Optical frame (z forward, x right, y down) of a camera looking along the head's x axis.
Eigen::Isometry3d forward_looking(double up) {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(0, -1, 0);
  r.col(1) = Eigen::Vector3d(0, 0, -1);
  r.col(2) = Eigen::Vector3d(1, 0, 0);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = Eigen::Vector3d(0.1, 0.12, up);
  return t;
}

CameraDescription example_camera() {
  CameraDescription c;
  c.image_size = {1280, 960};
  c.K1 = c.K2 = cv::Matx33d(983.0, 0, 643.6, 0, 983.0, 493.4, 0, 0, 1);
  c.D1 = cv::Mat::zeros(1, 5, CV_64F);
  c.D2 = cv::Mat::zeros(1, 5, CV_64F);
  c.D1.at<double>(0) = -0.01;
  c.R = cv::Matx33d::eye();
  c.T = {-0.24, 0, 0};
  c.rms = 0.21;
  c.T_head_camera = forward_looking(0.05);
  Eigen::Isometry3d base_head = Eigen::Isometry3d::Identity();
  base_head.translation() = Eigen::Vector3d(0.2, 0, 1.3);
  c.T_base_head = base_head;
  return c;
}

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / name;
}

void write_text(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

TEST(CameraDescription, RoundTripsEveryField) {
  const auto path = temp_file("camera_roundtrip.yaml");
  CameraDescription c = example_camera();
  c.pair = StereoPair::kNarrow;
  c.bayer = BayerTile::kRGGB;
  ASSERT_TRUE(write_camera_description(path, c).ok());
  auto back = read_camera_description(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->image_size, c.image_size);
  EXPECT_NEAR(back->K1(0, 2), 643.6, 1e-12);
  EXPECT_NEAR(back->D1.at<double>(0), -0.01, 1e-12);
  EXPECT_NEAR(back->baseline(), 0.24, 1e-12);
  EXPECT_NEAR(*back->rms, 0.21, 1e-12);
  EXPECT_EQ(back->pair, StereoPair::kNarrow);
  EXPECT_EQ(back->bayer, BayerTile::kRGGB);
  EXPECT_EQ(back->sensor_bytes, c.sensor_bytes);
  ASSERT_TRUE(back->T_base_head.has_value());
  EXPECT_TRUE(back->T_head_camera->isApprox(*c.T_head_camera));
}

TEST(CameraDescription, CalibrationOnlyFileHasNoExtrinsics) {
  const auto path = temp_file("camera_calib_only.yaml");
  CameraDescription c = example_camera();
  c.T_head_camera.reset();
  c.T_base_head.reset();
  c.rms.reset();
  ASSERT_TRUE(write_camera_description(path, c).ok());
  auto back = read_camera_description(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_FALSE(back->T_head_camera.has_value());
  EXPECT_FALSE(back->rms.has_value());
}

// Writes `example_camera()` and then edits one line, so each case breaks exactly one thing.
std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(CameraDescription, ErrorsNameFileKeyAndReason) {
  const auto good = temp_file("camera_good.yaml");
  ASSERT_TRUE(write_camera_description(good, example_camera()).ok());
  const std::string text = read_all(good);
  struct Case {
    std::string from, to, key;
  };
  const std::vector<Case> cases = {
      {"image_size", "image_sizes", "image_size: missing"},
      {"pair: wide", "pair: fisheye", "pair:"},
      {"bayer: GBRG", "bayer: XXXX", "bayer:"},
      {"- right", "- left", "sensor_bytes: sensor left named twice"},
      {"K1: !!opencv-matrix", "K1x: !!opencv-matrix", "K1: missing"},
  };
  for (const Case& c : cases) {
    std::string broken = text;
    const auto at = broken.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    broken.replace(at, c.from.size(), c.to);
    const auto path = temp_file("camera_broken.yaml");
    write_text(path, broken);
    auto r = read_camera_description(path);
    ASSERT_FALSE(r.ok()) << c.from;
    EXPECT_NE(r.error().message.find(path.string()), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find(c.key), std::string::npos) << r.error().message;
  }
}

TEST(CameraDescription, RejectsNonRotationAndZeroBaseline) {
  CameraDescription c = example_camera();
  c.R = cv::Matx33d(1, 0.2, 0, 0, 1, 0, 0, 0, 1);
  EXPECT_FALSE(validate_camera_description(c, "x").ok());
  c = example_camera();
  c.T = {0, 0, 0};
  auto s = validate_camera_description(c, "x");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("T:"), std::string::npos);
}

TEST(CameraDescription, MissingAndGarbageFiles) {
  EXPECT_FALSE(read_camera_description(temp_file("no_such_camera.yaml")).ok());
  const auto path = temp_file("camera_garbage.yaml");
  write_text(path, "%YAML:1.0\n---\nK1: [1, 2\n");
  auto r = read_camera_description(path);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find(path.string()), std::string::npos);
}

TEST(CameraDescription, NarrowPairNeedsTheMiddleSensor) {
  CameraDescription c = example_camera();
  c.pair = StereoPair::kNarrow;
  c.sensor_bytes = {Sensor::kRight, Sensor::kLeft};  // a 16-bit frame carries only the wide pair
  auto s = validate_camera_description(c, "x");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("middle"), std::string::npos);
}

TEST(CameraDescription, BayerCodesDecodeSyntheticMosaics) {
  for (BayerTile tile : {BayerTile::kGBRG, BayerTile::kGRBG, BayerTile::kRGGB, BayerTile::kBGGR}) {
    const std::string name = to_string(tile);
    cv::Mat mosaic(8, 8, CV_8U);
    for (int y = 0; y < 8; ++y) {
      for (int x = 0; x < 8; ++x) {
        const char colour = name[(y % 2) * 2 + (x % 2)];
        mosaic.at<uchar>(y, x) = colour == 'R' ? 200 : colour == 'G' ? 100 : 30;
      }
    }
    cv::Mat bgr;
    cv::cvtColor(mosaic, bgr, opencv_bayer_to_bgr(tile));
    const cv::Vec3b p = bgr.at<cv::Vec3b>(4, 4);
    EXPECT_EQ(p[2], 200) << name;
    EXPECT_EQ(p[1], 100) << name;
    EXPECT_EQ(p[0], 30) << name;
  }
}

TEST(CameraDescription, ViewTransformFollowsPanLeftTiltUp) {
  const CameraDescription c = example_camera();
  const Eigen::Vector3d forward(0, 0, 1);  // optical axis
  const Eigen::Vector3d straight = base_from_camera(c, 0, 0).linear() * forward;
  EXPECT_TRUE(straight.isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  const Eigen::Vector3d left = base_from_camera(c, M_PI / 2, 0).linear() * forward;
  EXPECT_TRUE(left.isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  const Eigen::Vector3d up = base_from_camera(c, 0, 20 * M_PI / 180).linear() * forward;
  EXPECT_GT(up.z(), 0.3);
  EXPECT_NEAR(up.z(), std::sin(20 * M_PI / 180), 1e-12);
}

TEST(CameraDescription, SensorMapMatchesCoding) {
  CameraDescription c = example_camera();
  auto rgb = sensor_map_for(c, ColourCoding::kRgb8);
  ASSERT_TRUE(rgb.ok());
  EXPECT_EQ(rgb->byte_to_sensor[2], Sensor::kLeft);
  EXPECT_FALSE(sensor_map_for(c, ColourCoding::kRaw16).ok());
}

}  // namespace
}  // namespace lineloc

namespace lineloc {
namespace {

TEST(CameraDescription, ShippedSimCameraLoadsAndLooksForwardAndUp) {
  auto c = read_camera_description(std::filesystem::path(LINELOC_CONFIG_DIR) / "cameras/xb3_sim.yaml");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->image_size, cv::Size(1280, 960));
  EXPECT_NEAR(c->baseline(), 0.24, 1e-12);
  const Eigen::Isometry3d view = base_from_camera(*c, 0, 20 * M_PI / 180);
  const Eigen::Vector3d axis = view.linear() * Eigen::Vector3d(0, 0, 1);
  EXPECT_GT(axis.x(), 0.9);
  EXPECT_NEAR(axis.z(), std::sin(20 * M_PI / 180), 1e-9);
  EXPECT_GT(view.translation().z(), 1.3);  // above the head: the camera sits over the tilt axis
}

}  // namespace
}  // namespace lineloc
