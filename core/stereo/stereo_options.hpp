// Everything the stereo range pipeline is configured by: the resolution it rectifies and matches at, the
// matcher and the reprojection. One validated struct, built by stereo_options_from_yaml (the `stereo:`
// section of a configuration) or inline in tests.
#pragma once

#include "core/common/result.hpp"
#include "core/stereo/column_fit.hpp"
#include "core/stereo/disparity_options.hpp"
#include "core/stereo/reprojection.hpp"

namespace lineloc {

struct StereoOptions {
  // Views relative to the calibrated frame size: 0.5 runs the XB3's 1280x960 frames at 640x480, four times
  // fewer pixels for the matcher and the classifier; 64 disparities still reach ~1.9 m.
  double scale = 0.5;
  DisparityOptions disparity;
  ColumnFitOptions column_fit;  // lines fitted to each column's disparities before reprojection
  ReprojectionOptions reprojection;
};

Status validate(const StereoOptions& options);

}  // namespace lineloc
