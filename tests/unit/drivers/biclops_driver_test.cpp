// The real Biclops driver (codec, termios serial port, link, homing, moves) against the pty simulator.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <iostream>
#include <thread>

#include "tests/unit/drivers/biclops_sim_rig.hpp"

namespace lineloc::drivers::biclops {
namespace {

constexpr double kTolDeg = 0.5;

// Sweeps and checks the head's true pose (the simulator's, not the driver's readback) at every stop.
void sweep_and_check(BiclopsSimRig& rig, const BiclopsDriver::StopCallback& also = {}) {
  int stops_seen = 0;
  auto swept = rig.driver.sweep([&](int i, const PanTilt& actual) {
    const sim::BiclopsSimStats s = rig.device->stats();
    EXPECT_NEAR(s.pan_true_deg, kSweepPansDeg[i], kTolDeg) << "stop " << i;
    EXPECT_NEAR(s.tilt_true_deg, 20, kTolDeg) << "stop " << i;
    EXPECT_NEAR(actual.pan_deg, kSweepPansDeg[i], kTolDeg);
    ++stops_seen;
    if (also) also(i, actual);
  });
  ASSERT_TRUE(swept) << swept.error().message;
  EXPECT_EQ(stops_seen, 6);
}

TEST(BiclopsDriver, HomesFromAnUnknownPoseThenSweeps) {
  BiclopsSimRig rig(7);
  ASSERT_TRUE(rig.started);
  const sim::BiclopsSimStats power_on = rig.device->stats();
  std::string why;
  ASSERT_TRUE(rig.start_driver(&why)) << why;
  EXPECT_EQ(rig.driver.lifecycle(), Lifecycle::kRunning);
  EXPECT_EQ(rig.driver.version(), 0x00020A01u);

  auto early = rig.driver.move_to({10, 0});
  ASSERT_FALSE(early);
  EXPECT_NE(early.error().message.find("not homed"), std::string::npos);

  auto homed = rig.driver.home();
  ASSERT_TRUE(homed) << homed.error().message;
  const sim::BiclopsSimStats at_home = rig.device->stats();
  EXPECT_NEAR(at_home.pan_true_deg, 0, 0.1);
  EXPECT_NEAR(at_home.tilt_true_deg, 0, 0.1);
  // The edge was found where the power-on pose says it must be, in the old encoder frame.
  EXPECT_NEAR(counts_to_deg(homed->home_counts[0]), -power_on.pan_true_deg, 0.1);
  EXPECT_NEAR(counts_to_deg(homed->home_counts[1]), -power_on.tilt_true_deg, 0.1);

  EXPECT_FALSE(rig.driver.move_to({0, 61}));  // soft limit
  sweep_and_check(rig);
  const auto c = rig.driver.counters().snapshot();
  // A clean line needs no retries; a machine loaded enough (sanitizers, parallel builds, a simulated robot
  // beside it) to stall a reply past its 0.1 s timeout costs a timeout and a retry, which then succeeds
  // (errors == retries: every error was a timeout that its retry cured). A few in a hundred exchanges is
  // load; more is a fault of the driver or the line (CI once saw 5 of ~100 on a doubly loaded machine).
  EXPECT_LE(c.retries, 2u + c.frames / 20);
  EXPECT_EQ(c.errors, c.retries);
  EXPECT_GT(c.frames, 50u);
  EXPECT_EQ(rig.driver.health(), Health::kOk);
  rig.driver.stop();
  EXPECT_EQ(rig.driver.lifecycle(), Lifecycle::kStopped);
}

void sweep_under_byte_faults(const char* what, sim::BiclopsSimFaults faults, uint64_t seed) {
  BiclopsSimRig rig(seed, faults);
  ASSERT_TRUE(rig.started);
  std::string why;
  ASSERT_TRUE(rig.start_driver(&why)) << why;
  auto homed = rig.driver.home();
  ASSERT_TRUE(homed) << homed.error().message;
  sweep_and_check(rig);
  const auto c = rig.driver.counters().snapshot();
  const sim::BiclopsSimStats s = rig.device->stats();
  std::cout << "[biclops] " << what << ": " << s.bytes_dropped << " bytes dropped, " << s.bytes_corrupted
            << " corrupted; driver: " << c.frames << " replies, " << c.retries << " retries, " << c.errors
            << " errors, " << c.drops << " replies lost\n";
  ::testing::Test::RecordProperty("retries", static_cast<int>(c.retries));
  EXPECT_GT(s.bytes_dropped + s.bytes_corrupted, 0u);
  EXPECT_GT(c.retries, 0u);
  EXPECT_GT(c.drops, 0u);
  EXPECT_LE(c.drops, c.errors);
}

TEST(BiclopsDriver, SweepCompletesWithOnePercentOfBytesCorrupted) {
  sim::BiclopsSimFaults f;
  f.corrupt_rate = 0.01;
  sweep_under_byte_faults("1% corrupted", f, 11);
}

TEST(BiclopsDriver, SweepCompletesWithOnePercentOfBytesDropped) {
  sim::BiclopsSimFaults f;
  f.drop_rate = 0.01;
  sweep_under_byte_faults("1% dropped", f, 12);
}

TEST(BiclopsDriver, ReconnectsAfterAHangUpMidSweepAndFinishes) {
  BiclopsSimRig rig(13);
  ASSERT_TRUE(rig.started);
  std::string why;
  ASSERT_TRUE(rig.start_driver(&why)) << why;
  ASSERT_TRUE(rig.driver.home());
  std::atomic<bool> watching{true}, saw_down{false};
  std::thread watcher([&] {
    while (watching.load()) {
      if (rig.driver.health() == Health::kDown) saw_down.store(true);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  const int64_t hung_up = monotonic_ns();
  sweep_and_check(rig, [&](int i, const PanTilt&) {
    if (i == 2) rig.device->hang_up_for(1.0);
  });
  watching.store(false);
  watcher.join();
  const sim::BiclopsSimStats s = rig.device->stats();
  const int64_t reconnected = rig.driver.last_reconnect_ns();
  EXPECT_TRUE(saw_down.load());
  EXPECT_EQ(s.hang_ups, 1u);
  EXPECT_EQ(rig.driver.counters().snapshot().reconnects, 1u);
  ASSERT_GT(s.last_return_ns, hung_up);
  ASSERT_GT(reconnected, 0);
  const double delay_s = static_cast<double>(reconnected - s.last_return_ns) * 1e-9;
  std::cout << "[biclops] reconnected " << delay_s << " s after the device came back\n";
  EXPECT_GE(delay_s, 0);
  EXPECT_LT(delay_s, 2.0);
}

TEST(BiclopsDriver, SilentDeviceUsesFourRetriesThenReportsDown) {
  BiclopsSimRig rig(14);
  ASSERT_TRUE(rig.started);
  std::string why;
  ASSERT_TRUE(rig.start_driver(&why)) << why;
  sim::BiclopsSimFaults mute;
  mute.answering = false;
  rig.device->set_faults(mute);
  const uint64_t retries_before = rig.driver.counters().snapshot().retries;
  auto lost = rig.driver.position();
  ASSERT_FALSE(lost);
  EXPECT_NE(lost.error().message.find("after 5 attempts"), std::string::npos) << lost.error().message;
  EXPECT_EQ(rig.driver.counters().snapshot().retries - retries_before, 4u);
  EXPECT_EQ(rig.driver.health(), Health::kDown);
  rig.device->set_faults({});
  auto back = rig.driver.position();
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(rig.driver.health(), Health::kDegraded);  // recent retries still count against it
}

TEST(BiclopsDriver, DelayedRepliesWithinTheTimeoutNeedNoRetry) {
  sim::BiclopsSimFaults slow;
  slow.reply_delay_s = 0.008;
  BiclopsSimRig rig(15, slow);
  ASSERT_TRUE(rig.started);
  std::string why;
  ASSERT_TRUE(rig.start_driver(&why)) << why;
  ASSERT_TRUE(rig.driver.position());
  EXPECT_EQ(rig.driver.counters().snapshot().retries, 0u);
}

}  // namespace
}  // namespace lineloc::drivers::biclops
