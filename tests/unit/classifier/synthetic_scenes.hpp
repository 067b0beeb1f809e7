// Synthetic test images for the classifier tests: a facade (plain wall with a regular grid of dark window
// panes) and foliage (smoothed green noise), and a labelled scene with a facade on the left and foliage on
// the right.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/classifier/labelled_windows.hpp"

namespace lineloc::testing {

inline cv::Mat facade(cv::Size size, int seed) {
  cv::Mat img(size, CV_8UC3, cv::Scalar(150 + seed % 20, 160, 170));
  for (int y = 4 + seed % 3; y < size.height; y += 16) {
    for (int x = 3 + seed % 5; x < size.width; x += 12)
      cv::rectangle(img, {x, y, 6, 9}, cv::Scalar(60, 50, 40), cv::FILLED);
  }
  cv::Mat noise(size, CV_8UC3);
  cv::randn(noise, 0, 4);
  return img + noise;
}

inline cv::Mat foliage(cv::Size size, int seed) {
  cv::Mat noise(size, CV_8UC3);
  cv::theRNG().state = static_cast<std::uint64_t>(seed) + 7;
  cv::randu(noise, cv::Scalar(20, 60, 20), cv::Scalar(90, 200, 110));
  cv::GaussianBlur(noise, noise, {3, 3}, 0.8);
  return noise;
}

// Left half facade (label 1), right half foliage (label 5); widths a multiple of 16.
inline LabelledImage facade_and_foliage(int seed) {
  const cv::Size size(128, 64);
  LabelledImage out{"scene" + std::to_string(seed) + ".png", "label" + std::to_string(seed) + ".png",
                    cv::Mat(size, CV_8UC3), cv::Mat(size, CV_8U, cv::Scalar(5))};
  facade({64, 64}, seed).copyTo(out.bgr(cv::Rect(0, 0, 64, 64)));
  foliage({64, 64}, seed).copyTo(out.bgr(cv::Rect(64, 0, 64, 64)));
  out.labels(cv::Rect(0, 0, 64, 64)).setTo(1);
  return out;
}

}  // namespace lineloc::testing
