#include "core/scan/image_scan_builder.hpp"

#include <opencv2/imgproc.hpp>
#include <string>

#include "core/camera/debayer.hpp"
#include "core/stereo/disparity.hpp"
#include "core/stereo/rectifier.hpp"
#include "core/stereo/reproject.hpp"

namespace lineloc {

ScanStageTimes& ScanStageTimes::operator+=(const ScanStageTimes& o) {
  decode += o.decode;
  rectify += o.rectify;
  disparity += o.disparity;
  classify += o.classify;
  reproject += o.reproject;
  return *this;
}

// Buffers of one view, reused scan after scan so the steady state does not allocate images.
struct ImageScanBuilder::Workspace {
  BayerPlanes planes;
  cv::Mat left_bgr, right_bgr;
  cv::Mat left_rect, right_rect;
  cv::Mat left_gray, right_gray;
  cv::Mat disparity;
  cv::Mat probability;
  std::vector<StereoPoint> points;
  std::vector<ScanPoint> out;
  ScanStageTimes times;
  Status status = ok_status();
};

struct ImageScanBuilder::Impl {
  CameraDescription camera;
  ImageScanOptions options;
  std::shared_ptr<const BuildingClassifier> classifier;
  StereoRectifier rectifier;
  DisparityMatcher matcher;
  PairSensors sensors;
  std::vector<Workspace> workspaces;
};

ImageScanBuilder::ImageScanBuilder(const CameraDescription&, const ImageScanOptions&,
                                   std::shared_ptr<const BuildingClassifier>) {}
ImageScanBuilder::~ImageScanBuilder() = default;

Result<std::unique_ptr<ImageScanBuilder>> ImageScanBuilder::create(
    const CameraDescription& camera, const ImageScanOptions& options,
    std::shared_ptr<const BuildingClassifier> classifier) {
  if (!camera.T_head_camera || !camera.T_base_head) {
    return Error{"camera description: T_head_camera and T_base_head are needed to build scans from frames"};
  }
  if (options.stride < 1) return Error{"image scan options: stride must be at least 1"};
  auto rectifier = StereoRectifier::create(camera, options.stereo.scale);
  if (!rectifier.ok()) return rectifier.error();
  auto matcher = DisparityMatcher::create(options.stereo.disparity);
  if (!matcher.ok()) return matcher.error();
  std::unique_ptr<ImageScanBuilder> b(new ImageScanBuilder(camera, options, classifier));
  b->impl_ = std::make_unique<Impl>(Impl{camera, options, std::move(classifier), std::move(*rectifier),
                                         std::move(*matcher), sensors_of(camera.pair), {}});
  return b;
}

Status ImageScanBuilder::build_view(const RawView& view, Workspace& ws, const StageClock& clock) const {
  const Impl& im = *impl_;
  double t0 = clock();
  if (view.layout.width != im.camera.image_size.width || view.layout.height != im.camera.image_size.height) {
    return Error{"frame is " + std::to_string(view.layout.width) + "x" + std::to_string(view.layout.height) +
                 " but the calibration is for " + std::to_string(im.camera.image_size.width) + "x" +
                 std::to_string(im.camera.image_size.height)};
  }
  if (Status s = deinterleave_frame(view.bytes, view.layout, ws.planes); !s.ok()) return s;
  const bool half = im.options.stereo.scale < 0.75;
  if (Status s = debayer(ws.planes, im.sensors.left, im.camera.bayer, half, ws.left_bgr); !s.ok()) return s;
  if (Status s = debayer(ws.planes, im.sensors.right, im.camera.bayer, half, ws.right_bgr); !s.ok()) return s;
  double t1 = clock();
  ws.times.decode += t1 - t0;

  im.rectifier.rectify(ws.left_bgr, ws.right_bgr, ws.left_rect, ws.right_rect);
  cv::cvtColor(ws.left_rect, ws.left_gray, cv::COLOR_BGR2GRAY);
  cv::cvtColor(ws.right_rect, ws.right_gray, cv::COLOR_BGR2GRAY);
  double t2 = clock();
  ws.times.rectify += t2 - t1;

  im.matcher.compute(ws.left_gray, ws.right_gray, ws.disparity);
  double t3 = clock();
  ws.times.disparity += t3 - t2;

  int window = 1;
  if (im.classifier) {
    if (Status s = im.classifier->classify(ws.left_rect, ws.probability); !s.ok()) return s;
    window = im.classifier->window();
  }
  double t4 = clock();
  ws.times.classify += t4 - t3;

  ReprojectOptions ro = im.options.stereo.reproject;
  ro.stride = im.options.stride;
  reproject(ws.disparity, im.rectifier.geometry(), ro, ws.points);
  const Eigen::Isometry3f base_from_cam = base_from_camera(im.camera, view.pan, view.tilt).cast<float>();
  ws.out.clear();
  for (const StereoPoint& p : ws.points) {
    const Eigen::Vector3f b = base_from_cam * p.camera;
    float building = 1.0f;
    if (im.classifier) {
      const int r = std::min(p.v / window, ws.probability.rows - 1);
      const int c = std::min(p.u / window, ws.probability.cols - 1);
      building = ws.probability.at<float>(r, c);
    }
    ws.out.push_back(ScanPoint{b.x(), b.y(), b.z(), building});
  }
  ws.times.reproject += clock() - t4;
  return ok_status();
}

Result<OmniScan> ImageScanBuilder::build(std::span<const RawView> views, double t, const Executor& executor,
                                         const StageClock& clock, ScanStageTimes* times) {
  Impl& im = *impl_;
  if (im.workspaces.size() < views.size()) im.workspaces.resize(views.size());
  const int n = static_cast<int>(views.size());
  executor.parallel_for(n, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      Workspace& ws = im.workspaces[i];
      ws.times = {};
      ws.status = build_view(views[i], ws, clock);
    }
  });
  OmniScan scan;
  scan.t = t;
  size_t total = 0;
  for (int i = 0; i < n; ++i) {
    const Workspace& ws = im.workspaces[i];
    if (!ws.status.ok()) return Error{"view " + std::to_string(i) + ": " + ws.status.error().message};
    total += ws.out.size();
  }
  scan.points.reserve(total);
  for (int i = 0; i < n; ++i) {
    const Workspace& ws = im.workspaces[i];
    scan.points.insert(scan.points.end(), ws.out.begin(), ws.out.end());
    if (times) *times += ws.times;
  }
  return scan;
}

}  // namespace lineloc
