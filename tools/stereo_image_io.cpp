#include "tools/stereo_image_io.hpp"
#include "core/common/size_text.hpp"

#include <cmath>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <system_error>

namespace lineloc::tools {

Result<cv::Mat> read_image(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return Error{path.string() + ": no such file"};
  cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) return Error{path.string() + ": cannot decode the image"};
  if (image.depth() != CV_8U) return Error{path.string() + ": expected an 8-bit image"};
  if (image.channels() == 4) cv::cvtColor(image, image, cv::COLOR_BGRA2BGR);
  return image;
}

Status check_pair(const std::string& left_name, const cv::Mat& left, const std::string& right_name,
                  const cv::Mat& right) {
  if (left.size() != right.size()) {
    return Error{left_name + " is " + size_text(left.size()) + " but " + right_name + " is " +
                 size_text(right.size()) + ": a stereo pair must be of one size"};
  }
  if (left.type() != right.type()) {
    return Error{left_name + " and " + right_name + " differ in channels (one grey, one colour)"};
  }
  return ok_status();
}

cv::Mat disparity_picture(const cv::Mat& disparity) {
  cv::Mat valid = disparity == disparity;  // not NaN
  valid &= disparity != std::numeric_limits<float>::infinity();
  double lo = 0, hi = 1;
  cv::minMaxLoc(disparity, &lo, &hi, nullptr, nullptr, valid);
  if (!(hi > lo)) hi = lo + 1;
  cv::Mat scaled;
  disparity.convertTo(scaled, CV_8U, 255.0 / (hi - lo), -lo * 255.0 / (hi - lo));
  cv::Mat picture;
  cv::applyColorMap(scaled, picture, cv::COLORMAP_TURBO);
  picture.setTo(cv::Scalar::all(0), ~valid);
  return picture;
}

Status write_png(const std::filesystem::path& path, const cv::Mat& image) {
  std::filesystem::path tmp = path;
  tmp.replace_filename("." + path.filename().string() + ".tmp.png");
  bool written = false;
  try {
    written = cv::imwrite(tmp.string(), image);
  } catch (const cv::Exception&) {
    written = false;
  }
  std::error_code ec;
  if (!written) {
    std::filesystem::remove(tmp, ec);
    return Error{path.string() + ": cannot write the PNG"};
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return Error{path.string() + ": cannot replace the file: " + ec.message()};
  }
  return ok_status();
}

}  // namespace lineloc::tools
