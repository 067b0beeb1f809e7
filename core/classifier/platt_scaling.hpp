// Platt's sigmoid, P(building | f) = 1 / (1 + exp(A f + B)), mapping SVM decision values to probabilities
// (cv::ml::SVM gives none). Fitted on held-out decision values with the Newton method of Lin, Lin and Weng,
// "A note on Platt's probabilistic outputs for support vector machines" (Machine Learning 2007), including
// Platt's target smoothing against overfitting.
#pragma once

#include <vector>

#include "core/common/result.hpp"

namespace lineloc {

struct PlattSigmoid {
  double a = -1.0;
  double b = 0.0;

  double probability(double decision) const;
};

// decisions[i] with positives[i] (true = building). Needs both classes present.
Result<PlattSigmoid> fit_platt_sigmoid(const std::vector<double>& decisions, const std::vector<bool>& positives);

}  // namespace lineloc
