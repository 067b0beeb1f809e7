#include "core/stereo/column_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace lineloc {
namespace {

constexpr float kInvalid = std::numeric_limits<float>::infinity();

// A plane's disparity in a rectified view is affine in the pixel: d = a u + b v + c.
cv::Mat plane(cv::Size size, double a, double b, double c) {
  cv::Mat d(size, CV_32FC1);
  for (int v = 0; v < size.height; ++v)
    for (int u = 0; u < size.width; ++u) d.at<float>(v, u) = static_cast<float>(a * u + b * v + c);
  return d;
}

void add_disparity_noise(cv::Mat& d, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, sigma);
  for (int v = 0; v < d.rows; ++v)
    for (int u = 0; u < d.cols; ++u)
      if (std::isfinite(d.at<float>(v, u))) d.at<float>(v, u) += static_cast<float>(g(rng));
}

double rms_error(const cv::Mat& got, const cv::Mat& truth, int u) {
  double s = 0;
  int n = 0;
  for (int v = 0; v < got.rows; ++v) {
    if (!std::isfinite(truth.at<float>(v, u))) continue;
    const double e = got.at<float>(v, u) - truth.at<float>(v, u);
    s += e * e;
    ++n;
  }
  return std::sqrt(s / n);
}

TEST(ColumnFit, ANoisyFacadeColumnComesBackNearItsPlane) {
  const cv::Mat truth = plane({8, 200}, 0.01, 0.004, 4.7);  // a facade about 25 m away at f B = 118 px m
  cv::Mat noisy = truth.clone();
  add_disparity_noise(noisy, 0.22, 1);
  cv::Mat fitted, factor;
  ASSERT_TRUE(fit_disparity_columns(noisy, ColumnFitOptions{}, 1, fitted, factor).ok());
  for (int u = 0; u < truth.cols; ++u) {
    EXPECT_GT(rms_error(noisy, truth, u), 0.18);
    EXPECT_LT(rms_error(fitted, truth, u), 0.06) << "column " << u;
    // The fitted disparity is a line, so its sigma is a fraction of one pixel's, least in the middle.
    EXPECT_LT(factor.at<float>(100, u), factor.at<float>(0, u));
    EXPECT_LT(factor.at<float>(100, u), 0.5f);
    EXPECT_GE(factor.at<float>(100, u), ColumnFitOptions{}.min_sigma_factor);
  }
}

TEST(ColumnFit, AStepAndAKinkAreCutNotSmoothedOver) {
  // Rows 0-79: a far wall at 4 px; rows 80-159: a nearer one at 9 px (an occlusion edge); rows 160-239:
  // the ground, whose disparity grows row by row from where it meets that wall (a kink, no step).
  cv::Mat d(240, 1, CV_32FC1);
  for (int v = 0; v < 240; ++v) d.at<float>(v, 0) = v < 80 ? 4.0f : v < 160 ? 9.0f : 9.0f + 0.1f * (v - 159);
  const cv::Mat truth = d.clone();
  add_disparity_noise(d, 0.2, 2);
  cv::Mat fitted, factor;
  ASSERT_TRUE(fit_disparity_columns(d, ColumnFitOptions{}, 1, fitted, factor).ok());
  EXPECT_LT(rms_error(fitted, truth, 0), 0.1);
  for (int v : {10, 70, 90, 150, 170, 230}) {
    EXPECT_NEAR(fitted.at<float>(v, 0), truth.at<float>(v, 0), 0.15) << "row " << v;
    EXPECT_LT(factor.at<float>(v, 0), 1.0f) << "row " << v;
  }
}

TEST(ColumnFit, ClutterAndShortRunsKeepTheirMeasurements) {
  // A tree: disparities that no line fits; then a run shorter than min_run_px between invalid pixels.
  cv::Mat d(100, 1, CV_32FC1, cv::Scalar(kInvalid));
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> crown(6.0f, 8.0f);
  for (int v = 0; v < 60; ++v) d.at<float>(v, 0) = crown(rng);
  for (int v = 80; v < 86; ++v) d.at<float>(v, 0) = 5.0f + 0.01f * v;
  cv::Mat fitted, factor;
  ASSERT_TRUE(fit_disparity_columns(d, ColumnFitOptions{}, 1, fitted, factor).ok());
  int kept = 0;
  const double bound = 3 * ColumnFitOptions{}.max_rms_px;
  for (int v = 0; v < 100; ++v) {
    const float a = d.at<float>(v, 0), b = fitted.at<float>(v, 0);
    if (std::isfinite(a)) {
      EXPECT_LE(std::abs(b - a), bound + 1e-6) << "row " << v;  // a fit never moves a pixel further
      kept += a == b && factor.at<float>(v, 0) == 1.0f;
    } else {
      EXPECT_FALSE(std::isfinite(b));  // no pixel is made up
    }
  }
  EXPECT_GT(kept, 20);  // much of the crown is left as measured
  for (int v = 80; v < 86; ++v) EXPECT_EQ(fitted.at<float>(v, 0), d.at<float>(v, 0));
}

TEST(ColumnFit, OnlyEveryStrideThColumnIsFittedAndDisabledCopies) {
  cv::Mat d = plane({6, 120}, 0.0, 0.01, 5.0);
  add_disparity_noise(d, 0.2, 4);
  cv::Mat fitted, factor;
  ASSERT_TRUE(fit_disparity_columns(d, ColumnFitOptions{}, 3, fitted, factor).ok());
  for (int u = 0; u < 6; ++u) {
    const bool changed = cv::countNonZero(fitted.col(u) != d.col(u)) > 0;
    EXPECT_EQ(changed, u % 3 == 0) << "column " << u;
  }
  ColumnFitOptions off;
  off.enabled = false;
  ASSERT_TRUE(fit_disparity_columns(d, off, 1, fitted, factor).ok());
  EXPECT_EQ(cv::countNonZero(fitted != d), 0);
  EXPECT_EQ(cv::countNonZero(factor != 1.0f), 0);
}

TEST(ColumnFit, WithTheViewsGeometryOnlyRunsThatRiseLikeAWallAreFitted) {
  // A level camera (y down, so up is -y) 1.2 m above flat ground: the ground's disparity grows along the
  // column (d = B (v - cy) / h) as steadily as a wall's line would, but its points run along the ray.
  ColumnGeometry g;
  g.f = 500;
  g.cx = 0;
  g.cy = 100;
  g.baseline = 0.24;
  g.up = {0, -1, 0};
  cv::Mat d(240, 2, CV_32FC1, cv::Scalar(kInvalid));
  for (int v = 0; v < 100; ++v)
    d.at<float>(v, 0) = static_cast<float>(g.f * g.baseline / 10.0);  // a wall 10 m ahead
  for (int v = 110; v < 160; ++v) d.at<float>(v, 1) = static_cast<float>(g.baseline * (v - g.cy) / 1.2);
  const cv::Mat truth = d.clone();
  add_disparity_noise(d, 0.1, 5);
  cv::Mat fitted, factor;
  ASSERT_TRUE(fit_disparity_columns(d, ColumnFitOptions{}, 1, fitted, factor).ok());
  EXPECT_LT(factor.at<float>(135, 1), 1.0f);  // without the geometry the ground is fitted like a wall
  ASSERT_TRUE(fit_disparity_columns(d, ColumnFitOptions{}, 1, fitted, factor, &g).ok());
  EXPECT_LT(rms_error(fitted, truth, 0), 0.05);  // the wall is
  EXPECT_LT(factor.at<float>(50, 0), 0.5f);
  for (int v = 110; v < 160; ++v) {  // the ground is not
    EXPECT_EQ(fitted.at<float>(v, 1), d.at<float>(v, 1)) << "row " << v;
    EXPECT_EQ(factor.at<float>(v, 1), 1.0f) << "row " << v;
  }
}

TEST(ColumnFit, BadInputIsRefused) {
  cv::Mat fitted, factor;
  EXPECT_FALSE(fit_disparity_columns(cv::Mat(4, 4, CV_16SC1), ColumnFitOptions{}, 1, fitted, factor).ok());
  EXPECT_FALSE(fit_disparity_columns(cv::Mat(4, 4, CV_32FC1), ColumnFitOptions{}, 0, fitted, factor).ok());
  ColumnFitOptions o;
  o.min_run_px = 2;
  EXPECT_FALSE(validate(o).ok());
  o = {};
  o.max_rms_px = NAN;
  EXPECT_FALSE(validate(o).ok());
  o = {};
  o.correlation_px = 0.5;
  EXPECT_FALSE(validate(o).ok());
  o = {};
  o.min_sigma_factor = 0;
  EXPECT_FALSE(validate(o).ok());
  o = {};
  o.max_slant = -1;
  EXPECT_FALSE(validate(o).ok());
  EXPECT_TRUE(validate(ColumnFitOptions{}).ok());
}

}  // namespace
}  // namespace lineloc
