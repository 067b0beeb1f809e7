// The raw frame the renderer writes is what the XB3 sends: each sensor's Bayer samples, with noise, in
// the byte sensor_bytes names. Decoding it with the core camera code gives back the clean image.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/camera/deinterleave.hpp"
#include "sim/render/sensor_model.hpp"
#include "tests/unit/sim/render_test_support.hpp"

namespace lineloc::sim {
namespace {

using render_test::decode_sensor;
using render_test::sim_camera;
using render_test::wall_world;

ViewRequest view_of_wall() {
  ViewRequest r;
  r.tilt = 0.2;  // some sky above the building, some ground below
  r.labels = true;
  r.clean_image = true;
  return r;
}

TEST(RenderRawFrame, BayerSamplesAreTheCleanImageThroughTheTileWithinNoise) {
  const CameraDescription camera = sim_camera(0.5);
  auto renderer = WorldRenderer::create(wall_world(12.0), camera, {}, 3);
  ASSERT_TRUE(renderer) << renderer.error().message;
  const RenderedView view = (*renderer)->render(view_of_wall());
  const RawFrameLayout layout = (*renderer)->layout();
  ASSERT_EQ(view.raw.size(), expected_frame_bytes(layout));

  BayerPlanes planes;
  ASSERT_TRUE(deinterleave_frame(view.raw, layout, planes));
  const std::span<const std::uint8_t> left = planes.of(Sensor::kLeft);  // camera 1
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int y = 0; y < layout.height; ++y) {
    for (int x = 0; x < layout.width; ++x) {
      const int clean = view.clean.at<cv::Vec3b>(y, x)[bayer_channel(camera.bayer, x, y)];
      if (clean < 5 || clean > 250) continue;  // clipping biases the noise
      const double diff = left[static_cast<std::size_t>(y) * layout.width + x] - clean;
      sum += diff;
      sum2 += diff * diff;
      ++n;
    }
  }
  ASSERT_GT(n, layout.width * layout.height / 2);
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_LT(std::abs(mean), 0.3);
  // Shot + read noise of the default sensor at mid-grey signals: about 1.5 to 3 DN.
  EXPECT_GT(sd, 1.0);
  EXPECT_LT(sd, 4.0);
}

TEST(RenderRawFrame, DeinterleaveAndDebayerReproduceTheCleanImage) {
  const CameraDescription camera = sim_camera(0.5);
  auto renderer = WorldRenderer::create(wall_world(12.0), camera, {}, 3);
  ASSERT_TRUE(renderer) << renderer.error().message;
  const RenderedView view = (*renderer)->render(view_of_wall());
  const cv::Mat decoded = decode_sensor(view.raw, (*renderer)->layout(), Sensor::kLeft, camera.bayer);

  // Compare after a blur: demosaicking interpolates, so single pixels at edges differ by design.
  auto error_against = [&](const cv::Mat& image) {
    cv::Mat a, b, diff;
    cv::GaussianBlur(image, a, cv::Size(5, 5), 1.5);
    cv::GaussianBlur(view.clean, b, cv::Size(5, 5), 1.5);
    cv::absdiff(a, b, diff);
    const cv::Scalar m = cv::mean(diff);
    return (m[0] + m[1] + m[2]) / 3.0;
  };
  const double error = error_against(decoded);
  EXPECT_LT(error, 3.0);
  // The same planes decoded with the red and blue swapped are clearly worse: the test sees the tile.
  cv::Mat swapped;
  cv::cvtColor(decoded, swapped, cv::COLOR_BGR2RGB);
  EXPECT_GT(error_against(swapped), 2.0 * error);
}

TEST(RenderRawFrame, SensorBytesPlaceEachSensorWhereTheDescriptionSays) {
  CameraDescription camera = sim_camera(0.25);
  auto a = WorldRenderer::create(wall_world(12.0), camera, {}, 3);
  camera.sensor_bytes = {Sensor::kLeft, Sensor::kMiddle, Sensor::kRight};
  auto b = WorldRenderer::create(wall_world(12.0), camera, {}, 3);
  ASSERT_TRUE(a && b);
  const RenderedView va = (*a)->render(view_of_wall()), vb = (*b)->render(view_of_wall());
  BayerPlanes pa, pb;
  ASSERT_TRUE(deinterleave_frame(va.raw, (*a)->layout(), pa));
  ASSERT_TRUE(deinterleave_frame(vb.raw, (*b)->layout(), pb));
  for (const Sensor s : {Sensor::kLeft, Sensor::kMiddle, Sensor::kRight}) {
    const auto x = pa.of(s), y = pb.of(s);
    EXPECT_TRUE(std::equal(x.begin(), x.end(), y.begin(), y.end())) << to_string(s);
  }
  EXPECT_NE(va.raw, vb.raw);  // the bytes did move
}

TEST(RenderRawFrame, SameSeedSameBytesAndNoiseVariesByView) {
  const CameraDescription camera = sim_camera(0.25);
  const World world = wall_world(12.0, true);
  auto a = WorldRenderer::create(world, camera, {}, 7);
  auto b = WorldRenderer::create(world, camera, {}, 7);
  auto c = WorldRenderer::create(world, camera, {}, 8);
  ASSERT_TRUE(a && b && c);
  ViewRequest r = view_of_wall();
  const RenderedView va = (*a)->render(r);
  EXPECT_EQ(va.raw, (*b)->render(r).raw);
  EXPECT_NE(va.raw, (*c)->render(r).raw);  // other facade style, light and noise

  r.view = 1;  // same pose and scan, another view number: same scene, fresh noise
  const RenderedView other = (*a)->render(r);
  EXPECT_NE(va.raw, other.raw);
  EXPECT_EQ(cv::norm(va.clean, other.clean, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace lineloc::sim
