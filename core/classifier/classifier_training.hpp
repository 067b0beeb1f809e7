// Training of the building classifier: features of labelled images, a seeded class-balanced subsample,
// k-fold cross-validation (its held-out decision values fit the Platt sigmoid and choose the operating
// threshold), then the final RBF SVM on the whole subsample.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/classifier/building_classifier.hpp"
#include "core/classifier/labelled_windows.hpp"
#include "core/classifier/window_metrics.hpp"

namespace lineloc {

struct ClassifierTrainingOptions {
  FeatureOptions features;
  int building_class = 1;
  int ignore_class = 11;  // < 0: ignore nothing
  int tree_class = 5;     // < 0: no tree constraint on the threshold
  double c = 4.0;
  double gamma = kReferenceGamma;  // on the normalized features (feature_scaling.hpp)
  // Training windows after subsampling. Bounds the training time and the support-vector count, hence the
  // classification time (every window is compared with every support vector).
  int max_windows = 3000;
  // The tree class's share of the non-building training windows is multiplied by this (hard negatives).
  double tree_weight = 3.0;
  int folds = 5;
  unsigned seed = 1;
  // The threshold maximizes cross-validated balanced accuracy among those calling at most this share of
  // tree windows building (when the training data has trees).
  double max_tree_rate = 0.08;
  std::map<std::string, std::string> provenance;  // copied into the model (e.g. the command line)
};

Status validate(const ClassifierTrainingOptions& options);

struct CrossValidationReport {
  int folds = 0;
  int windows = 0;             // in the subsample
  int available_windows = 0;   // labelled, not ignored, before subsampling
  int support_vectors = 0;     // of the final SVM
  float threshold = 0.5f;
  bool tree_constraint_met = true;
  // Held-out figures at the threshold, each window weighted so that the classes count as often as they
  // occur in the data (the subsample over-represents rare classes).
  WindowConfusion confusion;
  double accuracy = 0;
  double balanced_accuracy = 0;
  double tree_building_rate = 0;  // NaN without trees
};

struct TrainedClassifier {
  BuildingClassifier classifier;
  CrossValidationReport report;
};

// Stages for progress: "features" (per image), "cross-validation" (per fold), "final".
using TrainingProgress = std::function<void(const std::string& stage, int done, int total)>;

Result<TrainedClassifier> train_building_classifier(const std::vector<LabelledImage>& images,
                                                    const ClassifierTrainingOptions& options,
                                                    const TrainingProgress& progress = {});

}  // namespace lineloc
