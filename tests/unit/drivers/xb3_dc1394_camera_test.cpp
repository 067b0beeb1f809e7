// The libdc1394 path on a real Bumblebee XB3. Skips where there is none (CI, containers).
#include <gtest/gtest.h>

#include "core/camera/deinterleave.hpp"
#include "drivers/xb3/dc1394_camera_source.hpp"

namespace lineloc::drivers {
namespace {

using std::chrono::milliseconds;

bool xb3_present() {
  Dc1394Context context(dc1394_new());
  return context && find_xb3(context.get(), std::nullopt).ok();
}

TEST(Xb3Dc1394Camera, BayerTileRegisterReadsAsAscii) {
  EXPECT_EQ(bayer_tile_from_register(0x47425247), "GBRG");
  EXPECT_EQ(bayer_tile_from_register(0x59595959), "YYYY");  // monochrome XB3
  EXPECT_EQ(bayer_tile_from_register(0x00000000), "????");
}

TEST(Xb3Dc1394Camera, StartFailsCleanlyWithoutACamera) {
  if (xb3_present()) GTEST_SKIP() << "a camera is attached; this checks the absent case";
  Dc1394CameraSource camera(0x00b09d0100000001ull);
  const Status configured = camera.configure(CameraConfig{});
  if (!configured) {
    EXPECT_NE(configured.error().message.find("libdc1394"), std::string::npos);
    return;
  }
  const Status started = camera.start();
  ASSERT_FALSE(started.ok());
  EXPECT_NE(started.error().message.find("00b09d0100000001"), std::string::npos) << started.error().message;
  EXPECT_EQ(camera.health(), Health::kDown);
  FrameLease lease;
  EXPECT_EQ(camera.next_frame(milliseconds(1), lease), FrameStatus::kNotRunning);
}

TEST(Xb3Dc1394Camera, GrabsFramesFromARealXb3) {
  if (!xb3_present()) GTEST_SKIP() << "no Bumblebee XB3 found by libdc1394";
  Dc1394CameraSource camera;
  ASSERT_TRUE(camera.configure(CameraConfig{}).ok());
  const Status started = camera.start();
  ASSERT_TRUE(started.ok()) << started.error().message;
  EXPECT_EQ(camera.registers().bayer_tile.size(), 4u);
  BayerPlanes planes;
  int frames = 0;
  for (int i = 0; i < 60; ++i) {
    FrameLease lease;
    const FrameStatus status = camera.next_frame(milliseconds(1000), lease);
    if (status != FrameStatus::kOk) continue;
    ASSERT_TRUE(deinterleave_frame(lease.frame().bytes, lease.frame().layout, planes).ok());
    ++frames;
  }
  camera.stop();
  EXPECT_GE(frames, 50) << camera.health_json();
  RecordProperty("health", camera.health_json());
}

}  // namespace
}  // namespace lineloc::drivers
