// The building classifier (DESIGN.md §4): P(building) for every window of an image, from window features,
// an RBF SVM (cv::ml::SVM) and a Platt sigmoid. Loaded from / saved to a YAML model file.
#pragma once

#include <filesystem>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>
#include <string>

#include "core/classifier/feature_scaling.hpp"
#include "core/classifier/platt_scaling.hpp"
#include "core/classifier/window_features.hpp"
#include "core/common/result.hpp"

namespace lineloc {

// The model file's format version (key `lineloc_building_classifier`).
inline constexpr int kClassifierModelVersion = 1;

// Everything a trained model consists of.
struct ClassifierModel {
  FeatureOptions features;
  FeatureScaling scaling;
  cv::Ptr<cv::ml::SVM> svm;  // trained on scaled features; class 1 = building
  PlattSigmoid platt;        // of building_decision()
  float threshold = 0.5f;    // operating point: building when P >= threshold
  std::map<std::string, std::string> provenance;  // training data, command, options, figures
};

// Buffers classify() reuses between calls (features and SVM outputs). One per thread.
struct ClassifierWorkspace {
  FeatureWorkspace features;
  cv::Mat samples, raw;
};

class BuildingClassifier {
 public:
  // Checks the parts fit together (feature count, a trained RBF SVM, finite numbers).
  static Result<BuildingClassifier> from_model(ClassifierModel model);
  // A missing, unreadable, corrupt, truncated or wrong-version file is an Error naming the file and reason.
  static Result<BuildingClassifier> load(const std::filesystem::path& model);
  // Written atomically (temporary file in the same directory, then renamed).
  Status save(const std::filesystem::path& model) const;

  int window() const { return model_.features.window; }
  float threshold() const { return model_.threshold; }
  const ClassifierModel& model() const { return model_; }

  // P(building) per window of a BGR CV_8UC3 image: CV_32F, rows = ceil(h / window), cols = ceil(w /
  // window) (edge windows cover what is left). Deterministic. The overload without a workspace allocates
  // one per call; pass one to reuse its buffers from image to image.
  Status classify(const cv::Mat& bgr, cv::Mat& probability) const;
  Status classify(const cv::Mat& bgr, cv::Mat& probability, ClassifierWorkspace& workspace) const;

  // Probabilities of already computed, unscaled feature rows (CV_32F): training and evaluation use this.
  Status classify_features(const cv::Mat& features, cv::Mat& probability, ClassifierWorkspace& workspace) const;

 private:
  explicit BuildingClassifier(ClassifierModel model) : model_(std::move(model)) {}
  ClassifierModel model_;
};

// SVM decision values of scaled feature rows, signed so that larger means more building-like.
void building_decision(const cv::ml::SVM& svm, const cv::Mat& scaled, cv::Mat& decision);

}  // namespace lineloc
