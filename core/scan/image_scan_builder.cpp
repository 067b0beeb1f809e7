#include "core/scan/image_scan_builder.hpp"

#include <opencv2/imgproc.hpp>
#include <string>

#include "core/camera/debayer.hpp"
#include "core/stereo/column_fit.hpp"
#include "core/stereo/disparity_matcher.hpp"
#include "core/stereo/reprojection.hpp"
#include "core/stereo/stereo_rectifier.hpp"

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
  cv::Mat left_bgr, right_bgr, scratch;
  cv::Mat left_rect, right_rect;
  cv::Mat left_gray, right_gray;
  cv::Mat disparity, fitted, sigma_factor;
  cv::Mat probability;
  ClassifierWorkspace classifier;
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
  std::vector<DisparityMatcher> matchers;  // one per view: a matcher keeps per-call buffers
  PairSensors sensors;
  std::vector<Workspace> workspaces;
};

ImageScanBuilder::ImageScanBuilder() = default;
ImageScanBuilder::~ImageScanBuilder() = default;

Result<std::unique_ptr<ImageScanBuilder>> ImageScanBuilder::create(
    const CameraDescription& camera, const ImageScanOptions& options,
    std::shared_ptr<const BuildingClassifier> classifier) {
  if (!camera.T_head_camera || !camera.T_base_head) {
    return Error{"camera description: T_head_camera and T_base_head are needed to build scans from frames"};
  }
  if (Status s = validate(options.stereo); !s.ok()) return s.error();
  auto rectifier = StereoRectifier::create(camera, options.stereo.scale);
  if (!rectifier.ok()) return rectifier.error();
  // Fail now on bad matcher options rather than at the first scan.
  if (auto matcher = DisparityMatcher::create(options.stereo.disparity); !matcher.ok())
    return matcher.error();
  std::unique_ptr<ImageScanBuilder> b(new ImageScanBuilder());
  b->impl_ = std::make_unique<Impl>(
      Impl{camera, options, std::move(classifier), std::move(*rectifier), {}, sensors_of(camera.pair), {}});
  return b;
}

Status ImageScanBuilder::decode_view(const RawView& view, Workspace& ws, bool right) const {
  const Impl& im = *impl_;
  if (view.layout.width != im.camera.image_size.width || view.layout.height != im.camera.image_size.height) {
    return Error{"frame is " + std::to_string(view.layout.width) + "x" + std::to_string(view.layout.height) +
                 " but the calibration is for " + std::to_string(im.camera.image_size.width) + "x" +
                 std::to_string(im.camera.image_size.height)};
  }
  if (Status s = deinterleave_frame(view.bytes, view.layout, ws.planes); !s.ok()) return s;
  const DebayerResolution res =
      im.options.stereo.scale < 0.75 ? im.options.debayer_half : DebayerResolution::kFull;
  if (Status s = debayer_sensor(ws.planes, im.sensors.left, im.camera.bayer, res, ws.left_bgr, ws.scratch);
      !s.ok())
    return s;
  if (!right) return ok_status();
  return debayer_sensor(ws.planes, im.sensors.right, im.camera.bayer, res, ws.right_bgr, ws.scratch);
}

Status ImageScanBuilder::rectified_left_view(const RawView& view, cv::Mat& out) const {
  Workspace ws;
  if (Status s = decode_view(view, ws, false); !s.ok()) return s;
  return impl_->rectifier.rectify_left(ws.left_bgr, out);
}

const StereoRectifier& ImageScanBuilder::rectifier() const { return impl_->rectifier; }

Status ImageScanBuilder::build_view(const RawView& view, Workspace& ws, DisparityMatcher& matcher,
                                    const StageClock& clock) const {
  const Impl& im = *impl_;
  double t0 = clock();
  if (Status s = decode_view(view, ws, true); !s.ok()) return s;
  double t1 = clock();
  ws.times.decode += t1 - t0;

  if (Status s = im.rectifier.rectify(ws.left_bgr, ws.right_bgr, ws.left_rect, ws.right_rect); !s.ok())
    return s;
  cv::cvtColor(ws.left_rect, ws.left_gray, cv::COLOR_BGR2GRAY);
  cv::cvtColor(ws.right_rect, ws.right_gray, cv::COLOR_BGR2GRAY);
  double t2 = clock();
  ws.times.rectify += t2 - t1;

  if (Status s = matcher.compute(ws.left_gray, ws.right_gray, ws.disparity); !s.ok()) return s;
  double t3 = clock();
  ws.times.disparity += t3 - t2;

  int window = 1;
  if (im.classifier) {
    if (Status s = im.classifier->classify(ws.left_rect, ws.probability, ws.classifier); !s.ok()) return s;
    window = im.classifier->window();
  }
  double t4 = clock();
  ws.times.classify += t4 - t3;

  const ReprojectionOptions& ro = im.options.stereo.reprojection;
  const Eigen::Isometry3d base_from_cam = base_from_camera(im.camera, view.pan, view.tilt);
  const RectifiedGeometry& rg = im.rectifier.geometry();
  ColumnGeometry cg{rg.f, rg.cx, rg.cy, rg.baseline, {}};
  const Eigen::Vector3d up_cam = base_from_cam.rotation().transpose() * Eigen::Vector3d::UnitZ();
  cg.up = rg.R1 * cv::Vec3d(up_cam.x(), up_cam.y(), up_cam.z());
  if (Status s = fit_disparity_columns(ws.disparity, im.options.stereo.column_fit, ro.stride, ws.fitted,
                                       ws.sigma_factor, &cg);
      !s.ok())
    return s;
  if (Status s = reproject_disparity(ws.fitted, rg, ro, ws.points, &ws.sigma_factor); !s.ok()) return s;
  const Eigen::Isometry3f base_from_cam_f = base_from_cam.cast<float>();
  ws.out.clear();
  for (const StereoPoint& p : ws.points) {
    const Eigen::Vector3f b = base_from_cam_f * Eigen::Vector3f(p.xyz[0], p.xyz[1], p.xyz[2]);
    float building = 1.0f;
    if (im.classifier) {
      const int r = std::min(p.v / window, ws.probability.rows - 1);
      const int c = std::min(p.u / window, ws.probability.cols - 1);
      building = ws.probability.at<float>(r, c);
    }
    ws.out.push_back(ScanPoint{b.x(), b.y(), b.z(), building, p.range_sigma});
  }
  ws.times.reproject += clock() - t4;
  return ok_status();
}

Result<OmniScan> ImageScanBuilder::build(std::span<const RawView> views, double t, const Executor& executor,
                                         const StageClock& clock, ScanStageTimes* times) {
  Impl& im = *impl_;
  while (im.workspaces.size() < views.size()) {
    auto matcher = DisparityMatcher::create(im.options.stereo.disparity);
    if (!matcher.ok()) return matcher.error();
    im.matchers.push_back(std::move(*matcher));
    im.workspaces.emplace_back();
  }
  const int n = static_cast<int>(views.size());
  executor.parallel_for(n, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      Workspace& ws = im.workspaces[i];
      ws.times = {};
      ws.status = build_view(views[i], ws, im.matchers[i], clock);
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
