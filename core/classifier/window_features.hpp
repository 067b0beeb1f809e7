// Features of every window of an image, for the building classifier (DESIGN.md §4).
//
// The image is cut into window x window tiles, row-major; the last row and column cover what is left (so a
// 480x360 image at 16 px has 30 x 23 windows, the bottom row 8 px tall). Whole-image work (grey, Sobel,
// Canny, Lab) is done once; each window's statistics then come from one pass over its own pixels, so the
// cost is linear in the pixel count and nothing is allocated per window.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/common/result.hpp"

namespace lineloc {

enum class FeatureSet {
  // The paper's six: normalized colour r, g, b; edge density; Hough-vote peak; variance of edge directions.
  kPaper,
  // The paper's six plus texture (LBP and gradient-orientation histograms, Lab colour and spread), the
  // window's image row, and the same descriptors averaged over the surrounding windows (context).
  kExtended,
};

const char* feature_set_name(FeatureSet set);                  // "paper" | "extended"
Result<FeatureSet> parse_feature_set(const std::string& name);  // inverse of feature_set_name

// Fixed parameters of the descriptors. They are part of a model: a model is only valid with the values it
// was trained with, so the model file stores them.
struct FeatureOptions {
  FeatureSet set = FeatureSet::kExtended;
  int window = 16;
  double canny_low = 60.0;   // on 3x3 Sobel of the grey image (L1 magnitude)
  double canny_high = 150.0;
  int hough_angles = 16;     // theta steps over [0, pi) of the per-window accumulator
  int lbp_threshold = 4;     // grey levels a neighbour must exceed the centre by to count as brighter
};

Status validate(const FeatureOptions& options);

// Number of features per window and their names (in column order), for the model file and for reports.
int feature_count(FeatureSet set);
std::vector<std::string> feature_names(FeatureSet set);

// The window grid of an image: rows = ceil(h / window), cols = ceil(w / window).
cv::Size window_grid(cv::Size image, int window);

// Buffers reused from one image to the next (whole-image planes). Not shared between threads.
struct FeatureWorkspace {
  cv::Mat grey, dx, dy, edges, lab, base;
};

// Fills `features` (CV_32F, one row per window, row-major over the window grid, feature_count(set)
// columns) for a BGR CV_8UC3 image. Deterministic; windows are processed with cv::parallel_for_.
Status compute_window_features(const cv::Mat& bgr, const FeatureOptions& options, FeatureWorkspace& workspace,
                               cv::Mat& features);

}  // namespace lineloc
