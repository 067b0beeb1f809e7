// The image path (DESIGN.md §2, §4): the raw XB3 frames of one standing stop -> the OmniScan the localizer
// matches. Per view: deinterleave the sensors, debayer the pair, rectify, disparity, classify the rectified
// left view into 16x16-window building probabilities, reproject the measured disparities to 3D and move
// them into the robot base frame with the view's measured pan and tilt. Each point takes the building
// probability of its window. Pure: the clock that times the stages and the executor that runs the views in
// parallel are passed in.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "core/camera/camera_description.hpp"
#include "core/camera/debayer.hpp"
#include "core/camera/deinterleave.hpp"
#include "core/classifier/building_classifier.hpp"
#include "core/common/executor.hpp"
#include "core/scan/omni_scan.hpp"
#include "core/stereo/disparity_matcher.hpp"
#include "core/stereo/stereo_options.hpp"
#include "core/stereo/stereo_rectifier.hpp"

namespace lineloc {

// One raw frame as the camera delivered it, with the pan-tilt's measured angles (radians).
struct RawView {
  std::span<const uint8_t> bytes;
  RawFrameLayout layout;
  double pan = 0;
  double tilt = 0;
};

// Seconds per stage, summed over the views of one scan (so with two workers the sum exceeds wall time).
struct ScanStageTimes {
  double decode = 0;  // deinterleave + debayer (+ downscale)
  double rectify = 0;
  double disparity = 0;
  double classify = 0;
  double reproject = 0;  // 3D points, base frame, building probability

  double total() const { return decode + rectify + disparity + classify + reproject; }
  ScanStageTimes& operator+=(const ScanStageTimes& o);
};

// A monotonic clock in seconds, injected so core/ reads no clock itself.
using StageClock = std::function<double()>;

struct ImageScanOptions {
  StereoOptions stereo;
  // How a 1280x960 mosaic becomes a 640x480 view when stereo.scale is 0.5.
  DebayerResolution debayer_half = DebayerResolution::kHalfArea;
};

class ImageScanBuilder {
 public:
  // `classifier` may be null: every point then gets building = 1 (the ablation without classifier).
  // Fails when the camera description cannot be rectified or lacks the head/base extrinsics.
  static Result<std::unique_ptr<ImageScanBuilder>> create(
      const CameraDescription& camera, const ImageScanOptions& options,
      std::shared_ptr<const BuildingClassifier> classifier);

  // Builds one OmniScan from its views (usually six). Views run concurrently on `executor`, each in its
  // own workspace; the points come out in view order, so the result does not depend on the executor.
  // A frame of the wrong size or coding fails the scan with the view named; nothing is half-built.
  Result<OmniScan> build(std::span<const RawView> views, double t, const Executor& executor,
                         const StageClock& clock, ScanStageTimes* times = nullptr);

  // The rectified left view of one raw frame (BGR, the rectified size): the image the classifier sees in
  // build(), through the same decode, debayer and rectification. For exporting training views.
  Status rectified_left_view(const RawView& view, cv::Mat& out) const;
  // The rectification build() uses (rectify_left_labels carries label images into the view above).
  const StereoRectifier& rectifier() const;

  ~ImageScanBuilder();

 private:
  struct Workspace;
  ImageScanBuilder();
  // Checks the frame against the calibration, deinterleaves it and debayers the pair's left sensor (and
  // the right one when `right`) at the resolution the rectifier expects.
  Status decode_view(const RawView& view, Workspace& ws, bool right) const;
  Status build_view(const RawView& view, Workspace& ws, DisparityMatcher& matcher,
                    const StageClock& clock) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lineloc
