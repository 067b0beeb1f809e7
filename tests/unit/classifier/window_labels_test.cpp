#include "core/classifier/window_labels.hpp"

#include <gtest/gtest.h>

#include "core/classifier/labelled_windows.hpp"

namespace lineloc {
namespace {

TEST(ClassifierWindowLabelsTest, MajorityClassPerWindowAndIgnoredMajoritySkipped) {
  cv::Mat labels(16, 40, CV_8U, cv::Scalar(3));  // three windows: 16, 16 and an 8-wide edge window
  labels(cv::Rect(0, 0, 16, 9)).setTo(1);        // window 0: 144 of 256 building -> building
  labels(cv::Rect(16, 0, 16, 10)).setTo(11);     // window 1: 160 of 256 unlabelled -> ignored
  labels(cv::Rect(32, 0, 8, 7)).setTo(5);        // window 2: 56 of 128 tree, 72 road -> road
  auto w = window_majority_labels(labels, 16, 11);
  ASSERT_TRUE(w.ok()) << w.error().message;
  EXPECT_EQ(*w, (std::vector<int>{1, -1, 3}));
  // Without an ignore class the unlabelled majority is a label like any other.
  EXPECT_EQ(*window_majority_labels(labels, 16, -1), (std::vector<int>{1, 11, 3}));
}

TEST(ClassifierWindowLabelsTest, TiesGoToTheLowerClass) {
  cv::Mat labels(4, 4, CV_8U, cv::Scalar(7));
  labels.rowRange(0, 2).setTo(2);
  EXPECT_EQ(*window_majority_labels(labels, 4, 11), std::vector<int>{2});
}

TEST(ClassifierWindowLabelsTest, RejectsLabelImagesThatAreNotSingleChannelBytes) {
  EXPECT_FALSE(window_majority_labels(cv::Mat(), 16, 11).ok());
  EXPECT_FALSE(window_majority_labels(cv::Mat(16, 16, CV_8UC3), 16, 11).ok());
  EXPECT_FALSE(window_majority_labels(cv::Mat(16, 16, CV_16U), 16, 11).ok());
}

TEST(ClassifierWindowLabelsTest, SizeMismatchNamesBothFiles) {
  const std::vector<LabelledImage> images = {{"img/a.png", "ann/a.png",
                                              cv::Mat(32, 32, CV_8UC3, cv::Scalar(1, 2, 3)),
                                              cv::Mat(32, 30, CV_8U, cv::Scalar(1))}};
  auto w = extract_labelled_windows(images, FeatureOptions{}, 11);
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().message.find("img/a.png (32x32)"), std::string::npos) << w.error().message;
  EXPECT_NE(w.error().message.find("ann/a.png (30x32)"), std::string::npos) << w.error().message;
}

TEST(ClassifierWindowLabelsTest, BalancedSubsampleIsHalfBuildingSeededAndCapped) {
  std::vector<int> classes;
  for (int i = 0; i < 1000; ++i) classes.push_back(1);
  for (int i = 0; i < 4000; ++i) classes.push_back(3);
  for (int i = 0; i < 100; ++i) classes.push_back(5);
  for (int i = 0; i < 5; ++i) classes.push_back(9);
  const std::vector<int> a = balanced_subsample(classes, 1, 600, 7);
  EXPECT_EQ(a, balanced_subsample(classes, 1, 600, 7));
  EXPECT_NE(a, balanced_subsample(classes, 1, 600, 8));
  std::map<int, int> count;
  for (int i : a) ++count[classes[static_cast<std::size_t>(i)]];
  EXPECT_EQ(a.size(), 600u);
  EXPECT_EQ(count[1], 300);
  EXPECT_EQ(count[9], 5);         // a rare class is not drowned...
  EXPECT_GT(count[3], count[5]);  // ...but the common one still gets more
  // The hard class's share grows with its weight.
  std::map<int, int> weighted;
  for (int i : balanced_subsample(classes, 1, 600, 7, 5, 4.0))
    ++weighted[classes[static_cast<std::size_t>(i)]];
  EXPECT_GT(weighted[5], count[5]);
  // Fewer windows than asked for: all of them.
  EXPECT_EQ(balanced_subsample(classes, 1, 100000, 7).size(), classes.size());
}

}  // namespace
}  // namespace lineloc
