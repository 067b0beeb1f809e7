// Rendered geometry is what stereo must recover: a fronto-parallel wall at a known depth appears shifted
// by f B / Z between the decoded left and right images, labels mark it building, and a tree in front
// hides it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "sim/render/ray_table.hpp"
#include "tests/unit/sim/render_test_support.hpp"

namespace lineloc::sim {
namespace {

using render_test::decode_sensor;
using render_test::sim_camera;
using render_test::wall_world;

cv::Mat grey(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

// Disparity of the left patch centred at (x, y) found in the right image along the same row, with a
// parabola through the best normalized-correlation score and its neighbours.
double match_along_row(const cv::Mat& left, const cv::Mat& right, int x, int y, int half, int max_disparity) {
  const cv::Mat patch = left(cv::Rect(x - half, y - half, 2 * half + 1, 2 * half + 1));
  const cv::Rect strip(x - half - max_disparity, y - half, 2 * half + 1 + max_disparity, 2 * half + 1);
  cv::Mat score;
  cv::matchTemplate(right(strip), patch, score, cv::TM_CCOEFF_NORMED);
  cv::Point best;
  cv::minMaxLoc(score, nullptr, nullptr, nullptr, &best);
  double offset = best.x;
  if (best.x > 0 && best.x + 1 < score.cols) {
    const float a = score.at<float>(0, best.x - 1), b = score.at<float>(0, best.x),
                c = score.at<float>(0, best.x + 1);
    offset += 0.5 * (a - c) / (a - 2 * b + c);
  }
  return max_disparity - offset;  // strip x = offset is right-image column x - max_disparity + offset
}

TEST(RenderGeometry, WallAtKnownDepthLandsAtTheExpectedDisparity) {
  const CameraDescription camera = sim_camera(0.5);
  const double front = 10.0;
  auto renderer = WorldRenderer::create(wall_world(front), camera, {}, 5);
  ASSERT_TRUE(renderer) << renderer.error().message;
  ViewRequest r;
  r.labels = true;
  const RenderedView view = (*renderer)->render(r);
  const RawFrameLayout layout = (*renderer)->layout();
  const cv::Mat left = grey(decode_sensor(view.raw, layout, Sensor::kLeft, camera.bayer));
  const cv::Mat right = grey(decode_sensor(view.raw, layout, Sensor::kRight, camera.bayer));

  // Camera 1 looks along +x at pan = tilt = 0, so the wall's depth is its distance from the camera centre.
  const double depth = front - (*renderer)->world_from_camera1(r).translation().x();
  const double expected = camera.K1(0, 0) * camera.baseline() / depth;
  std::vector<double> found;
  const int cx = static_cast<int>(camera.K1(0, 2)), cy = static_cast<int>(camera.K1(1, 2));
  for (const int dx : {-120, -60, 0, 60, 120}) {
    for (const int dy : {-60, 0, 60}) {
      ASSERT_EQ(view.labels.at<std::uint8_t>(cy + dy, cx + dx), 1) << "not on the building";
      found.push_back(match_along_row(left, right, cx + dx, cy + dy, 12, 40));
    }
  }
  std::sort(found.begin(), found.end());
  const double median = found[found.size() / 2];
  EXPECT_NEAR(median, expected, 0.3) << "expected f B / Z = " << expected;
  // Nearly every patch matches (the facade is textured where stereo looks), not just the median.
  const auto good =
      std::count_if(found.begin(), found.end(), [&](double d) { return std::abs(d - expected) < 0.5; });
  EXPECT_GE(good, static_cast<long>(found.size()) - 2);
}

TEST(RenderGeometry, TreeInFrontOccludesTheWallAndIsLabelledTree) {
  const CameraDescription camera = sim_camera(0.25);
  ViewRequest r;
  r.labels = true;
  r.clean_image = true;
  auto bare = WorldRenderer::create(wall_world(10.0), camera, {}, 5);
  auto treed = WorldRenderer::create(wall_world(10.0, true), camera, {}, 5);
  ASSERT_TRUE(bare && treed);
  const RenderedView a = (*bare)->render(r), b = (*treed)->render(r);
  // The tree stands 5 m ahead on camera 1's axis: the image centre sees its crown instead of the wall.
  const int cx = static_cast<int>(camera.K1(0, 2)), cy = static_cast<int>(camera.K1(1, 2));
  EXPECT_EQ(a.labels.at<std::uint8_t>(cy, cx), 1);
  EXPECT_EQ(b.labels.at<std::uint8_t>(cy, cx), 5);
  EXPECT_NE(a.clean.at<cv::Vec3b>(cy, cx), b.clean.at<cv::Vec3b>(cy, cx));
  // Far to the side of the crown (1 m radius at 5 m: about 0.2 rad) the wall is still there.
  const int side = cx + static_cast<int>(0.35 * camera.K1(0, 0));
  EXPECT_EQ(b.labels.at<std::uint8_t>(cy, side), 1);
  // Sky above the roof, ground below.
  EXPECT_EQ(b.labels.at<std::uint8_t>(1, cx), 0);
  EXPECT_EQ(b.labels.at<std::uint8_t>(camera.image_size.height - 2, cx), 3);
  // The crown is green-dominated, the way foliage should look.
  const cv::Vec3b leaf = b.clean.at<cv::Vec3b>(cy, cx);
  EXPECT_GT(leaf[1], leaf[2]);
}

TEST(RenderGeometry, RayTableFollowsTheDistortionOfTheDescription) {
  const cv::Matx33d K(500, 0, 320, 0, 500, 240, 0, 0, 1);
  auto plain = build_ray_table({640, 480}, K, cv::Mat::zeros(1, 5, CV_64F));
  cv::Mat D = (cv::Mat_<double>(1, 5) << -0.3, 0.1, 0, 0, 0);
  auto barrel = build_ray_table({640, 480}, K, D);
  ASSERT_TRUE(plain && barrel);
  // The centre ray is the optical axis either way; a corner ray of a barrel lens looks farther out.
  EXPECT_NEAR(plain->at(320, 240).z(), 1.0f, 1e-6f);
  EXPECT_NEAR(barrel->at(320, 240).z(), 1.0f, 1e-6f);
  EXPECT_LT(barrel->at(0, 0).z(), plain->at(0, 0).z() - 0.01f);
  EXPECT_FALSE(build_ray_table({640, 480}, cv::Matx33d::zeros(), cv::Mat()));
}

}  // namespace
}  // namespace lineloc::sim
