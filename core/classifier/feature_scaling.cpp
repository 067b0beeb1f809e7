#include "core/classifier/feature_scaling.hpp"

#include <cmath>
#include <string>

namespace lineloc {

FeatureScaling fit_feature_scaling(const cv::Mat& samples) {
  FeatureScaling s;
  const int d = samples.cols;
  const double spread = std::sqrt(kReferenceGamma * d);
  for (int j = 0; j < d; ++j) {
    cv::Scalar mean, stddev;
    cv::meanStdDev(samples.col(j), mean, stddev);
    s.offset.push_back(static_cast<float>(mean[0]));
    s.scale.push_back(stddev[0] > 1e-9 ? static_cast<float>(1.0 / (stddev[0] * spread)) : 0.f);
  }
  return s;
}

void apply_feature_scaling(const FeatureScaling& s, cv::Mat& samples) {
  for (int i = 0; i < samples.rows; ++i) {
    float* row = samples.ptr<float>(i);
    for (int j = 0; j < samples.cols; ++j) row[j] = (row[j] - s.offset[j]) * s.scale[j];
  }
}

Status validate(const FeatureScaling& s, int feature_count) {
  if (s.size() != feature_count || static_cast<int>(s.scale.size()) != feature_count)
    return Error{"feature normalization has " + std::to_string(s.offset.size()) + " offsets and " +
                 std::to_string(s.scale.size()) + " scales, the feature set has " +
                 std::to_string(feature_count) + " features"};
  for (int j = 0; j < feature_count; ++j) {
    if (!std::isfinite(s.offset[j]) || !std::isfinite(s.scale[j]) || s.scale[j] < 0)
      return Error{"feature normalization of feature " + std::to_string(j) + " is not a finite number"};
  }
  return ok_status();
}

}  // namespace lineloc
