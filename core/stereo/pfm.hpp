// PFM, the Middlebury float image format, for disparity maps: "Pf" (one channel), "width height", a scale
// whose sign gives the byte order (negative = little endian), then rows of 32-bit floats from the bottom row
// up. Invalid disparities are +inf, as in the Middlebury 2014 ground truth.
#pragma once

#include <filesystem>

#include <opencv2/core.hpp>

#include "core/common/result.hpp"

namespace lineloc {

// Writes a CV_32FC1 image little endian, atomically (a temporary file renamed over `path`).
Status write_pfm(const std::filesystem::path& path, const cv::Mat& image);

// Reads a one-channel PFM of either byte order into CV_32FC1 (top row first). Errors name the file and
// what is wrong: not PFM, a colour "PF" file, bad sizes or scale, truncated data.
Result<cv::Mat> read_pfm(const std::filesystem::path& path);

}  // namespace lineloc
