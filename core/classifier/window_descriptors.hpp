// Per-window descriptors, from one pass over each window's pixels (internal to core/classifier).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/classifier/window_features.hpp"

namespace lineloc {

// Column layout of the descriptor matrix. The first kPaperDescriptorCount are the paper's features.
enum Descriptor : int {
  kChromaR = 0,      // R / (R + G + B) over the window (ratio of sums: stable in dark windows)
  kChromaG,
  kChromaB,
  kEdgeDensity,      // Canny edge pixels / window pixels
  kHoughPeak,        // largest (theta, rho) vote of the window's edge pixels / the window's longer side
  kEdgeDirVariance,  // circular variance of the edge pixels' gradient direction (doubled angle), 0..1
  kPaperDescriptorCount,
  kLabL = kPaperDescriptorCount,  // CIE Lab means, each scaled to about [-1, 1] or [0, 1]
  kLabA,
  kLabB,
  kLabLStd,  // spreads of L, a, b
  kLabAStd,
  kLabBStd,
  kGradientMean,  // log(1 + mean L1 Sobel magnitude)
  kOrientation0,  // 8 bins of unsigned gradient orientation over [0, 180) deg weighted by magnitude, sum 1
  kLbp0 = kOrientation0 + 8,  // 10 bins of uniform LBP(8,1): 0..8 bright neighbours, 9 non-uniform; sum 1
  kDescriptorCount = kLbp0 + 10,
};

std::vector<std::string> descriptor_names();

struct ImagePlanes {
  const cv::Mat& bgr;    // CV_8UC3
  const cv::Mat& grey;   // CV_8U
  const cv::Mat& dx;     // CV_16S Sobel
  const cv::Mat& dy;     // CV_16S Sobel
  const cv::Mat& edges;  // CV_8U Canny, 255 = edge
  const cv::Mat& lab;    // CV_8UC3, empty when only the paper's descriptors are needed
};

// Fills `out` (grid.area() x kDescriptorCount, CV_32F); the Lab/texture columns are left 0 when
// planes.lab is empty.
void compute_descriptors(const ImagePlanes& planes, const FeatureOptions& options, cv::Mat& out);

}  // namespace lineloc
