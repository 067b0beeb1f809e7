// Window-level evaluation of a building classifier on labelled images, at the model's threshold.
#pragma once

#include <vector>

#include "core/classifier/building_classifier.hpp"
#include "core/classifier/labelled_windows.hpp"
#include "core/classifier/window_metrics.hpp"

namespace lineloc {

struct ClassifierEvaluation {
  WindowConfusion confusion;  // unweighted window counts by true class
  double accuracy = 0;
  double balanced_accuracy = 0;   // building vs rest
  double tree_building_rate = 0;  // NaN when there are no tree windows
  int windows = 0;                // evaluated (not ignored)
};

// Fails (naming both files) on an image/label size mismatch.
Result<ClassifierEvaluation> evaluate_building_classifier(const BuildingClassifier& classifier,
                                                          const std::vector<LabelledImage>& images,
                                                          int building_class, int tree_class,
                                                          int ignore_class,
                                                          const ImageProgress& progress = {});

}  // namespace lineloc
