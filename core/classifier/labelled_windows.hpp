// Labelled windows from labelled images: the features and majority class of every window that is not
// ignored, and the seeded class-balanced subsample that training uses.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/classifier/window_features.hpp"
#include "core/common/result.hpp"

namespace lineloc {

// One image and its per-pixel labels (CV_8UC1, pixel value = class). The names appear in error messages.
struct LabelledImage {
  std::string image_name;
  std::string label_name;
  cv::Mat bgr;
  cv::Mat labels;
};

struct LabelledWindows {
  cv::Mat features;         // CV_32F, one row per window, unscaled
  std::vector<int> classes;  // the window's majority class
  std::vector<int> image;    // index of the image it came from
};

// Called after each image: (images done, images in total).
using ImageProgress = std::function<void(int done, int total)>;

// Fails, naming both files, when an image and its labels differ in size.
Result<LabelledWindows> extract_labelled_windows(const std::vector<LabelledImage>& images,
                                                 const FeatureOptions& features, int ignore_class,
                                                 const ImageProgress& progress = {});

// Indices of at most max_windows windows: half building (or all of them if fewer), the rest spread over the
// other classes in proportion to the square root of their counts, so rare classes and the hard ones (trees)
// are not drowned by road and sky, each class capped by what there is; `hard_class` (trees: the class most
// often mistaken for facades) has its share multiplied by hard_weight. Seeded, deterministic.
std::vector<int> balanced_subsample(const std::vector<int>& classes, int building_class, int max_windows,
                                    unsigned seed, int hard_class = -1, double hard_weight = 1.0);

}  // namespace lineloc
