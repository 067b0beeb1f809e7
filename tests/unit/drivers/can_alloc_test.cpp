// The driver's steady-state receive loop allocates nothing (issue 4, acceptance 6), counted by the test
// binary's one counting operator new (tests/unit/support/allocation_counter.hpp), on this thread only.
#include <linux/can/error.h>

#include <gtest/gtest.h>

#include "drivers/can_odometry/odometry_queue.hpp"
#include "drivers/sim/sim_can_bus.hpp"
#include "tests/unit/drivers/can_test_support.hpp"
#include "tests/unit/support/allocation_counter.hpp"

namespace lineloc::drivers {
namespace {

TEST(CanAllocation, CountingAllocatorSeesAllocations) {  // the probe itself works
  lineloc::testing::AllocationScope scope;
  void* p = ::operator new(16);  // a direct call: a new-expression may legally be elided
  scope.stop();
  ::operator delete(p);
  EXPECT_EQ(scope.count(), 1u);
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

  // Frames, foreign ids, error frames, timeouts of poll(), the queue: all in the measured window. The
  // window ends on what it has seen, or at a deadline: a spin count alone ended it after ~8000 frames on a
  // machine whose consumer outran the simulated bus.
  const uint64_t frames_before = driver.counters().frames;
  const int64_t deadline = monotonic_ns() + 10'000'000'000;
  lineloc::testing::AllocationScope scope;
  (*bus)->inject_error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_WARNING);
  while (monotonic_ns() < deadline) {
    driver.spin_once(10);
    drain();
    if (driver.counters().frames > frames_before + 50'000 && driver.bus_counters().error_frames > 0) break;
  }
  scope.stop();
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_GT(driver.counters().frames, frames_before + 10'000);
  EXPECT_GE(driver.bus_counters().error_frames, 1u);
}

}  // namespace
}  // namespace lineloc::drivers
