// Ground truth per window from a per-pixel label image (pixel value = class index, e.g. CamVid).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/common/result.hpp"

namespace lineloc {

// A window's label is its majority class (ties go to the lower class index); a window whose majority is
// `ignore_class` gets -1 (skipped in training and evaluation). ignore_class < 0 ignores nothing.
// `labels` is CV_8UC1; row-major over window_grid(labels.size(), window).
Result<std::vector<int>> window_majority_labels(const cv::Mat& labels, int window, int ignore_class);

}  // namespace lineloc
