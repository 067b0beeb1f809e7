// The driver's steady-state receive loop allocates nothing (issue 4, acceptance 6). This file replaces the
// global operator new/delete with counting versions; they only count on the thread that armed them, and
// only while armed, so every other test in the binary is unaffected.
#include <linux/can/error.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "drivers/can_odometry/odometry_queue.hpp"
#include "drivers/sim/sim_can_bus.hpp"
#include "tests/unit/drivers/can_test_support.hpp"

namespace {
thread_local bool t_counting = false;
thread_local uint64_t t_allocations = 0;

void* counted_alloc(std::size_t size) {
  if (t_counting) ++t_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return counted_alloc(size); }
void* operator new[](std::size_t size) { return counted_alloc(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace lineloc::drivers {
namespace {

TEST(CanAllocation, CountingAllocatorSeesAllocations) {  // the probe itself works
  t_allocations = 0;
  t_counting = true;
  auto* p = new int(3);
  t_counting = false;
  delete p;
  EXPECT_EQ(t_allocations, 1u);
}

TEST(CanAllocation, SteadyStateReceiveLoopDoesNotAllocate) {
  testing::TempSocketDir dir;
  sim::SimCanBusOptions options;
  options.socket_path = dir.socket();
  options.rate_hz = 0;
  auto bus = sim::SimCanBus::start(options, std::make_unique<testing::SequenceSource>(0, 7));
  ASSERT_TRUE(bus) << bus.error().message;
  CanOdometryConfig config;
  config.interface = "unix:" + dir.socket();
  OdometryQueue queue;
  CanOdometryDriver driver;
  ASSERT_TRUE(driver.configure(config, [&queue](const OdometryIncrement& inc) { return queue.push(inc); }));
  ASSERT_TRUE(driver.start());
  OdometryIncrement inc;
  auto drain = [&] {
    while (queue.pop(inc)) {
    }
  };
  // Warm up: connection, first reference frame.
  ASSERT_TRUE(testing::spin_until(
      driver,
      [&] {
        drain();
        return driver.counters().frames > 1000;
      },
      5.0));

  // Frames, foreign ids, error frames, timeouts of poll(), the queue: all in the measured window.
  const uint64_t frames_before = driver.counters().frames;
  t_allocations = 0;
  t_counting = true;
  for (int i = 0; i < 2000; ++i) {
    if (i == 0) (*bus)->inject_error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_WARNING);
    driver.spin_once(10);
    drain();
    if (driver.counters().frames > frames_before + 50'000 && driver.bus_counters().error_frames > 0) break;
  }
  t_counting = false;
  EXPECT_EQ(t_allocations, 0u);
  EXPECT_GT(driver.counters().frames, frames_before + 10'000);
  EXPECT_GE(driver.bus_counters().error_frames, 1u);
}

}  // namespace
}  // namespace lineloc::drivers
