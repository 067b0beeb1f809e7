#include "core/classifier/classifier_evaluation.hpp"

namespace lineloc {

Result<ClassifierEvaluation> evaluate_building_classifier(const BuildingClassifier& classifier,
                                                          const std::vector<LabelledImage>& images,
                                                          int building_class, int tree_class,
                                                          int ignore_class, const ImageProgress& progress) {
  auto windows = extract_labelled_windows(images, classifier.model().features, ignore_class, progress);
  if (!windows) return windows.error();
  ClassifierWorkspace workspace;
  cv::Mat probability;
  if (Status s = classifier.classify_features(windows->features, probability, workspace); !s)
    return s.error();
  std::vector<bool> called;
  for (int i = 0; i < probability.rows; ++i)
    called.push_back(probability.at<float>(i) >= classifier.threshold());
  ClassifierEvaluation e;
  e.confusion.add(windows->classes, called);
  e.accuracy = e.confusion.accuracy(building_class);
  e.balanced_accuracy = e.confusion.balanced_accuracy(building_class);
  e.tree_building_rate = e.confusion.called_building_rate(tree_class);
  e.windows = static_cast<int>(windows->classes.size());
  return e;
}

}  // namespace lineloc
