#include "core/scan/image_scan_builder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <random>

namespace lineloc {
namespace {

// A small rig: 320x240, f = 250 px, wide pair 0.24 m, looking forward from 1.3 m (head) with the camera
// 0.05 m ahead of the pan axis. A fronto-parallel textured plane at Z = 5 m has disparity 250 * 0.24 / 5
// = 12 px exactly.
CameraDescription small_rig() {
  CameraDescription c;
  c.image_size = {320, 240};
  c.K1 = c.K2 = cv::Matx33d(250, 0, 160, 0, 250, 120, 0, 0, 1);
  c.D1 = cv::Mat::zeros(1, 5, CV_64F);
  c.D2 = cv::Mat::zeros(1, 5, CV_64F);
  c.R = cv::Matx33d::eye();
  c.T = {-0.24, 0, 0};
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(0, -1, 0);
  r.col(1) = Eigen::Vector3d(0, 0, -1);
  r.col(2) = Eigen::Vector3d(1, 0, 0);
  Eigen::Isometry3d head_camera = Eigen::Isometry3d::Identity();
  head_camera.linear() = r;
  head_camera.translation() = Eigen::Vector3d(0.05, 0.12, 0);
  Eigen::Isometry3d base_head = Eigen::Isometry3d::Identity();
  base_head.translation() = Eigen::Vector3d(0, 0, 1.3);
  c.T_head_camera = head_camera;
  c.T_base_head = base_head;
  return c;
}

// GBRG mosaic of a BGR image: row 0 G B, row 1 R G.
cv::Mat mosaic_gbrg(const cv::Mat& bgr) {
  cv::Mat m(bgr.size(), CV_8U);
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      const bool even_row = y % 2 == 0, even_col = x % 2 == 0;
      m.at<uchar>(y, x) = even_row ? (even_col ? p[1] : p[0]) : (even_col ? p[2] : p[1]);
    }
  }
  return m;
}

// An RGB8 frame: byte 0 = right, 1 = middle, 2 = left (the default sensor map).
std::vector<uint8_t> interleave(const cv::Mat& right, const cv::Mat& middle, const cv::Mat& left) {
  std::vector<uint8_t> raw(static_cast<size_t>(left.total()) * 3);
  for (int i = 0; i < static_cast<int>(left.total()); ++i) {
    raw[3 * i + 0] = right.data[i];
    raw[3 * i + 1] = middle.data[i];
    raw[3 * i + 2] = left.data[i];
  }
  return raw;
}

// A textured plane at 5 m seen by both sensors: the right view is the left one shifted by 12 px.
std::vector<uint8_t> plane_frame() {
  cv::Mat texture(240, 320 + 12, CV_8UC3);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  for (auto it = texture.begin<cv::Vec3b>(); it != texture.end<cv::Vec3b>(); ++it) {
    const uchar g = static_cast<uchar>(byte(rng));
    *it = cv::Vec3b(g, g, g);
  }
  cv::GaussianBlur(texture, texture, cv::Size(3, 3), 0.8);
  const cv::Mat left = texture(cv::Rect(0, 0, 320, 240)).clone();
  const cv::Mat right = texture(cv::Rect(12, 0, 320, 240)).clone();
  return interleave(mosaic_gbrg(right), mosaic_gbrg(left), mosaic_gbrg(left));
}

ImageScanOptions full_resolution() {
  ImageScanOptions o;
  o.stereo.scale = 1.0;
  o.stereo.reprojection.min_range = 1.0;
  return o;
}

double counter = 0;
double fake_clock() { return counter += 0.001; }

TEST(ImageScanBuilder, PlaneAtFiveMetresLandsFiveMetresAhead) {
  auto builder = ImageScanBuilder::create(small_rig(), full_resolution(), nullptr);
  ASSERT_TRUE(builder.ok()) << builder.error().message;
  const std::vector<uint8_t> raw = plane_frame();
  RawFrameLayout layout{ColourCoding::kRgb8, 320, 240, default_sensor_map(ColourCoding::kRgb8)};
  const RawView views[] = {{raw, layout, 0.0, 0.0}, {raw, layout, M_PI / 2, 0.0}};
  ScanStageTimes times;
  auto scan = (*builder)->build(views, 12.5, serial_executor(), fake_clock, &times);
  ASSERT_TRUE(scan.ok()) << scan.error().message;
  EXPECT_EQ(scan->t, 12.5);
  ASSERT_GT(scan->points.size(), 2000u);
  EXPECT_GT(times.disparity, 0);
  EXPECT_GT(times.total(), times.disparity);
  // View 0 looks along +x, view 1 (pan 90 deg, left) along +y: split the points by direction.
  std::vector<float> ahead, left, sigma;
  for (const ScanPoint& p : scan->points) {
    EXPECT_EQ(p.building, 1.0f);  // no classifier: every point counts
    sigma.push_back(p.range_sigma);
    (p.x > std::abs(p.y) ? ahead : left).push_back(p.x > std::abs(p.y) ? p.x : p.y);
  }
  ASSERT_GT(ahead.size(), 1000u);
  ASSERT_GT(left.size(), 1000u);
  std::nth_element(ahead.begin(), ahead.begin() + ahead.size() / 2, ahead.end());
  std::nth_element(left.begin(), left.begin() + left.size() / 2, left.end());
  EXPECT_NEAR(ahead[ahead.size() / 2], 5.05, 0.1);  // depth 5 m plus the camera's 0.05 m ahead of the axis
  EXPECT_NEAR(left[left.size() / 2], 5.05, 0.1);
  // A measured point's depth sigma is Z^2 sigma_d / (f B) at the rectified f: 25 * 0.25 / (250 * 0.24). The
  // plane's columns are fitted with lines, which leaves a fraction of that, never below min_sigma_factor.
  const double measured_sigma = 25.0 * 0.25 / 60.0;
  std::nth_element(sigma.begin(), sigma.begin() + sigma.size() / 2, sigma.end());
  EXPECT_LT(sigma[sigma.size() / 2], 0.5 * measured_sigma);
  EXPECT_GE(*std::min_element(sigma.begin(), sigma.end()),
            0.99 * ColumnFitOptions{}.min_sigma_factor * measured_sigma);

  ImageScanOptions unfitted = full_resolution();
  unfitted.stereo.column_fit.enabled = false;
  auto raw_builder = ImageScanBuilder::create(small_rig(), unfitted, nullptr);
  ASSERT_TRUE(raw_builder.ok());
  auto raw_scan = (*raw_builder)->build(views, 12.5, serial_executor(), fake_clock);
  ASSERT_TRUE(raw_scan.ok());
  sigma.clear();
  for (const ScanPoint& p : raw_scan->points) sigma.push_back(p.range_sigma);
  std::nth_element(sigma.begin(), sigma.begin() + sigma.size() / 2, sigma.end());
  EXPECT_NEAR(sigma[sigma.size() / 2], measured_sigma, 0.01);
}

TEST(ImageScanBuilder, SerialAndParallelRunsGiveTheSamePoints) {
  auto a = ImageScanBuilder::create(small_rig(), full_resolution(), nullptr);
  auto b = ImageScanBuilder::create(small_rig(), full_resolution(), nullptr);
  ASSERT_TRUE(a.ok() && b.ok());
  const std::vector<uint8_t> raw = plane_frame();
  RawFrameLayout layout{ColourCoding::kRgb8, 320, 240, default_sensor_map(ColourCoding::kRgb8)};
  const RawView views[] = {{raw, layout, 0.0, 0.0}, {raw, layout, 1.0, 0.3}, {raw, layout, 2.0, 0.35}};
  auto sa = (*a)->build(views, 0, serial_executor(), fake_clock);
  auto sb = (*b)->build(views, 0, OpenCvExecutor(1), fake_clock);
  ASSERT_TRUE(sa.ok() && sb.ok());
  ASSERT_EQ(sa->points.size(), sb->points.size());
  for (size_t i = 0; i < sa->points.size(); i += 97) {
    EXPECT_EQ(sa->points[i].x, sb->points[i].x);
    EXPECT_EQ(sa->points[i].z, sb->points[i].z);
  }
}

TEST(ImageScanBuilder, WrongFramesFailTheScanNamingTheView) {
  auto builder = ImageScanBuilder::create(small_rig(), full_resolution(), nullptr);
  ASSERT_TRUE(builder.ok());
  const std::vector<uint8_t> raw = plane_frame();
  RawFrameLayout layout{ColourCoding::kRgb8, 320, 240, default_sensor_map(ColourCoding::kRgb8)};
  const std::vector<uint8_t> truncated(raw.begin(), raw.begin() + raw.size() / 2);
  RawFrameLayout wrong_size = layout;
  wrong_size.width = 640;
  for (const RawView& bad : {RawView{truncated, layout, 0, 0}, RawView{raw, wrong_size, 0, 0}}) {
    const RawView views[] = {{raw, layout, 0, 0}, bad};
    auto scan = (*builder)->build(views, 0, serial_executor(), fake_clock);
    ASSERT_FALSE(scan.ok());
    EXPECT_NE(scan.error().message.find("view 1"), std::string::npos) << scan.error().message;
  }
}

// What the classifier sees: the rectified left view. The rig's cameras are ideal, so it is the rendered
// left texture up to debayering (and the rectification's sub-pixel resampling at alpha 0).
TEST(ImageScanBuilder, RectifiedLeftViewIsTheLeftTexture) {
  auto builder = ImageScanBuilder::create(small_rig(), full_resolution(), nullptr);
  ASSERT_TRUE(builder.ok());
  const std::vector<uint8_t> raw = plane_frame();
  RawFrameLayout layout{ColourCoding::kRgb8, 320, 240, default_sensor_map(ColourCoding::kRgb8)};
  cv::Mat view;
  ASSERT_TRUE((*builder)->rectified_left_view({raw, layout, 0, 0}, view).ok());
  ASSERT_EQ(view.size(), (*builder)->rectifier().geometry().size);
  ASSERT_EQ(view.type(), CV_8UC3);
  // The left sensor's bytes (byte 2) undone: the same frame with the left texture replaced by flat grey
  // must give a flat view, and the textured one must not.
  cv::Scalar mean, sd;
  cv::meanStdDev(view(cv::Rect(20, 20, 280, 200)), mean, sd);
  EXPECT_GT(sd[0], 20);
  std::vector<uint8_t> flat = raw;
  for (size_t i = 2; i < flat.size(); i += 3) flat[i] = 128;
  cv::Mat flat_view;
  ASSERT_TRUE((*builder)->rectified_left_view({flat, layout, 0, 0}, flat_view).ok());
  cv::meanStdDev(flat_view(cv::Rect(20, 20, 280, 200)), mean, sd);
  EXPECT_LT(sd[0], 1.0);
  EXPECT_NEAR(mean[0], 128, 1.0);
  RawFrameLayout wrong = layout;
  wrong.width = 640;
  auto s = (*builder)->rectified_left_view({raw, wrong, 0, 0}, view);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("calibration is for 320x240"), std::string::npos) << s.error().message;
}

TEST(ImageScanBuilder, NeedsTheExtrinsics) {
  CameraDescription c = small_rig();
  c.T_base_head.reset();
  auto builder = ImageScanBuilder::create(c, full_resolution(), nullptr);
  ASSERT_FALSE(builder.ok());
  EXPECT_NE(builder.error().message.find("T_base_head"), std::string::npos);
}

}  // namespace
}  // namespace lineloc
