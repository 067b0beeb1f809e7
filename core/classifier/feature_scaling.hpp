// Feature normalization stored with a model. Each feature is centred on its training mean and divided by
// its training standard deviation times sqrt(kReferenceGamma * D) (D = feature count). Two training windows
// then lie 2 / kReferenceGamma apart in squared distance on average, so an RBF kernel
// exp(-gamma |x - y|^2) with gamma = kReferenceGamma = 50 (the paper's value) behaves like the common
// gamma = 1 / (D var) heuristic on standardized features, whatever the feature set; gamma 100 is twice as
// sharp, 25 half.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/common/result.hpp"

namespace lineloc {

inline constexpr double kReferenceGamma = 50.0;

struct FeatureScaling {
  std::vector<float> offset;  // subtracted
  std::vector<float> scale;   // then multiplied; 0 for a feature that was constant in training

  int size() const { return static_cast<int>(offset.size()); }
};

// From the rows of `samples` (CV_32F).
FeatureScaling fit_feature_scaling(const cv::Mat& samples);

// In place, every row of `samples` (CV_32F, size() columns).
void apply_feature_scaling(const FeatureScaling& scaling, cv::Mat& samples);

Status validate(const FeatureScaling& scaling, int feature_count);

}  // namespace lineloc
