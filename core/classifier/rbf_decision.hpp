// Fast evaluation of a trained two-class RBF cv::ml::SVM: sum_i alpha_i exp(-gamma |x - s_i|^2) - rho for a
// batch of rows at once, as one matrix product (|x|^2 + |s|^2 - 2 x.s) and a vectorized exp per block,
// split over cv::parallel_for_. Several times faster than cv::ml::SVM::predict, which loops per sample;
// the classifier's run-time budget (about 7000 windows per scan) depends on it.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include "core/common/result.hpp"

namespace lineloc {

class RbfDecision {
 public:
  RbfDecision() = default;
  static Result<RbfDecision> from_svm(const cv::ml::SVM& svm);

  // decision: rows x 1 CV_32F, signed like building_decision() (larger = more building-like).
  void evaluate(const cv::Mat& scaled, cv::Mat& decision) const;
  int support_vectors() const { return vectors_.rows; }

 private:
  cv::Mat vectors_;  // CV_32F, one support vector per row
  cv::Mat norms_;    // |s_i|^2
  cv::Mat alpha_;    // CV_32F, negated OpenCV coefficients (OpenCV's positive side is class 0)
  float rho_ = 0.f;  // negated
  float gamma_ = 0.f;
};

}  // namespace lineloc
