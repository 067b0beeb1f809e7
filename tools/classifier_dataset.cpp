#include "tools/classifier_dataset.hpp"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <system_error>

namespace lineloc::tools {

Result<std::vector<std::filesystem::path>> list_images(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return Error{dir.string() + ": no such directory"};
  static const std::set<std::string> kExtensions = {".png", ".jpg", ".jpeg", ".bmp", ".ppm", ".tif", ".tiff"};
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (entry.is_regular_file() && kExtensions.count(ext)) files.push_back(entry.path());
  }
  if (ec) return Error{dir.string() + ": cannot list: " + ec.message()};
  if (files.empty()) return Error{dir.string() + ": no images (.png, .jpg, ...) in this directory"};
  std::sort(files.begin(), files.end());
  return files;
}

Result<cv::Mat> read_bgr_image(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Error{path.string() + ": no such file"};
  cv::Mat image;
  try {
    image = cv::imread(path.string(), cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    return Error{path.string() + ": cannot decode the image: " + e.err};
  }
  if (image.empty()) return Error{path.string() + ": not an image OpenCV can decode"};
  return image;
}

Result<std::vector<LabelledImage>> load_labelled_images(const std::filesystem::path& images,
                                                        const std::filesystem::path& labels) {
  auto files = list_images(images);
  if (!files) return files.error();
  std::error_code ec;
  if (!std::filesystem::is_directory(labels, ec)) return Error{labels.string() + ": no such directory"};
  std::vector<LabelledImage> out;
  for (const std::filesystem::path& file : *files) {
    const std::filesystem::path label = labels / file.filename();
    if (!std::filesystem::exists(label, ec))
      return Error{file.string() + ": no label image " + label.string()};
    auto bgr = read_bgr_image(file);
    if (!bgr) return bgr.error();
    cv::Mat classes;
    try {
      classes = cv::imread(label.string(), cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception& e) {
      return Error{label.string() + ": cannot decode the label image: " + e.err};
    }
    if (classes.empty()) return Error{label.string() + ": not an image OpenCV can decode"};
    if (classes.type() != CV_8UC1)
      return Error{label.string() + ": a label image must be 8-bit single-channel (pixel value = class)"};
    if (classes.size() != bgr->size())
      return Error{file.string() + " (" + std::to_string(bgr->cols) + "x" + std::to_string(bgr->rows) + ") and " +
                   label.string() + " (" + std::to_string(classes.cols) + "x" + std::to_string(classes.rows) +
                   ") differ in size"};
    out.push_back({file.string(), label.string(), std::move(*bgr), std::move(classes)});
  }
  return out;
}

}  // namespace lineloc::tools
