// USB hotplug -> reconnect wiring: a synthetic "arrived" event, dispatched through the router from another
// thread (as the monitor's event thread would), makes the Biclops driver reopen its pty and the CAN driver
// its simulated bus, counted in reconnects; and an arrival cuts a long reconnect backoff short.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "drivers/sim/sim_can_bus.hpp"
#include "drivers/usb/hotplug_reconnect.hpp"
#include "tests/unit/drivers/biclops_sim_rig.hpp"
#include "tests/unit/drivers/can_test_support.hpp"

namespace lineloc::drivers {
namespace {

constexpr UsbId kFtdi{0x0403, 0x6001}, kCandle{0x1d50, 0x606f};

// Dispatches `event` on a thread of its own, like UsbHotplugMonitor's event thread; returns the calls made.
int dispatch_from_another_thread(const UsbHotplugRouter& router, UsbHotplugEvent event) {
  int called = -1;
  std::thread([&] { called = router.dispatch(event); }).join();
  return called;
}

TEST(UsbHotplugReconnect, ParsesBindingsAndRejectsUnknownDrivers) {
  auto b = parse_hotplug_binding("0403:6001=biclops");
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(b->id, kFtdi);
  EXPECT_EQ(b->driver, "biclops");
  for (const char* bad : {"", "0403:6001", "0403:6001=", "0403=biclops", "zzzz:6001=biclops"}) {
    EXPECT_FALSE(parse_hotplug_binding(bad).ok()) << bad;
  }
  int reconnects = 0;
  const std::map<std::string, ReconnectHooks> drivers{{"biclops", {[&] { ++reconnects; }, {}}}};
  UsbHotplugRouter router;
  EXPECT_FALSE(route_hotplug_reconnects({{kFtdi, "biclops"}, {kCandle, "gps"}}, drivers, router).ok());
  EXPECT_TRUE(router.ids().empty());  // nothing subscribed after an error
  ASSERT_TRUE(route_hotplug_reconnects({{kFtdi, "biclops"}}, drivers, router).ok());
  EXPECT_EQ(router.dispatch({UsbEvent::kArrived, kCandle, 1, 2}), 0);
  EXPECT_EQ(router.dispatch({UsbEvent::kLeft, kFtdi, 1, 2}), 1);
  EXPECT_EQ(router.dispatch({UsbEvent::kArrived, kFtdi, 1, 3}), 1);
  EXPECT_EQ(reconnects, 2);  // "left" reconnects too (and marks down where the driver can)
}

TEST(UsbHotplugReconnect, ArrivalReopensTheBiclopsPort) {
  biclops::BiclopsSimRig rig(21);
  ASSERT_TRUE(rig.started);
  std::string why;
  ASSERT_TRUE(rig.start_driver(&why)) << why;
  UsbHotplugRouter router;
  ASSERT_TRUE(
      route_hotplug_reconnects({{kFtdi, "biclops"}}, {{"biclops", reconnect_hooks(rig.driver)}}, router));
  ASSERT_TRUE(rig.driver.position().ok());
  EXPECT_EQ(rig.driver.counters().reconnects, 0u);

  EXPECT_EQ(dispatch_from_another_thread(router, {UsbEvent::kArrived, kFtdi, 1, 7}), 1);
  auto p = rig.driver.position();  // the driver thread notices at its next request
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(rig.driver.counters().reconnects, 1u);
  EXPECT_NE(rig.driver.health(), Health::kDown);

  EXPECT_EQ(dispatch_from_another_thread(router, {UsbEvent::kLeft, kFtdi, 1, 7}), 1);
  EXPECT_EQ(rig.driver.health(), Health::kDown);  // marked down at once
  ASSERT_TRUE(rig.driver.position().ok());        // the pty is still there, so it reopens
  EXPECT_EQ(rig.driver.counters().reconnects, 2u);
}

TEST(UsbHotplugReconnect, ArrivalCutsTheBiclopsReconnectBackoffShort) {
  biclops::BiclopsSimRig rig(22);
  ASSERT_TRUE(rig.started);
  rig.options.link.reconnect_initial_s = 3;  // without the event the first reopening comes after 3 s
  rig.options.link.reconnect_max_s = 3;
  rig.options.link.reconnect_give_up_s = 10;
  std::string why;
  ASSERT_TRUE(rig.start_driver(&why)) << why;
  UsbHotplugRouter router;
  ASSERT_TRUE(
      route_hotplug_reconnects({{kFtdi, "biclops"}}, {{"biclops", reconnect_hooks(rig.driver)}}, router));

  rig.device->hang_up_for(0.3);  // the adapter is pulled out, and plugged back in 0.3 s later
  const int64_t t0 = monotonic_ns();
  while (rig.device->stats().hang_ups == 0 && monotonic_ns() - t0 < 2'000'000'000) sleep_for_s(0.002);
  ASSERT_EQ(rig.device->stats().hang_ups, 1u);
  std::thread monitor([&] {  // the monitor's thread: "arrived" once the device is back
    while (rig.device->stats().last_return_ns == 0 && monotonic_ns() - t0 < 5'000'000'000) sleep_for_s(0.005);
    router.dispatch({UsbEvent::kArrived, kFtdi, 1, 8});
  });
  auto p = rig.driver.position();  // loses the port, then waits out the backoff until the event
  const double took_s = static_cast<double>(monotonic_ns() - t0) * 1e-9;
  monitor.join();
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(rig.driver.counters().reconnects, 1u);
  EXPECT_LT(took_s, 2.0) << "the arrival should end the 3 s backoff";
  RecordProperty("position_after_replug_s", std::to_string(took_s));
}

TEST(UsbHotplugReconnect, ArrivalReopensTheCanBusWhileTheDriverRuns) {
  testing::TempSocketDir dir;
  sim::SimCanBusOptions options;
  options.socket_path = dir.socket();
  options.rate_hz = 500;
  auto bus = sim::SimCanBus::start(options, std::make_unique<testing::SequenceSource>(0));
  ASSERT_TRUE(bus) << bus.error().message;
  CanOdometryConfig config;
  config.interface = "unix:" + dir.socket();
  CanOdometryDriver driver;
  ReconnectBackoff slow;
  slow.initial_ns = slow.max_ns = 3'000'000'000;  // a reconnect on its own would take 3 s
  ASSERT_TRUE(driver.configure(
      config, [](const OdometryIncrement&) { return true; }, slow));
  ASSERT_TRUE(driver.start());
  UsbHotplugRouter router;
  ASSERT_TRUE(route_hotplug_reconnects({{kCandle, "can_odometry"}},
                                       {{"can_odometry", reconnect_hooks(driver)}}, router));

  std::atomic<bool> running{true};
  std::thread driver_thread([&] {
    while (running.load()) driver.spin_once(10);
  });
  auto wait_for = [](const std::function<bool()>& done, double seconds) {
    const int64_t deadline = monotonic_ns() + static_cast<int64_t>(seconds * 1e9);
    while (!done() && monotonic_ns() < deadline) sleep_for_s(0.005);
    return done();
  };
  EXPECT_TRUE(wait_for([&] { return driver.counters().frames >= 20; }, 5));
  EXPECT_EQ(router.dispatch({UsbEvent::kArrived, kCandle, 2, 3}), 1);  // from this (the "monitor") thread
  EXPECT_TRUE(wait_for([&] { return driver.counters().reconnects == 1; }, 1.0));
  const uint64_t frames_at_reconnect = driver.counters().frames;
  EXPECT_TRUE(wait_for([&] { return driver.counters().frames >= frames_at_reconnect + 20; }, 5));
  running.store(false);
  driver_thread.join();
  EXPECT_EQ((*bus)->connections(), 2u);
  EXPECT_EQ(driver.health(monotonic_ns()), Health::kOk);
  driver.stop();
}

}  // namespace
}  // namespace lineloc::drivers
