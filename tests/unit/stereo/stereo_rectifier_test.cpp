#include "core/stereo/stereo_rectifier.hpp"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace lineloc {
namespace {

// A wide-pair-like calibration with distortion and a slightly rotated, slightly offset camera 2.
CameraDescription synthetic_camera() {
  CameraDescription c;
  c.image_size = {1280, 960};
  c.K1 = cv::Matx33d(983.0, 0, 643.6, 0, 983.0, 493.4, 0, 0, 1);
  c.K2 = cv::Matx33d(990.0, 0, 636.0, 0, 990.0, 489.0, 0, 0, 1);
  c.D1 = (cv::Mat_<double>(1, 5) << -0.05, 0.01, 0, 0, 0);
  c.D2 = (cv::Mat_<double>(1, 5) << -0.04, 0.008, 0, 0, 0);
  cv::Mat r;
  cv::Rodrigues(cv::Vec3d(0.01, -0.02, 0.005), r);
  c.R = cv::Matx33d(r);
  c.T = {-0.24, 0.002, 0.001};
  return c;
}

// A Gaussian blob (sigma 2 px) centred on where camera (K, D) at `scale` sees the camera-frame point X.
cv::Mat blob_image(const cv::Matx33d& K_full, const cv::Mat& D, double scale, cv::Size size,
                   const cv::Vec3d& X) {
  cv::Matx33d K = K_full;
  K(0, 0) *= scale;
  K(1, 1) *= scale;
  K(0, 2) = (K_full(0, 2) + 0.5) * scale - 0.5;
  K(1, 2) = (K_full(1, 2) + 0.5) * scale - 0.5;
  std::vector<cv::Point2d> px;
  cv::projectPoints(std::vector<cv::Point3d>{cv::Point3d(X)}, cv::Vec3d(), cv::Vec3d(), K, D, px);
  cv::Mat img(size, CV_8UC1);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const double r2 = (x - px[0].x) * (x - px[0].x) + (y - px[0].y) * (y - px[0].y);
      img.at<uint8_t>(y, x) = cv::saturate_cast<uint8_t>(250.0 * std::exp(-r2 / 8.0));
    }
  }
  return img;
}

cv::Point2d centroid(const cv::Mat& img) {
  const cv::Moments m = cv::moments(img);
  return {m.m10 / m.m00, m.m01 / m.m00};
}

class RectifierAtScale : public ::testing::TestWithParam<double> {};

TEST_P(RectifierAtScale, PointLandsOnOneRowAndMapsBackThroughR1) {
  const double scale = GetParam();
  const CameraDescription cam = synthetic_camera();
  auto rect = StereoRectifier::create(cam, scale);
  ASSERT_TRUE(rect.ok()) << rect.error().message;
  const cv::Size size = rect->input_size();
  ASSERT_EQ(size, cv::Size(static_cast<int>(1280 * scale), static_cast<int>(960 * scale)));
  const RectifiedGeometry& g = rect->geometry();
  EXPECT_NEAR(g.baseline, cv::norm(cam.T), 1e-9);
  EXPECT_EQ(g.size, size);

  const cv::Vec3d X1(0.5, -0.3, 6.0);  // camera-1 optical frame
  const cv::Vec3d X2 = cam.R * X1 + cam.T;
  const cv::Mat left = blob_image(cam.K1, cam.D1, scale, size, X1);
  const cv::Mat right = blob_image(cam.K2, cam.D2, scale, size, X2);
  cv::Mat left_r, right_r;
  ASSERT_TRUE(rect->rectify(left, right, left_r, right_r).ok());
  const cv::Point2d pl = centroid(left_r), pr = centroid(right_r);
  EXPECT_NEAR(pl.y, pr.y, 0.1) << "rectified rows differ";
  const double d = pl.x - pr.x;
  const double z = g.f * g.baseline / d;
  // Back from the rectified frame into camera 1 with R1^T.
  const cv::Vec3d rectified((pl.x - g.cx) * z / g.f, (pl.y - g.cy) * z / g.f, z);
  const cv::Vec3d back = g.R1.t() * rectified;
  EXPECT_LT(cv::norm(back - X1), 0.02 * 6.0 / scale) << back << " vs " << X1;
}

INSTANTIATE_TEST_SUITE_P(FullAndHalf, RectifierAtScale, ::testing::Values(1.0, 0.5));

TEST(StereoRectifier, ReusesCallerImagesAndRejectsWrongSizes) {
  auto rect = StereoRectifier::create(synthetic_camera(), 0.5);
  ASSERT_TRUE(rect.ok());
  cv::Mat a(480, 640, CV_8UC3, cv::Scalar::all(100)), lo, ro;
  ASSERT_TRUE(rect->rectify(a, a, lo, ro).ok());
  const uchar* data = lo.data;
  ASSERT_TRUE(rect->rectify(a, a, lo, ro).ok());
  EXPECT_EQ(lo.data, data);
  cv::Mat full(960, 1280, CV_8UC3);
  auto s = rect->rectify(full, full, lo, ro);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("1280x960"), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find("640x480"), std::string::npos) << s.error().message;
}

// Labels must land where their pixels' colours land: a full-resolution image of 24 px blocks whose grey
// value is the block's label, downscaled by area and rectified as the image path does, against the label
// image carried by rectify_left_labels. Away from block edges (where the colour interpolates) they agree.
TEST_P(RectifierAtScale, LabelsFollowTheirPixelsThroughRectification) {
  const double scale = GetParam();
  const CameraDescription cam = synthetic_camera();
  auto rect = StereoRectifier::create(cam, scale);
  ASSERT_TRUE(rect.ok()) << rect.error().message;
  cv::Mat labels(cam.image_size, CV_8UC1);
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x)
      labels.at<uint8_t>(y, x) = static_cast<uint8_t>(10 + ((x / 24) * 7 + (y / 24) * 13) % 240);
  cv::Mat image = labels;
  if (scale != 1.0) cv::resize(labels, image, rect->input_size(), 0, 0, cv::INTER_AREA);
  cv::Mat rectified, rectified_labels;
  ASSERT_TRUE(rect->rectify_left(image, rectified).ok());
  ASSERT_TRUE(rect->rectify_left_labels(labels, 255, rectified_labels).ok());
  ASSERT_EQ(rectified_labels.size(), rect->input_size());
  ASSERT_EQ(rectified_labels.type(), CV_8UC1);
  // Pixels whose 5x5 neighbourhood carries one label are block interiors.
  cv::Mat lo, hi;
  cv::erode(rectified_labels, lo, cv::Mat::ones(5, 5, CV_8U));
  cv::dilate(rectified_labels, hi, cv::Mat::ones(5, 5, CV_8U));
  int interior = 0, agree = 0;
  for (int y = 2; y < rectified.rows - 2; ++y) {
    for (int x = 2; x < rectified.cols - 2; ++x) {
      if (lo.at<uint8_t>(y, x) != hi.at<uint8_t>(y, x)) continue;
      ++interior;
      agree += std::abs(rectified.at<uint8_t>(y, x) - rectified_labels.at<uint8_t>(y, x)) <= 1;
    }
  }
  EXPECT_GT(interior, rectified.total() / 4);
  EXPECT_GT(agree, 0.995 * interior) << agree << " of " << interior;
}

TEST(StereoRectifier, LabelImagesMustBeFullSizeAndEightBit) {
  auto rect = StereoRectifier::create(synthetic_camera(), 0.5);
  ASSERT_TRUE(rect.ok());
  cv::Mat out;
  for (const cv::Mat& bad : {cv::Mat(480, 640, CV_8UC1, cv::Scalar(1)), cv::Mat(960, 1280, CV_8UC3)}) {
    auto s = rect->rectify_left_labels(bad, 11, out);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("expected 8-bit single-channel 1280x960"), std::string::npos)
        << s.error().message;
  }
  cv::Mat left(480, 640, CV_8UC3, cv::Scalar::all(100)), right = left.clone(), lo, ro, only;
  ASSERT_TRUE(rect->rectify(left, right, lo, ro).ok());
  ASSERT_TRUE(rect->rectify_left(left, only).ok());
  EXPECT_EQ(cv::norm(lo, only, cv::NORM_INF), 0);  // the left half of rectify(), exactly
}

TEST(StereoRectifier, InconsistentCalibrationsAreErrors) {
  auto expect_error = [](const CameraDescription& c, double scale, const std::string& fragment) {
    auto r = StereoRectifier::create(c, scale);
    ASSERT_FALSE(r.ok()) << "expected an error containing '" << fragment << "'";
    EXPECT_NE(r.error().message.find(fragment), std::string::npos) << r.error().message;
  };
  CameraDescription c = synthetic_camera();
  expect_error(c, 0.7, "scale");
  c.T = {0, 0, 0};
  expect_error(c, 1.0, "baseline");
  c.T = {0.24, 0, 0};  // camera 2 on the left: swapped sensors
  expect_error(c, 1.0, "swapped");
  c.T = {0, -0.24, 0};  // a vertical pair
  expect_error(c, 1.0, "side-by-side");
  c = synthetic_camera();
  c.R = cv::Matx33d(1, 0, 0, 0, 2, 0, 0, 0, 1);  // not a rotation
  EXPECT_FALSE(StereoRectifier::create(c, 1.0).ok());
  c = synthetic_camera();
  c.image_size = {1281, 960};  // cannot halve
  EXPECT_FALSE(StereoRectifier::create(c, 0.5).ok());
}

}  // namespace
}  // namespace lineloc
