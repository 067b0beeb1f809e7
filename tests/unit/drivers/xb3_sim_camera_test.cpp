#include <gtest/gtest.h>

#include "core/camera/deinterleave.hpp"
#include "drivers/sim/sim_camera_source.hpp"
#include "drivers/sim/xb3_test_pattern.hpp"

namespace lineloc::drivers {
namespace {

using std::chrono::milliseconds;

// Under ThreadSanitizer every memory access is instrumented: rendering and decoding a 1280x960 frame runs
// several times slower (3 to 4 frames/s measured on a loaded 2-core machine), so real-time rates are not
// asserted there; the plain and ASan builds check them. TSan still watches the same threads and hand-offs.
#if defined(__SANITIZE_THREAD__)
constexpr bool kUnderTsan = true;
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
constexpr bool kUnderTsan = true;
#else
constexpr bool kUnderTsan = false;
#endif
#else
constexpr bool kUnderTsan = false;
#endif

SimCameraOptions unpaced() {
  SimCameraOptions options;
  options.paced = false;
  return options;
}

CameraConfig config_for(ColourCoding coding, double rate_hz) {
  CameraConfig c;
  c.layout = {coding, 1280, 960, default_sensor_map(coding)};
  c.rate_hz = rate_hz;
  return c;
}

TEST(Xb3SimCamera, DeliversTheConfiguredRateThroughTheDecoder) {
  SimCameraSource camera;
  ASSERT_TRUE(camera.configure(config_for(ColourCoding::kRgb8, 15.0)).ok());
  ASSERT_TRUE(camera.start().ok());
  BayerPlanes planes;
  int frames = 0;
  int64_t first = 0, last = 0;
  const int64_t wall0 = monotonic_ns();
  while (monotonic_ns() - wall0 < 2'000'000'000) {
    FrameLease lease;
    ASSERT_EQ(camera.next_frame(milliseconds(500), lease), FrameStatus::kOk) << camera.last_error();
    ASSERT_TRUE(deinterleave_frame(lease.frame().bytes, lease.frame().layout, planes).ok());
    if (frames == 0) first = lease.frame().timestamp_ns;
    last = lease.frame().timestamp_ns;
    ++frames;
  }
  const double wall_s = static_cast<double>(monotonic_ns() - wall0) * 1e-9;
  const double achieved = frames / wall_s;
  RecordProperty("achieved_hz", std::to_string(achieved));
  EXPECT_EQ(camera.stats().driver.frames.load(), static_cast<uint64_t>(frames));
  if (kUnderTsan) GTEST_SKIP() << "rate not checked under TSan: " << achieved << " frames/s achieved";
  EXPECT_NEAR(achieved, 15.0, 1.5) << frames << " frames in " << wall_s << " s";
  EXPECT_NEAR((frames - 1) / (static_cast<double>(last - first) * 1e-9), 15.0,
              0.01);  // stamps one period apart
  EXPECT_EQ(camera.stats().driver.drops.load(), 0u);
}

TEST(Xb3SimCamera, DecodedPlanesAreTheKnownScene) {
  for (ColourCoding coding : {ColourCoding::kRgb8, ColourCoding::kRaw16}) {
    SimCameraSource camera(unpaced());
    ASSERT_TRUE(camera.configure(config_for(coding, 15.0)).ok());
    ASSERT_TRUE(camera.start().ok());
    FrameLease lease;
    ASSERT_EQ(camera.next_frame(milliseconds(100), lease), FrameStatus::kOk);
    BayerPlanes planes;
    ASSERT_TRUE(deinterleave_frame(lease.frame().bytes, lease.frame().layout, planes).ok());
    ASSERT_EQ(planes.count, sensors_in(coding));
    for (int i = 0; i < planes.count; ++i) {
      const Sensor s = planes.sensor[i];
      const auto plane = planes.of(s);
      for (int y : {0, 1, 479, 958, 959}) {
        for (int x : {0, 1, 31, 32, 640, 1279}) {
          ASSERT_EQ(plane[y * 1280 + x], test_pattern_bayer_value(s, x, y))
              << to_string(s) << " " << x << "," << y;
        }
      }
    }
  }
}

TEST(Xb3SimCamera, InjectedDropsAreDetectedAndCountedExactly) {
  SimCameraOptions options;
  options.paced = false;
  options.drop_frames = {3, 10, 11, 12, 40};
  SimCameraSource camera(options);
  ASSERT_TRUE(camera.configure(config_for(ColourCoding::kRaw16, 15.0)).ok());
  ASSERT_TRUE(camera.start().ok());
  uint64_t previous = 0;
  uint64_t gaps = 0;
  for (int i = 0; i < 60; ++i) {
    FrameLease lease;
    ASSERT_EQ(camera.next_frame(milliseconds(100), lease), FrameStatus::kOk);
    if (i > 0) gaps += lease.frame().sequence - previous - 1;
    previous = lease.frame().sequence;
  }
  EXPECT_EQ(camera.stats().driver.drops.load(), 5u);
  EXPECT_EQ(gaps, 5u);  // the sequence numbers show the same losses
  EXPECT_EQ(camera.frames_generated(), 65u);
}

TEST(Xb3SimCamera, CorruptFramesAreCountedAndNeverDelivered) {
  SimCameraOptions options;
  options.paced = false;
  options.corrupt_frames = {0, 5, 6};
  SimCameraSource camera(options);
  ASSERT_TRUE(camera.configure(config_for(ColourCoding::kRgb8, 15.0)).ok());
  ASSERT_TRUE(camera.start().ok());
  std::vector<uint64_t> sequences;
  for (int i = 0; i < 10; ++i) {
    FrameLease lease;
    ASSERT_EQ(camera.next_frame(milliseconds(100), lease), FrameStatus::kOk);
    sequences.push_back(lease.frame().sequence);
  }
  EXPECT_EQ(camera.stats().corrupt.load(), 3u);
  EXPECT_EQ(camera.stats().driver.errors.load(), 3u);
  EXPECT_EQ(camera.stats().driver.drops.load(), 0u);  // damaged is not lost
  EXPECT_EQ(sequences.front(), 1u);
  EXPECT_EQ(sequences[4], 7u);  // 1 2 3 4 7: frames 5 and 6 were discarded
}

TEST(Xb3SimCamera, AConsumerHoldingEveryBufferExhaustsThePool) {
  SimCameraSource camera(unpaced());
  CameraConfig config = config_for(ColourCoding::kRaw16, 15.0);
  config.pool_buffers = 2;
  ASSERT_TRUE(camera.configure(config).ok());
  ASSERT_TRUE(camera.start().ok());
  FrameLease a, b, c;
  ASSERT_EQ(camera.next_frame(milliseconds(10), a), FrameStatus::kOk);
  ASSERT_EQ(camera.next_frame(milliseconds(10), b), FrameStatus::kOk);
  EXPECT_EQ(camera.next_frame(milliseconds(10), c), FrameStatus::kPoolExhausted);
  EXPECT_EQ(camera.stats().pool_exhausted.load(), 1u);
  a.reset();
  EXPECT_EQ(camera.next_frame(milliseconds(10), c), FrameStatus::kOk);
}

TEST(Xb3SimCamera, PacedCameraTimesOutAndLosesFramesNobodyFetched) {
  SimCameraSource camera;
  ASSERT_TRUE(camera.configure(config_for(ColourCoding::kRaw16, 50.0)).ok());  // 20 ms period
  ASSERT_TRUE(camera.start().ok());
  FrameLease lease;
  EXPECT_EQ(camera.next_frame(milliseconds(1), lease), FrameStatus::kTimeout);
  ASSERT_EQ(camera.next_frame(milliseconds(100), lease), FrameStatus::kOk);
  lease.reset();
  // 200 ms late = 10 periods; the 4-buffer ring keeps only the last few.
  const timespec pause{0, 200'000'000};
  nanosleep(&pause, nullptr);
  ASSERT_EQ(camera.next_frame(milliseconds(100), lease), FrameStatus::kOk);
  EXPECT_GE(camera.stats().driver.drops.load(), 5u);
  EXPECT_LE(camera.stats().driver.drops.load(), 7u);
}

TEST(Xb3SimCamera, LifecycleIsEnforced) {
  SimCameraSource camera;
  FrameLease lease;
  EXPECT_EQ(camera.next_frame(milliseconds(1), lease), FrameStatus::kNotRunning);
  EXPECT_FALSE(camera.start().ok());
  CameraConfig bad = config_for(ColourCoding::kRgb8, 0.0);
  EXPECT_FALSE(camera.configure(bad).ok());
  ASSERT_TRUE(camera.configure(config_for(ColourCoding::kRgb8, 15.0)).ok());
  ASSERT_TRUE(camera.start().ok());
  EXPECT_EQ(camera.lifecycle(), Lifecycle::kRunning);
  EXPECT_EQ(camera.health(), Health::kOk);
  EXPECT_FALSE(camera.configure(config_for(ColourCoding::kRgb8, 15.0)).ok());
  camera.stop();
  camera.stop();
  EXPECT_EQ(camera.lifecycle(), Lifecycle::kStopped);
  EXPECT_EQ(camera.next_frame(milliseconds(1), lease), FrameStatus::kNotRunning);
}

}  // namespace
}  // namespace lineloc::drivers

namespace lineloc::drivers {
namespace {

TEST(Xb3SimCamera, RandomFaultsAreAllAccountedFor) {
  SimCameraOptions options = unpaced();
  options.drop_rate = 0.1;
  options.corrupt_rate = 0.05;
  options.seed = 7;
  SimCameraSource camera(options);
  CameraConfig config;
  config.layout = {ColourCoding::kRaw16, 64, 48, default_sensor_map(ColourCoding::kRaw16)};
  ASSERT_TRUE(camera.configure(config).ok());
  ASSERT_TRUE(camera.start().ok());
  for (int i = 0; i < 500; ++i) {
    FrameLease lease;
    ASSERT_EQ(camera.next_frame(std::chrono::milliseconds(10), lease), FrameStatus::kOk);
  }
  const auto& s = camera.stats();
  EXPECT_GT(s.driver.drops.load(), 20u);
  EXPECT_GT(s.corrupt.load(), 5u);
  // Every generated frame is delivered, counted lost or counted corrupt (the simulator stops generating at
  // the frame it delivers, so no loss is still unseen).
  EXPECT_EQ(s.driver.frames.load() + s.driver.drops.load() + s.corrupt.load(), camera.frames_generated());
}

}  // namespace
}  // namespace lineloc::drivers
