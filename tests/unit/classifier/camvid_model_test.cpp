// The shipped CamVid model (config/classifier/camvid.yaml) on real CamVid images from ../shared/data;
// skipped when the data is absent (a fresh clone).
#include <gtest/gtest.h>

#include <filesystem>

#include "core/classifier/building_classifier.hpp"
#include "core/classifier/classifier_evaluation.hpp"
#include "tools/classifier_dataset.hpp"

namespace lineloc {
namespace {

const std::filesystem::path kCamvid = std::filesystem::path(LINELOC_SHARED_DATA) / "camvid";
const std::filesystem::path kModel = std::filesystem::path(LINELOC_CONFIG_DIR) / "classifier" / "camvid.yaml";

TEST(ClassifierCamvidTest, ShippedModelLoadsAndSeparatesBuildingsOnDevImages) {
  auto model = BuildingClassifier::load(kModel);
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_EQ(model->window(), 16);
  if (!std::filesystem::is_directory(kCamvid / "dev")) GTEST_SKIP() << kCamvid << " absent";
  auto images = tools::load_labelled_images(kCamvid / "dev", kCamvid / "devannot");
  ASSERT_TRUE(images.ok()) << images.error().message;
  images->resize(6);  // a few images keep the test quick; the full figures are in BENCHMARKS.md
  cv::Mat p;
  ASSERT_TRUE(model->classify(images->front().bgr, p).ok());
  EXPECT_EQ(p.size(), cv::Size(30, 23));
  auto e = evaluate_building_classifier(*model, *images, 1, 5, 11);
  ASSERT_TRUE(e.ok()) << e.error().message;
  // Far above chance (0.5) and above the paper's feature set (about 0.7 on dev).
  EXPECT_GT(e->balanced_accuracy, 0.75);
}

}  // namespace
}  // namespace lineloc
