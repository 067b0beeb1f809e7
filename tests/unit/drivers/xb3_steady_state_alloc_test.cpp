// The camera loop (next_frame, decode, release) allocates nothing once running. This file replaces the global
// operator new/delete for the whole test binary, but they only count while `counting` is set, on this thread.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <new>

#include "core/camera/deinterleave.hpp"
#include "drivers/sim/sim_camera_source.hpp"
#include "drivers/xb3/frame_recorder.hpp"
#include "drivers/xb3/replay_camera_source.hpp"

// GCC sees our delete's free() inlined against our new's malloc() and calls it a mismatch; it is not.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace {
thread_local bool counting = false;
thread_local long allocations = 0;
}  // namespace

void* operator new(std::size_t n) {
  if (counting) ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return ::operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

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
  allocations = 0;
  counting = true;
  bool ok = true;
  for (int i = 0; i < frames && ok; ++i) {
    ok = camera.next_frame(milliseconds(100), lease) == FrameStatus::kOk &&
         deinterleave_frame(lease.frame().bytes, lease.frame().layout, planes).ok();
    lease.reset();
  }
  counting = false;
  return ok ? allocations : -1;
}

TEST(Xb3SteadyState, CountingIsLiveInThisBinary) {
  // Guards the tests below against an operator new that is not ours (they would pass vacuously).
  // A direct call: unlike a new-expression the compiler may not elide it.
  allocations = 0;
  counting = true;
  void* p = ::operator new(16);
  counting = false;
  ::operator delete(p);
  EXPECT_EQ(allocations, 1);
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
