// Labelled image folders for the classifier commands: every image in IMAGES paired with the label PNG of
// the same file name in LABELS (the CamVid layout: train/ + trainannot/).
#pragma once

#include <filesystem>
#include <vector>

#include "core/classifier/labelled_windows.hpp"
#include "core/common/result.hpp"

namespace lineloc::tools {

// Image files (.png .jpg .jpeg .bmp .ppm .tif .tiff) of a folder, sorted by name.
Result<std::vector<std::filesystem::path>> list_images(const std::filesystem::path& dir);

// Reads each image (BGR) and its label image (8-bit, one channel). A missing label file, an unreadable
// file, a label image that is not 8-bit single-channel or whose size differs from its image is an Error
// naming the file(s) and the reason.
Result<std::vector<LabelledImage>> load_labelled_images(const std::filesystem::path& images,
                                                        const std::filesystem::path& labels);

// The BGR image at `path`, or an Error naming it.
Result<cv::Mat> read_bgr_image(const std::filesystem::path& path);

}  // namespace lineloc::tools
