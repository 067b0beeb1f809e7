// Middlebury Aloe from ../shared/data (skips without it): lineloc's matcher at the sample's range must keep
// its dense bad-2.0 under issue 3's 10% and its measured pixels mostly right.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/ximgproc/disparity_filter.hpp>

#include "core/stereo/disparity_eval.hpp"
#include "core/stereo/disparity_matcher.hpp"

namespace lineloc {
namespace {

TEST(Aloe, DenseBad2UnderTenPercentMeasuredMostlyRight) {
  const std::filesystem::path dir = std::filesystem::path(LINELOC_SHARED_DATA) / "stereo";
  if (!std::filesystem::exists(dir / "aloeGT.png")) GTEST_SKIP() << "no Middlebury Aloe in " << dir;
  const cv::Mat left = cv::imread((dir / "aloeL.jpg").string(), cv::IMREAD_COLOR);
  const cv::Mat right = cv::imread((dir / "aloeR.jpg").string(), cv::IMREAD_COLOR);
  cv::Mat gt;
  ASSERT_EQ(cv::ximgproc::readGT((dir / "aloeGT.png").string(), gt), 0);
  DisparityOptions o;
  o.num_disparities = 160;
  auto m = DisparityMatcher::create(o);
  ASSERT_TRUE(m.ok());
  cv::Mat measured, filled;
  ASSERT_TRUE(m->compute(left, right, measured, &filled).ok());
  const cv::Rect roi = matcher_roi(left.size(), 0, 160, 3);
  auto dense = score_disparity(gt, filled, roi, 2.0);
  auto sparse = score_disparity(gt, measured, roi, 2.0);
  ASSERT_TRUE(dense.ok() && sparse.ok());
  EXPECT_LE(dense->bad_percent, 10.0);
  // The texture check (on by default) gives up Aloe's blank background, about a tenth of the ROI.
  EXPECT_GT(sparse->density, 0.7);
  EXPECT_LT(sparse->valid_bad_percent, 5.0);
  // Holes count as bad in the sample's metric: the measured map scores worse than its own valid pixels.
  EXPECT_GT(sparse->bad_percent, sparse->valid_bad_percent);
}

}  // namespace
}  // namespace lineloc
