// Stage times of the stereo range pipeline on synthetic data (no shared data needed): debayer of a 1280x960
// XB3 sensor plane (full, half by 2x2 superpixels, half by demosaic + INTER_AREA), rectification of a
// 640x480 pair, disparity at 640x480 (the default stereo options: SGBM_3WAY, 64 disparities, block 5), its
// filled variant, the WLS variant, and reprojection. The scene: a textured wall at 16 px disparity with a
// nearer textured box at 40 px, so the matcher sees occlusion edges. Run with --benchmark_repetitions=5.
#include <benchmark/benchmark.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/camera/debayer.hpp"
#include "core/stereo/disparity_matcher.hpp"
#include "core/stereo/reprojection.hpp"
#include "core/stereo/stereo_options.hpp"
#include "core/stereo/stereo_rectifier.hpp"

namespace {

using namespace lineloc;

cv::Mat texture(int w, int h, uint64_t seed) {
  cv::Mat t(h, w, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(t, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(t, t, cv::Size(5, 5), 1.2);
  return t;
}

// A rectified-like 640x480 pair: background at 16 px, a box at 40 px in front of it.
void scene_pair(cv::Mat& left, cv::Mat& right) {
  const cv::Mat wall = texture(700, 480, 1), box = texture(260, 200, 2);
  left = wall(cv::Rect(0, 0, 640, 480)).clone();
  right = wall(cv::Rect(16, 0, 640, 480)).clone();
  box.copyTo(left(cv::Rect(300, 140, 260, 200)));
  box.copyTo(right(cv::Rect(260, 140, 260, 200)));
}

CameraDescription xb3_like_camera() {
  CameraDescription c;
  c.image_size = {1280, 960};
  c.K1 = cv::Matx33d(983.0, 0, 643.6, 0, 983.0, 493.4, 0, 0, 1);
  c.K2 = cv::Matx33d(985.0, 0, 640.2, 0, 985.0, 490.9, 0, 0, 1);
  c.D1 = (cv::Mat_<double>(1, 5) << -0.35, 0.15, 0, 0, 0);
  c.D2 = (cv::Mat_<double>(1, 5) << -0.34, 0.14, 0, 0, 0);
  cv::Mat r;
  cv::Rodrigues(cv::Vec3d(0.002, -0.004, 0.001), r);
  c.R = cv::Matx33d(r);
  c.T = {-0.24, 0.0005, 0.001};
  return c;
}

void BM_Debayer(benchmark::State& state) {
  const auto resolution = static_cast<DebayerResolution>(state.range(0));
  cv::Mat mosaic(960, 1280, CV_8UC1);
  cv::RNG(3).fill(mosaic, cv::RNG::UNIFORM, 0, 256);
  const std::span<const uint8_t> plane(mosaic.data, mosaic.total());
  cv::Mat bgr, scratch;
  for (auto _ : state) {
    if (!debayer_mosaic(plane, 1280, 960, BayerTile::kGBRG, resolution, bgr, scratch).ok()) {
      state.SkipWithError("debayer failed");
      break;
    }
    benchmark::DoNotOptimize(bgr.data);
  }
  state.SetLabel(to_string(resolution));
}
BENCHMARK(BM_Debayer)
    ->Arg(static_cast<int>(DebayerResolution::kFull))
    ->Arg(static_cast<int>(DebayerResolution::kHalfSuperpixel))
    ->Arg(static_cast<int>(DebayerResolution::kHalfArea))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RectifyHalf(benchmark::State& state) {
  auto rect = StereoRectifier::create(xb3_like_camera(), 0.5);
  if (!rect.ok()) {
    state.SkipWithError(rect.error().message.c_str());
    return;
  }
  cv::Mat left, right, lo, ro;
  scene_pair(left, right);
  for (auto _ : state) {
    (void)rect->rectify(left, right, lo, ro);
    benchmark::DoNotOptimize(lo.data);
  }
}
BENCHMARK(BM_RectifyHalf)->Unit(benchmark::kMillisecond)->UseRealTime();

// range(0): 0 = measured only, 1 = measured + filled, 2 = WLS; range(1): 1 = grey views, 3 = BGR views.
void BM_Disparity640(benchmark::State& state) {
  DisparityOptions o = StereoOptions{}.disparity;
  o.wls = state.range(0) == 2;
  auto m = DisparityMatcher::create(o);
  cv::Mat left, right, measured, filled;
  scene_pair(left, right);
  if (state.range(1) == 1) {
    cv::cvtColor(left, left, cv::COLOR_BGR2GRAY);
    cv::cvtColor(right, right, cv::COLOR_BGR2GRAY);
  }
  for (auto _ : state) {
    (void)m->compute(left, right, measured, state.range(0) == 1 ? &filled : nullptr);
    benchmark::DoNotOptimize(measured.data);
  }
  state.counters["density"] = disparity_density(measured);
}
BENCHMARK(BM_Disparity640)
    ->ArgsProduct({{0, 1, 2}, {1, 3}})
    ->ArgNames({"variant", "channels"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_Reproject640(benchmark::State& state) {
  auto m = DisparityMatcher::create(StereoOptions{}.disparity);
  cv::Mat left, right, measured;
  scene_pair(left, right);
  (void)m->compute(left, right, measured);
  RectifiedGeometry g;
  g.size = measured.size();
  g.f = 491.5;
  g.cx = 321.5;
  g.cy = 246.5;
  g.baseline = 0.24;
  std::vector<StereoPoint> points;
  points.reserve(measured.total());
  for (auto _ : state) {
    (void)reproject_disparity(measured, g, ReprojectionOptions{}, points);
    benchmark::DoNotOptimize(points.data());
  }
  state.counters["points"] = static_cast<double>(points.size());
}
BENCHMARK(BM_Reproject640)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
