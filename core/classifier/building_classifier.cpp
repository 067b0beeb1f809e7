#include "core/classifier/building_classifier.hpp"

#include <cmath>

namespace lineloc {

void building_decision(const cv::ml::SVM& svm, const cv::Mat& scaled, cv::Mat& decision) {
  // For two classes OpenCV returns sum(alpha K) - rho, positive for the lower label (0 = not building).
  svm.predict(scaled, decision, cv::ml::StatModel::RAW_OUTPUT);
  decision *= -1;
}

Result<BuildingClassifier> BuildingClassifier::from_model(ClassifierModel model) {
  if (Status s = validate(model.features); !s) return Error{"features: " + s.error().message};
  const int d = feature_count(model.features.set);
  if (Status s = validate(model.scaling, d); !s) return s.error();
  if (!model.svm || !model.svm->isTrained()) return Error{"the SVM is not trained"};
  if (model.svm->getKernelType() != cv::ml::SVM::RBF) return Error{"the SVM kernel is not RBF"};
  if (model.svm->getVarCount() != d)
    return Error{"the SVM takes " + std::to_string(model.svm->getVarCount()) + " features, the " +
                 feature_set_name(model.features.set) + " feature set has " + std::to_string(d)};
  if (model.svm->getSupportVectors().rows < 1) return Error{"the SVM has no support vectors"};
  if (!std::isfinite(model.platt.a) || !std::isfinite(model.platt.b))
    return Error{"the Platt parameters are not finite"};
  if (!(model.threshold >= 0 && model.threshold <= 1)) return Error{"the threshold is not in [0, 1]"};
  return BuildingClassifier(std::move(model));
}

Status BuildingClassifier::classify(const cv::Mat& bgr, cv::Mat& probability) const {
  ClassifierWorkspace workspace;
  return classify(bgr, probability, workspace);
}

Status BuildingClassifier::classify(const cv::Mat& bgr, cv::Mat& probability, ClassifierWorkspace& ws) const {
  cv::Mat features;
  if (Status s = compute_window_features(bgr, model_.features, ws.features, features); !s) return s;
  if (Status s = classify_features(features, probability, ws); !s) return s;
  probability = probability.reshape(1, window_grid(bgr.size(), window()).height);
  return ok_status();
}

Status BuildingClassifier::classify_features(const cv::Mat& features, cv::Mat& probability,
                                             ClassifierWorkspace& ws) const {
  if (features.type() != CV_32F || features.cols != model_.scaling.size())
    return Error{"expected CV_32F feature rows of " + std::to_string(model_.scaling.size()) + " columns"};
  probability.create(features.rows, 1, CV_32F);
  if (features.rows == 0) return ok_status();
  features.copyTo(ws.samples);
  apply_feature_scaling(model_.scaling, ws.samples);
  building_decision(*model_.svm, ws.samples, ws.raw);
  for (int i = 0; i < features.rows; ++i)
    probability.at<float>(i) = static_cast<float>(model_.platt.probability(ws.raw.at<float>(i)));
  return ok_status();
}

}  // namespace lineloc
