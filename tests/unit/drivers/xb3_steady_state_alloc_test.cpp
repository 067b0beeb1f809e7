// The camera loop (next_frame, decode, release) allocates nothing once running, counted by the test binary's
// one counting operator new (tests/unit/support/allocation_counter.hpp), on this thread only.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <new>

#include "core/camera/deinterleave.hpp"
#include "drivers/sim/sim_camera_source.hpp"
#include "drivers/xb3/frame_recorder.hpp"
#include "drivers/xb3/replay_camera_source.hpp"
#include "tests/unit/support/allocation_counter.hpp"

namespace lineloc::drivers {
namespace {

using std::chrono::milliseconds;

// Runs `frames` iterations of the steady loop and returns the allocations made during them.
long allocations_in_loop(CameraSource& camera, int frames) {
  BayerPlanes planes;
  FrameLease lease;
  // Warm-up: the first decode sizes the planes.
  if (camera.next_frame(milliseconds(100), lease) != FrameStatus::kOk) return -1;
  if (!deinterleave_frame(lease.frame().bytes, lease.frame().layout, planes).ok()) return -1;
  lineloc::testing::AllocationScope scope;
  bool ok = true;
  for (int i = 0; i < frames && ok; ++i) {
    ok = camera.next_frame(milliseconds(100), lease) == FrameStatus::kOk &&
         deinterleave_frame(lease.frame().bytes, lease.frame().layout, planes).ok();
    lease.reset();
  }
  scope.stop();
  return ok ? static_cast<long>(scope.count()) : -1;
}

TEST(Xb3SteadyState, CountingIsLiveInThisBinary) {
  // Guards the tests below against an operator new that is not ours (they would pass vacuously).
  // A direct call: unlike a new-expression the compiler may not elide it.
  lineloc::testing::AllocationScope scope;
  void* p = ::operator new(16);
  scope.stop();
  ::operator delete(p);
  EXPECT_EQ(scope.count(), 1u);
}

TEST(Xb3SteadyState, SimCameraLoopDoesNotAllocate) {
  SimCameraOptions options;
  options.paced = false;
  options.drop_frames = {5, 9};
  options.corrupt_frames = {7};  // the fault paths are part of the steady state too
  SimCameraSource camera(options);
  CameraConfig config;
  ASSERT_TRUE(camera.configure(config).ok());
  ASSERT_TRUE(camera.start().ok());
  EXPECT_EQ(allocations_in_loop(camera, 30), 0);
  EXPECT_EQ(camera.stats().driver.drops.load(), 2u);
}

TEST(Xb3SteadyState, ReplayCameraLoopDoesNotAllocate) {
  const auto dir = std::filesystem::temp_directory_path() / ("xb3_alloc_replay_" + std::to_string(getpid()));
  CameraConfig config;
  config.layout = {ColourCoding::kRaw16, 128, 96, default_sensor_map(ColourCoding::kRaw16)};
  {
    FrameRecorder recorder(dir);
    std::vector<uint8_t> bytes(expected_frame_bytes(config.layout), 7);
    for (int i = 0; i < 12; ++i)
      ASSERT_TRUE(recorder.record(RawFrame{0, (i + 1) * 1'000'000, config.layout, bytes}).ok());
    ASSERT_TRUE(recorder.finish().ok());
  }
  ReplayCameraSource camera(dir);
  ASSERT_TRUE(camera.configure(config).ok());
  ASSERT_TRUE(camera.start().ok());
  EXPECT_EQ(allocations_in_loop(camera, 10), 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lineloc::drivers
