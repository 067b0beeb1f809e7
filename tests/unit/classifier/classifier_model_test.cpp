// A tiny train / classify / save / load round trip on synthetic scenes, and the model file's failure modes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/classifier/building_classifier.hpp"
#include "core/classifier/classifier_evaluation.hpp"
#include "core/classifier/classifier_training.hpp"
#include "tests/unit/classifier/synthetic_scenes.hpp"

namespace lineloc {
namespace {

std::vector<LabelledImage> scenes(int first, int count) {
  std::vector<LabelledImage> out;
  for (int i = first; i < first + count; ++i) out.push_back(testing::facade_and_foliage(i));
  return out;
}

ClassifierTrainingOptions small_training_options(FeatureSet set) {
  ClassifierTrainingOptions o;
  o.features.set = set;
  o.max_windows = 240;
  o.folds = 3;
  return o;
}

// Trained once for the whole suite: a few seconds at most.
const TrainedClassifier& trained() {
  static const TrainedClassifier model = [] {
    auto t = train_building_classifier(scenes(0, 8), small_training_options(FeatureSet::kExtended));
    if (!t) throw std::runtime_error(t.error().message);
    return std::move(*t);
  }();
  return model;
}

struct ModelTempDir {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("lineloc_classifier_test_" + std::to_string(::getpid()));
  ModelTempDir() { std::filesystem::create_directories(path); }
  ~ModelTempDir() { std::filesystem::remove_all(path); }
};

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_model_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

TEST(ClassifierModelTest, SeparatesSyntheticFacadesFromFoliage) {
  const TrainedClassifier& t = trained();
  EXPECT_GT(t.report.balanced_accuracy, 0.9);
  EXPECT_GT(t.report.support_vectors, 0);
  auto e = evaluate_building_classifier(t.classifier, scenes(100, 4), 1, 5, 11);
  ASSERT_TRUE(e.ok()) << e.error().message;
  EXPECT_GT(e->balanced_accuracy, 0.9);
  EXPECT_LT(e->tree_building_rate, 0.1);
  EXPECT_EQ(e->windows, 4 * 32);
}

TEST(ClassifierModelTest, ProbabilityGridHasOneCellPerWindowAndIsDeterministic) {
  const BuildingClassifier& c = trained().classifier;
  const LabelledImage scene = testing::facade_and_foliage(200);
  cv::Mat p1, p2;
  ASSERT_TRUE(c.classify(scene.bgr, p1).ok());
  ClassifierWorkspace ws;
  ASSERT_TRUE(c.classify(scene.bgr, p2, ws).ok());
  EXPECT_EQ(p1.type(), CV_32F);
  EXPECT_EQ(p1.size(), cv::Size(8, 4));
  EXPECT_EQ(cv::norm(p1, p2, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::mean(p1.colRange(0, 4))[0], cv::mean(p1.colRange(4, 8))[0] + 0.5);
  cv::Mat odd;
  ASSERT_TRUE(c.classify(cv::Mat(33, 17, CV_8UC3, cv::Scalar(9, 9, 9)), odd).ok());
  EXPECT_EQ(odd.size(), cv::Size(2, 3));
}

TEST(ClassifierModelTest, FastDecisionEqualsOpenCvPredict) {
  const ClassifierModel& m = trained().classifier.model();
  FeatureWorkspace fw;
  cv::Mat f, ours, theirs;
  ASSERT_TRUE(compute_window_features(testing::facade_and_foliage(300).bgr, m.features, fw, f).ok());
  apply_feature_scaling(m.scaling, f);
  auto fast = RbfDecision::from_svm(*m.svm);
  ASSERT_TRUE(fast.ok());
  fast->evaluate(f, ours);
  building_decision(*m.svm, f, theirs);
  EXPECT_LT(cv::norm(ours, theirs, cv::NORM_INF), 1e-3 * (1 + cv::norm(theirs, cv::NORM_INF)));
}

TEST(ClassifierModelTest, SaveLoadRoundTripGivesTheSameProbabilities) {
  ModelTempDir dir;
  const BuildingClassifier& c = trained().classifier;
  ASSERT_TRUE(c.save(dir.path / "m.yaml").ok());
  auto loaded = BuildingClassifier::load(dir.path / "m.yaml");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->window(), c.window());
  EXPECT_FLOAT_EQ(loaded->threshold(), c.threshold());
  EXPECT_EQ(loaded->model().features.set, FeatureSet::kExtended);
  EXPECT_EQ(loaded->model().provenance.at("images"), "8");
  cv::Mat a, b;
  const cv::Mat img = testing::facade_and_foliage(400).bgr;
  ASSERT_TRUE(c.classify(img, a).ok());
  ASSERT_TRUE(loaded->classify(img, b).ok());
  EXPECT_LT(cv::norm(a, b, cv::NORM_INF), 1e-5);
  // Only the model file is left in the folder (the temporary file was renamed).
  EXPECT_EQ(
      std::distance(std::filesystem::directory_iterator(dir.path), std::filesystem::directory_iterator()), 1);
}

TEST(ClassifierModelTest, PaperFeatureSetTrainsAndRoundTrips) {
  auto t = train_building_classifier(scenes(0, 6), small_training_options(FeatureSet::kPaper));
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->classifier.model().scaling.size(), 6);
  ModelTempDir dir;
  ASSERT_TRUE(t->classifier.save(dir.path / "paper.yaml").ok());
  auto loaded = BuildingClassifier::load(dir.path / "paper.yaml");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->model().features.set, FeatureSet::kPaper);
}

TEST(ClassifierModelTest, MissingCorruptTruncatedAndWrongVersionFilesAreErrorsNamingTheFile) {
  ModelTempDir dir;
  const std::filesystem::path good = dir.path / "good.yaml";
  ASSERT_TRUE(trained().classifier.save(good).ok());
  const std::string text = read_text(good);
  const auto expect_error = [&](const std::filesystem::path& p, const std::string& reason) {
    auto r = BuildingClassifier::load(p);
    ASSERT_FALSE(r.ok()) << p;
    EXPECT_NE(r.error().message.find(p.string()), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find(reason), std::string::npos) << r.error().message;
  };
  expect_error(dir.path / "absent.yaml", "cannot open");
  write_model_text(dir.path / "empty.yaml", "");
  expect_error(dir.path / "empty.yaml", "empty file");
  write_model_text(dir.path / "garbage.yaml", "\x01\x02 {[ not yaml ::: ]\n\t\"");
  expect_error(dir.path / "garbage.yaml", "not a model file");
  write_model_text(dir.path / "bad_yaml.yaml", "%YAML:1.0\n---\nlineloc_building_classifier: [1\n  {\n");
  expect_error(dir.path / "bad_yaml.yaml", "corrupt model file");
  write_model_text(dir.path / "other.yaml", "%YAML:1.0\n---\nsomething: 1\n");
  expect_error(dir.path / "other.yaml", "not a lineloc building classifier");
  std::string v2 = text;
  v2.replace(v2.find("lineloc_building_classifier: 1"), 30, "lineloc_building_classifier: 2");
  write_model_text(dir.path / "v2.yaml", v2);
  expect_error(dir.path / "v2.yaml", "unsupported model version 2");
  std::string wrong_set = text;
  wrong_set.replace(wrong_set.find("feature_set: extended"), 21, "feature_set: paper   ");
  write_model_text(dir.path / "set.yaml", wrong_set);
  expect_error(dir.path / "set.yaml", "normalization");
  // Truncated anywhere: an error, never a crash.
  for (int k = 1; k < 40; ++k) {
    const std::filesystem::path p = dir.path / ("cut" + std::to_string(k) + ".yaml");
    write_model_text(p, text.substr(0, text.size() * static_cast<std::size_t>(k) / 40));
    expect_error(p, "");
  }
}

TEST(ClassifierModelTest, TrainingRejectsBadOptionsAndTooFewWindows) {
  ClassifierTrainingOptions o = small_training_options(FeatureSet::kExtended);
  o.c = -1;
  EXPECT_FALSE(train_building_classifier(scenes(0, 3), o).ok());
  o = small_training_options(FeatureSet::kExtended);
  o.building_class = 9;  // no such windows
  auto t = train_building_classifier(scenes(0, 3), o);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find("too few windows"), std::string::npos) << t.error().message;
  EXPECT_FALSE(train_building_classifier({}, small_training_options(FeatureSet::kPaper)).ok());
}

}  // namespace
}  // namespace lineloc
