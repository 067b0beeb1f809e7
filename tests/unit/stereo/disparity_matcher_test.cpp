#include "core/stereo/disparity_matcher.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace lineloc {
namespace {

// Random texture blurred a little, so that every block is distinctive but not aliasing.
cv::Mat texture(int w, int h, uint64_t seed) {
  cv::Mat t(h, w, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(t, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(t, t, cv::Size(3, 3), 0.8);
  return t;
}

// A fronto-parallel scene at `d` pixels: a point at left x shows in the right view at x - d.
void shifted_pair(int d, cv::Mat& left, cv::Mat& right) {
  const cv::Mat t = texture(320 + d, 160, 7);
  left = t(cv::Rect(0, 0, 320, 160)).clone();
  right = t(cv::Rect(d, 0, 320, 160)).clone();
}

DisparityOptions small_disparity_options() {
  DisparityOptions o;
  o.num_disparities = 32;
  return o;
}

TEST(DisparityMatcher, RecoversAKnownShift) {
  cv::Mat left, right;
  shifted_pair(11, left, right);
  auto m = DisparityMatcher::create(small_disparity_options());
  ASSERT_TRUE(m.ok()) << m.error().message;
  cv::Mat measured, filled;
  ASSERT_TRUE(m->compute(left, right, measured, &filled).ok());
  ASSERT_EQ(measured.type(), CV_32FC1);
  ASSERT_EQ(measured.size(), left.size());
  int valid = 0, right_value = 0, total = 0;
  for (int y = 8; y < 152; ++y) {
    for (int x = 40; x < 312; ++x) {
      ++total;
      const float d = measured.at<float>(y, x);
      if (!std::isfinite(d)) continue;
      ++valid;
      right_value += std::abs(d - 11.0f) <= 0.25f ? 1 : 0;
    }
  }
  EXPECT_GT(valid, 0.95 * total);
  EXPECT_GT(right_value, 0.98 * valid);
  // Columns left of the disparity range cannot be matched: they stay invalid (+inf, not 0 or negative).
  for (int y = 0; y < measured.rows; ++y) {
    for (int x = 0; x < 20; ++x) ASSERT_EQ(measured.at<float>(y, x), std::numeric_limits<float>::infinity());
  }
  // The filled output has no holes in a textured scene, and agrees with the measurement where it exists.
  EXPECT_EQ(disparity_density(filled), 1.0);
  EXPECT_NEAR(filled.at<float>(80, 100), 11.0f, 0.25f);
}

TEST(DisparityMatcher, UnmatchablePatchStaysInvalid) {
  cv::Mat left, right;
  shifted_pair(11, left, right);
  // What the left view sees at x 150..209 is replaced by something else in the right view (at x - 11).
  texture(60, 60, 99).copyTo(right(cv::Rect(139, 50, 60, 60)));
  auto m = DisparityMatcher::create(small_disparity_options());
  ASSERT_TRUE(m.ok());
  cv::Mat measured;
  ASSERT_TRUE(m->compute(left, right, measured).ok());
  const cv::Mat inside = measured(cv::Rect(160, 60, 40, 40));
  int right_value = 0;
  for (int y = 0; y < inside.rows; ++y) {
    for (int x = 0; x < inside.cols; ++x)
      right_value += std::abs(inside.at<float>(y, x) - 11.0f) <= 1.0f ? 1 : 0;
  }
  // Nothing there matches at 11 px: a few pixels near the patch's border may keep the surrounding shift
  // through SGBM's smoothing, the rest must be rejected rather than reported as a match.
  EXPECT_LT(right_value, 0.05 * static_cast<double>(inside.total()));
  EXPECT_LT(disparity_density(inside), 0.5);
}

TEST(DisparityMatcher, RejectsMismatchedViewsAndBadOptions) {
  auto m = DisparityMatcher::create(small_disparity_options());
  ASSERT_TRUE(m.ok());
  cv::Mat a(100, 200, CV_8UC1, cv::Scalar(0)), b(100, 201, CV_8UC1, cv::Scalar(0)), out;
  EXPECT_FALSE(m->compute(a, b, out).ok());
  cv::Mat narrow(100, 30, CV_8UC1, cv::Scalar(0));
  EXPECT_FALSE(m->compute(narrow, narrow, out).ok());
  cv::Mat floats(100, 200, CV_32FC1, cv::Scalar(0));
  EXPECT_FALSE(m->compute(floats, floats, out).ok());
  DisparityOptions o;
  o.num_disparities = 50;
  auto bad = DisparityMatcher::create(o);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("num_disparities"), std::string::npos);
  o = DisparityOptions{};
  o.block_size = 4;
  EXPECT_FALSE(DisparityMatcher::create(o).ok());
  o = DisparityOptions{};
  o.fill_median = 7;
  EXPECT_FALSE(DisparityMatcher::create(o).ok());
  o = DisparityOptions{};
  o.texture_threshold = -1;
  bad = DisparityMatcher::create(o);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("texture_threshold"), std::string::npos);
}

// A blank stretch (a plain wall) in a textured scene at 11 px: nothing along its rows tells one shift
// from another, so SGBM's smoothing fills it with the edges' disparity. The texture check must leave
// those pixels invalid, and keep the textured ones.
TEST(DisparityMatcher, TextureCheckInvalidatesBlankStretches) {
  cv::Mat left, right;
  shifted_pair(11, left, right);
  const cv::Rect blank(120, 40, 100, 80);
  left(blank).setTo(cv::Scalar(90));
  right(blank - cv::Point(11, 0)).setTo(cv::Scalar(90));
  DisparityOptions without = small_disparity_options();
  without.texture_threshold = 0;
  DisparityOptions with = small_disparity_options();
  ASSERT_GT(with.texture_threshold, 0) << "the check is on by default";
  auto plain = DisparityMatcher::create(without);
  auto checked = DisparityMatcher::create(with);
  ASSERT_TRUE(plain.ok() && checked.ok());
  cv::Mat guessed, measured;
  ASSERT_TRUE(plain->compute(left, right, guessed).ok());
  ASSERT_TRUE(checked->compute(left, right, measured).ok());
  // Inside the blank, away from its textured border by more than the block.
  const cv::Rect inner(blank.x + 6, blank.y + 6, blank.width - 12, blank.height - 12);
  EXPECT_GT(disparity_density(guessed(inner)), 0.5) << "without the check SGBM reports the blank as matched";
  EXPECT_EQ(disparity_density(measured(inner)), 0.0);
  // The textured rest keeps its matches.
  const cv::Rect textured(40, 8, 70, 144);
  EXPECT_GT(disparity_density(measured(textured)), 0.95);
  EXPECT_NEAR(measured.at<float>(80, 80), 11.0f, 0.25f);
  // The grey and colour paths agree.
  cv::Mat left3, right3, measured3;
  cv::cvtColor(left, left3, cv::COLOR_GRAY2BGR);
  cv::cvtColor(right, right3, cv::COLOR_GRAY2BGR);
  ASSERT_TRUE(checked->compute(left3, right3, measured3).ok());
  EXPECT_EQ(disparity_density(measured3(inner)), 0.0);
}

TEST(DisparityMatcher, WlsVariantMeasuresTheShiftToo) {
  cv::Mat left, right;
  shifted_pair(9, left, right);
  DisparityOptions o = small_disparity_options();
  o.wls = true;
  auto m = DisparityMatcher::create(o);
  ASSERT_TRUE(m.ok());
  cv::Mat measured, filled;
  ASSERT_TRUE(m->compute(left, right, measured, &filled).ok());
  EXPECT_GT(disparity_density(measured), 0.5);
  EXPECT_NEAR(measured.at<float>(80, 150), 9.0f, 0.5f);
}

TEST(FillHoles, TakesTheBackgroundSideOfEachHole) {
  const float inf = std::numeric_limits<float>::infinity();
  cv::Mat d = (cv::Mat_<float>(1, 8) << inf, 5, 5, inf, inf, 9, inf, 3);
  cv::Mat filled, scratch;
  fill_holes(d, 0, filled, scratch);
  const cv::Mat expected = (cv::Mat_<float>(1, 8) << 5, 5, 5, 5, 5, 9, 3, 3);
  EXPECT_EQ(cv::norm(filled, expected, cv::NORM_INF), 0.0);
  cv::Mat empty_row(1, 4, CV_32FC1, cv::Scalar(inf));
  fill_holes(empty_row, 3, filled, scratch);
  EXPECT_EQ(disparity_density(filled), 0.0);
}

}  // namespace
}  // namespace lineloc
