// Bayer plane of one sensor -> BGR image (CV_8UC3), at the sensor's resolution or at half of it. The stereo
// pipeline runs on 640x480 views of the XB3's 1280x960 frames, so the half-resolution path matters most.
#pragma once

#include <cstdint>
#include <span>

#include <opencv2/core.hpp>

#include "core/camera/camera_description.hpp"
#include "core/camera/deinterleave.hpp"
#include "core/common/result.hpp"

namespace lineloc {

enum class DebayerResolution {
  kFull,            // OpenCV's bilinear demosaic at the mosaic's size
  kHalfSuperpixel,  // one BGR pixel per 2x2 tile (R, mean of the two G, B): the cheapest half-size view
  kHalfArea,        // full demosaic, then cv::resize INTER_AREA (costs a full demosaic plus a pass)
};

const char* to_string(DebayerResolution resolution);

// The size of the BGR image `resolution` makes of a width x height mosaic (half: width/2 x height/2; the
// mosaic's sides must be even for the half-size paths).
cv::Size debayered_size(int width, int height, DebayerResolution resolution);

// Debayers one mosaic into `bgr`. `bgr` is (re)allocated only when its size or type differ from the
// result's, so a caller that keeps it across frames does not allocate; `scratch` holds the full-size demosaic
// of kHalfArea and likewise keeps its buffer. Fails on an empty or odd-sized mosaic (half paths) or a
// plane shorter than width * height.
Status debayer_mosaic(std::span<const uint8_t> mosaic, int width, int height, BayerTile tile,
                      DebayerResolution resolution, cv::Mat& bgr, cv::Mat& scratch);

// The plane of `sensor` in `planes`, debayered. Fails when the frame does not carry that sensor.
Status debayer_sensor(const BayerPlanes& planes, Sensor sensor, BayerTile tile, DebayerResolution resolution,
                      cv::Mat& bgr, cv::Mat& scratch);

}  // namespace lineloc
