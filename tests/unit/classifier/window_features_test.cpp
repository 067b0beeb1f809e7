#include "core/classifier/window_features.hpp"

#include <gtest/gtest.h>

#include "core/classifier/window_descriptors.hpp"
#include "tests/unit/classifier/synthetic_scenes.hpp"

namespace lineloc {
namespace {

cv::Mat features_of(const cv::Mat& bgr, FeatureSet set, int window = 16) {
  FeatureOptions options;
  options.set = set;
  options.window = window;
  FeatureWorkspace ws;
  cv::Mat f;
  EXPECT_TRUE(compute_window_features(bgr, options, ws, f).ok());
  return f;
}

double mean_of(const cv::Mat& f, int column) { return cv::mean(f.col(column))[0]; }

TEST(ClassifierWindowFeaturesTest, GridCoversTheRemainderWithEdgeWindows) {
  EXPECT_EQ(window_grid({480, 360}, 16), cv::Size(30, 23));
  EXPECT_EQ(window_grid({640, 480}, 16), cv::Size(40, 30));
  EXPECT_EQ(window_grid({17, 1}, 16), cv::Size(2, 1));
  const cv::Mat f = features_of(testing::facade({40, 33}, 0), FeatureSet::kExtended);
  EXPECT_EQ(f.rows, 3 * 3);
  EXPECT_EQ(f.cols, feature_count(FeatureSet::kExtended));
  EXPECT_EQ(static_cast<int>(feature_names(FeatureSet::kExtended).size()), f.cols);
  EXPECT_EQ(features_of(testing::facade({40, 33}, 0), FeatureSet::kPaper).cols, 6);
}

TEST(ClassifierWindowFeaturesTest, FacadeIsStraightAndAlignedFoliageIsNot) {
  const cv::Mat facade = features_of(testing::facade({128, 128}, 1), FeatureSet::kExtended);
  const cv::Mat foliage = features_of(testing::foliage({128, 128}, 1), FeatureSet::kExtended);
  // Window panes give edges in two directions only; smoothed noise gives dense edges of every direction
  // (so many that its Hough peak is high by count alone: the straight-line test below checks the peak).
  EXPECT_GT(mean_of(foliage, kEdgeDensity), mean_of(facade, kEdgeDensity));
  EXPECT_GT(mean_of(facade, kCoherence), mean_of(foliage, kCoherence));
  EXPECT_LT(mean_of(facade, kEdgeDirVariance), mean_of(foliage, kEdgeDirVariance));
  EXPECT_GT(mean_of(foliage, kLbp0 + 9), 2 * mean_of(facade, kLbp0 + 9));  // non-uniform patterns
  EXPECT_GT(mean_of(foliage, kChromaG), mean_of(facade, kChromaG));
  EXPECT_LT(mean_of(foliage, kLabA), mean_of(facade, kLabA));  // green: negative a*
}

TEST(ClassifierWindowFeaturesTest, UniformImageHasNoEdgesAndEqualChroma) {
  const cv::Mat f = features_of(cv::Mat(32, 32, CV_8UC3, cv::Scalar(100, 100, 100)), FeatureSet::kPaper);
  for (int i = 0; i < f.rows; ++i) {
    EXPECT_FLOAT_EQ(f.at<float>(i, kEdgeDensity), 0.f);
    EXPECT_FLOAT_EQ(f.at<float>(i, kHoughPeak), 0.f);
    EXPECT_FLOAT_EQ(f.at<float>(i, kEdgeDirVariance), 1.f);  // undefined direction counts as spread
    EXPECT_NEAR(f.at<float>(i, kChromaR), 1 / 3.f, 1e-6);
  }
}

TEST(ClassifierWindowFeaturesTest, AStraightLineFillsOneHoughBin) {
  cv::Mat img(16, 16, CV_8UC3, cv::Scalar(0, 0, 0));
  img.colRange(8, 16).setTo(cv::Scalar(255, 255, 255));  // one vertical edge through the window
  const cv::Mat f = features_of(img, FeatureSet::kPaper);
  EXPECT_GT(f.at<float>(0, kHoughPeak), 0.9f);  // all 16 rows of the edge in one (theta, rho) bin
  EXPECT_LT(f.at<float>(0, kEdgeDirVariance), 0.05f);
}

TEST(ClassifierWindowFeaturesTest, DeterministicAndWorkspaceReuseGivesTheSameAnswer) {
  FeatureOptions options;
  FeatureWorkspace ws;
  cv::Mat a, b, c;
  const cv::Mat img = testing::facade_and_foliage(3).bgr;
  ASSERT_TRUE(compute_window_features(img, options, ws, a).ok());
  ASSERT_TRUE(compute_window_features(testing::foliage({200, 100}, 2), options, ws, c).ok());
  ASSERT_TRUE(compute_window_features(img, options, ws, b).ok());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

TEST(ClassifierWindowFeaturesTest, RejectsWrongImagesAndOptions) {
  FeatureOptions options;
  FeatureWorkspace ws;
  cv::Mat f;
  EXPECT_FALSE(compute_window_features(cv::Mat(), options, ws, f).ok());
  EXPECT_FALSE(compute_window_features(cv::Mat(16, 16, CV_8UC1), options, ws, f).ok());
  options.window = 2;
  EXPECT_FALSE(compute_window_features(cv::Mat(16, 16, CV_8UC3), options, ws, f).ok());
  EXPECT_FALSE(parse_feature_set("fancy").ok());
  EXPECT_EQ(*parse_feature_set("paper"), FeatureSet::kPaper);
}

}  // namespace
}  // namespace lineloc
