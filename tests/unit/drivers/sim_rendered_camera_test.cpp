// The rendered camera on its own (fixed truth callbacks): frames come in the configured layout, honour its
// byte -> sensor map, are stamped with the instant rendered, and decode through core/camera and the image
// path into a scan whose building points lie on the world's wall; bad options and layouts are clear errors.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/common/executor.hpp"
#include "core/scan/image_scan_builder.hpp"
#include "drivers/sim/rendered_camera_source.hpp"
#include "tests/unit/drivers/sim_robot_support.hpp"

namespace lineloc::drivers::sim {
namespace {

constexpr double kWallX = 10.0;  // the front wall of the one building, straight ahead of the robot

std::shared_ptr<const lineloc::sim::World> one_wall_world() {
  auto w = std::make_shared<lineloc::sim::World>();
  w->buildings.push_back({{{kWallX, -20}, {kWallX + 20, -20}, {kWallX + 20, 20}, {kWallX, 20}}, 8.0, "box"});
  w->extent.extend(Vec2(-30, -30));
  w->extent.extend(Vec2(kWallX + 40, 30));
  return w;
}

struct Head {
  double pan = 0, tilt = 0;
};

RenderedCameraOptions options(const CameraDescription& camera, const Head* head, uint64_t* poses_asked) {
  RenderedCameraOptions o;
  o.world = one_wall_world();
  o.camera = camera;
  o.seed = 5;
  o.true_pose = [poses_asked](int64_t) {
    if (poses_asked) ++*poses_asked;
    return Pose2{};
  };
  o.true_head = [head](int64_t) { return HeadAngles{head->pan, head->tilt}; };
  return o;
}

CameraConfig layout_of(const CameraDescription& camera) {
  CameraConfig c;
  c.layout.coding = ColourCoding::kRgb8;
  c.layout.width = camera.image_size.width;
  c.layout.height = camera.image_size.height;
  c.rate_hz = 100;
  return c;
}

TEST(SimRenderedCamera, FramesHaveTheConfiguredLayoutAndTheInstantRendered) {
  testing::SerialOpenCv serial;
  const CameraDescription camera = testing::small_sim_camera(0.125);
  Head head;
  uint64_t asked = 0;
  RenderedCameraSource a(options(camera, &head, &asked));
  CameraConfig config = layout_of(camera);
  ASSERT_TRUE(a.configure(config)) << a.last_error();
  ASSERT_TRUE(a.start());
  FrameLease fa;
  const int64_t before = monotonic_ns();
  ASSERT_EQ(a.next_frame(std::chrono::seconds(30), fa), FrameStatus::kOk) << a.last_error();
  const int64_t after = monotonic_ns();
  EXPECT_EQ(std::string(a.kind()), "sim-render");
  EXPECT_EQ(fa.frame().bytes.size(), expected_frame_bytes(config.layout));
  EXPECT_EQ(fa.frame().layout.width, 160);
  EXPECT_GE(fa.frame().timestamp_ns, before);
  EXPECT_LE(fa.frame().timestamp_ns, after);
  EXPECT_EQ(asked, 1u);

  // The same frame with another byte -> sensor map: every sensor's bytes move to the configured byte.
  RenderedCameraSource b(options(camera, &head, nullptr));
  config.layout.sensors.byte_to_sensor = {Sensor::kLeft, Sensor::kRight, Sensor::kMiddle};
  ASSERT_TRUE(b.configure(config)) << b.last_error();
  ASSERT_TRUE(b.start());
  FrameLease fb;
  ASSERT_EQ(b.next_frame(std::chrono::seconds(30), fb), FrameStatus::kOk) << b.last_error();
  const auto& ma = fa.frame().layout.sensors.byte_to_sensor;
  const auto& mb = fb.frame().layout.sensors.byte_to_sensor;
  std::size_t differing = 0;
  for (int ib = 0; ib < 3; ++ib) {
    const int ia = static_cast<int>(std::find(ma.begin(), ma.end(), mb[ib]) - ma.begin());
    for (std::size_t p = 0; p < fa.frame().bytes.size() / 3; ++p) {
      differing += fa.frame().bytes[3 * p + ia] != fb.frame().bytes[3 * p + ib];
    }
  }
  EXPECT_EQ(differing, 0u);
  // ...and the sensors do see different images (else the check above proves nothing).
  std::size_t left_vs_right = 0;
  for (std::size_t p = 0; p < fa.frame().bytes.size() / 3; ++p) {
    left_vs_right += fa.frame().bytes[3 * p] != fa.frame().bytes[3 * p + 2];
  }
  EXPECT_GT(left_vs_right, fa.frame().bytes.size() / 30);
}

// Through the image path: looking at the wall, building-height points lie on it; looking away, there are
// next to none (only ground and sky behind the robot).
TEST(SimRenderedCamera, FramesDecodeIntoPointsOnTheWall) {
  testing::SerialOpenCv serial;
  const CameraDescription camera = testing::small_sim_camera(0.25);  // 320 x 240
  Head head;
  head.tilt = deg2rad(20);
  RenderedCameraSource source(options(camera, &head, nullptr));
  ASSERT_TRUE(source.configure(layout_of(camera))) << source.last_error();
  ASSERT_TRUE(source.start());

  ImageScanOptions scan_options;
  scan_options.stereo.scale = 1.0;
  auto builder = ImageScanBuilder::create(camera, scan_options, nullptr);
  ASSERT_TRUE(builder) << builder.error().message;
  std::vector<FrameLease> frames(2);
  const double pans[] = {0.0, deg2rad(180)};
  std::vector<RawView> views;
  for (int i = 0; i < 2; ++i) {
    head.pan = pans[i];
    ASSERT_EQ(source.next_frame(std::chrono::seconds(60), frames[i]), FrameStatus::kOk)
        << source.last_error();
    views.push_back({frames[i].frame().bytes, frames[i].frame().layout, pans[i], head.tilt});
  }
  int64_t fake = 0;
  auto scan =
      (*builder)->build(views, 0.0, serial_executor(), [&] { return 1e-3 * static_cast<double>(++fake); });
  ASSERT_TRUE(scan) << scan.error().message;

  // Points at wall height split by view direction; the wall ahead spans x = 10 m, nothing stands behind
  // (the rendered sky does give a few far matches there, spread out, not on any wall).
  std::vector<double> ahead;
  std::size_t mirrored = 0;  // behind, where a wall would be if the pan were the wrong way round
  for (const ScanPoint& p : scan->points) {
    if (p.z < 1.0 || p.z > 8.0) continue;
    if (p.x > 0) ahead.push_back(p.x);
    if (std::abs(p.x + kWallX) < 1.0) ++mirrored;
  }
  ASSERT_GT(ahead.size(), 300u);
  std::sort(ahead.begin(), ahead.end());
  EXPECT_NEAR(ahead[ahead.size() / 2], kWallX, 0.5);
  const auto on_wall =
      std::count_if(ahead.begin(), ahead.end(), [](double x) { return std::abs(x - kWallX) < 1.0; });
  EXPECT_GT(static_cast<double>(on_wall), 0.8 * static_cast<double>(ahead.size()));
  EXPECT_LT(mirrored, static_cast<std::size_t>(on_wall) / 10) << on_wall;
}

TEST(SimRenderedCamera, AFrameDueAfterTheDeadlineTimesOut) {
  testing::SerialOpenCv serial;
  const CameraDescription camera = testing::small_sim_camera(0.125);
  Head head;
  RenderedCameraSource source(options(camera, &head, nullptr));
  CameraConfig config = layout_of(camera);
  config.rate_hz = 0.05;  // the next exposure is 20 s after the first
  ASSERT_TRUE(source.configure(config));
  ASSERT_TRUE(source.start());
  FrameLease first, second;
  ASSERT_EQ(source.next_frame(std::chrono::seconds(30), first), FrameStatus::kOk);
  first.reset();
  EXPECT_EQ(source.next_frame(std::chrono::milliseconds(5), second), FrameStatus::kTimeout);
  EXPECT_EQ(source.frames_rendered(), 1u);
}

TEST(SimRenderedCamera, BadOptionsAndLayoutsAreClearErrors) {
  const CameraDescription camera = testing::small_sim_camera(0.125);
  Head head;
  auto message = [](RenderedCameraSource& s, const CameraConfig& c) {
    const Status st = s.configure(c);
    return st ? std::string("ok") : st.error().message;
  };
  {
    RenderedCameraOptions o = options(camera, &head, nullptr);
    o.true_head = nullptr;
    RenderedCameraSource s(std::move(o));
    EXPECT_NE(message(s, layout_of(camera)).find("callbacks"), std::string::npos);
  }
  {
    RenderedCameraOptions o = options(camera, &head, nullptr);
    o.world.reset();
    RenderedCameraSource s(std::move(o));
    EXPECT_NE(message(s, layout_of(camera)).find("no world"), std::string::npos);
  }
  {
    RenderedCameraOptions o = options(camera, &head, nullptr);
    o.camera.T_base_head.reset();
    RenderedCameraSource s(std::move(o));
    EXPECT_NE(message(s, layout_of(camera)).find("T_base_head"), std::string::npos);
  }
  RenderedCameraSource s(options(camera, &head, nullptr));
  CameraConfig c = layout_of(camera);
  c.layout.coding = ColourCoding::kRaw16;
  c.layout.sensors = default_sensor_map(ColourCoding::kRaw16);
  EXPECT_NE(message(s, c).find("RGB8"), std::string::npos);
  c = layout_of(camera);
  c.layout.width = 320;
  EXPECT_NE(message(s, c).find("320x120 differs from the camera description's image_size 160x120"),
            std::string::npos)
      << message(s, c);
  FrameLease lease;
  EXPECT_EQ(s.next_frame(std::chrono::milliseconds(1), lease), FrameStatus::kNotRunning);
}

}  // namespace
}  // namespace lineloc::drivers::sim
