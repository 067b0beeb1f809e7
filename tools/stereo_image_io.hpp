// Image input and disparity pictures shared by `lineloc disparity` and `lineloc stereo-eval`.
#pragma once

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "core/common/result.hpp"

namespace lineloc::tools {

// Reads an 8-bit image (colour as BGR; grey stays grey). Errors: "FILE: no such file", "FILE: cannot
// decode the image".
Result<cv::Mat> read_image(const std::filesystem::path& path);

// Left and right of a stereo pair: both must read and be of one size and type.
Status check_pair(const std::string& left_name, const cv::Mat& left, const std::string& right_name,
                  const cv::Mat& right);

// A colour-mapped disparity (TURBO, near = red) with invalid pixels black, scaled to the finite range.
cv::Mat disparity_picture(const cv::Mat& disparity);

// Writes a PNG next to its final name and renames it there, so a failure leaves no partial file.
Status write_png(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace lineloc::tools
