#include "core/stereo/reprojection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>

namespace lineloc {
namespace {

RectifiedGeometry geometry() {
  RectifiedGeometry g;
  g.size = {64, 48};
  g.f = 500.0;
  g.cx = 31.5;
  g.cy = 23.5;
  g.baseline = 0.2;
  return g;
}

TEST(Reprojection, KnownDisparityGivesDepthFbOverD) {
  const RectifiedGeometry g = geometry();
  cv::Mat d(g.size, CV_32FC1, cv::Scalar(10.0f));
  d.at<float>(5, 7) = std::numeric_limits<float>::infinity();
  ReprojectionOptions o;
  o.stride = 1;
  o.sigma_disparity_px = 0.5;
  std::vector<StereoPoint> pts;
  ASSERT_TRUE(reproject_disparity(d, g, o, pts).ok());
  ASSERT_EQ(pts.size(), static_cast<size_t>(64 * 48 - 1));  // the inf pixel gives no point
  for (const StereoPoint& p : pts) {
    ASSERT_NEAR(p.xyz[2], 10.0, 1e-4);  // f B / d = 500 * 0.2 / 10
    ASSERT_NEAR(p.xyz[0], (p.u - g.cx) * 10.0 / g.f, 1e-4);
    ASSERT_NEAR(p.xyz[1], (p.v - g.cy) * 10.0 / g.f, 1e-4);
    ASSERT_NEAR(p.range_sigma, 100.0 * 0.5 / 100.0, 1e-5);  // Z^2 sigma_d / (f B)
    ASSERT_FALSE(p.u == 7 && p.v == 5);
  }
}

TEST(Reprojection, RangeCutAndStride) {
  const RectifiedGeometry g = geometry();
  cv::Mat d(g.size, CV_32FC1, cv::Scalar(10.0f));  // Z = 10 m
  d(cv::Rect(0, 0, 32, 48)).setTo(2.0f);           // Z = 50 m: beyond max_range
  ReprojectionOptions o;
  o.stride = 1;
  o.max_range = 40.0;
  std::vector<StereoPoint> pts;
  ASSERT_TRUE(reproject_disparity(d, g, o, pts).ok());
  EXPECT_EQ(pts.size(), static_cast<size_t>(32 * 48));
  o.min_range = 11.0;
  ASSERT_TRUE(reproject_disparity(d, g, o, pts).ok());
  EXPECT_TRUE(pts.empty());
  o = ReprojectionOptions{};
  o.stride = 4;
  ASSERT_TRUE(reproject_disparity(d, g, o, pts).ok());
  EXPECT_EQ(pts.size(), static_cast<size_t>(8 * 12));  // right half of a 16 x 12 grid
  for (const StereoPoint& p : pts) ASSERT_TRUE(p.u % 4 == 0 && p.v % 4 == 0);
}

TEST(Reprojection, RotatesBackIntoCameraOneAndReusesCapacity) {
  RectifiedGeometry g = geometry();
  cv::Mat r;
  cv::Rodrigues(cv::Vec3d(0.02, 0.15, -0.01), r);
  g.R1 = cv::Matx33d(r);
  cv::Mat d(g.size, CV_32FC1, cv::Scalar(20.0f));
  std::vector<StereoPoint> pts;
  pts.reserve(64 * 48);
  const StereoPoint* data = pts.data();
  ASSERT_TRUE(reproject_disparity(d, g, ReprojectionOptions{}, pts).ok());
  EXPECT_EQ(pts.data(), data);
  for (const StereoPoint& p : pts) {
    const cv::Vec3d in_rectified = g.R1 * cv::Vec3d(p.xyz);
    ASSERT_NEAR(in_rectified[2], 5.0, 1e-4);
    ASSERT_NEAR(in_rectified[0], (p.u - g.cx) * 5.0 / g.f, 1e-4);
  }
}

TEST(Reprojection, SigmaFactorsScaleEachPointsRangeSigma) {
  const RectifiedGeometry g = geometry();
  cv::Mat d(g.size, CV_32FC1, cv::Scalar(10.0f));
  cv::Mat factor(g.size, CV_32FC1, cv::Scalar(1.0f));
  factor.at<float>(4, 6) = 0.25f;
  ReprojectionOptions o;
  o.stride = 2;
  o.sigma_disparity_px = 0.5;
  std::vector<StereoPoint> pts;
  ASSERT_TRUE(reproject_disparity(d, g, o, pts, &factor).ok());
  int scaled = 0;
  for (const StereoPoint& p : pts) {
    const double expected = (p.u == 6 && p.v == 4 ? 0.25 : 1.0) * 0.5;  // Z^2 sigma_d / (f B) = 0.5
    ASSERT_NEAR(p.range_sigma, expected, 1e-5);
    scaled += p.u == 6 && p.v == 4;
  }
  EXPECT_EQ(scaled, 1);
  cv::Mat small(4, 4, CV_32FC1, cv::Scalar(1.0f));
  EXPECT_FALSE(reproject_disparity(d, g, o, pts, &small).ok());
}

TEST(Reprojection, RejectsWrongInputs) {
  const RectifiedGeometry g = geometry();
  std::vector<StereoPoint> pts;
  cv::Mat wrong_size(10, 10, CV_32FC1, cv::Scalar(1));
  EXPECT_FALSE(reproject_disparity(wrong_size, g, ReprojectionOptions{}, pts).ok());
  cv::Mat wrong_type(g.size, CV_16SC1, cv::Scalar(1));
  EXPECT_FALSE(reproject_disparity(wrong_type, g, ReprojectionOptions{}, pts).ok());
  ReprojectionOptions o;
  o.stride = 1;
  o.max_range = 1.0;  // below min_range
  cv::Mat d(g.size, CV_32FC1, cv::Scalar(1));
  auto s = reproject_disparity(d, g, o, pts);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("max_range"), std::string::npos);
}

}  // namespace
}  // namespace lineloc
