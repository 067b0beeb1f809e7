// Neighbourhood context of each window (internal to core/classifier): a facade continues into the windows
// around it, a tree crown sits among foliage and sky. Each context feature is the mean of one descriptor
// over the windows within a square neighbourhood, counting only windows inside the image.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace lineloc {

int context_feature_count();
std::vector<std::string> context_feature_names();

// descriptors: grid.area() x kDescriptorCount (row-major grid); out: grid.area() x context_feature_count().
void add_context_features(const cv::Mat& descriptors, cv::Size grid, cv::Mat out);

}  // namespace lineloc
