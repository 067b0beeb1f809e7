// The driver's read path over a unix SOCK_SEQPACKET socket served by the simulated bus: a million frames,
// none lost, repeated or reordered; and the raw channel over a socketpair.
#include <sys/socket.h>

#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <thread>

#include "drivers/sim/sim_can_bus.hpp"
#include "tests/unit/drivers/can_test_support.hpp"

namespace lineloc::drivers {
namespace {

using testing::SequenceSource;

TEST(CanUnixTransport, MillionFramesNoneLostOrReordered) {
  constexpr uint64_t kFrames = 1'000'000;
  testing::TempSocketDir dir;
  sim::SimCanBusOptions options;
  options.socket_path = dir.socket();
  options.rate_hz = 0;  // as fast as the driver reads: backpressure, no loss
  auto bus = sim::SimCanBus::start(options, std::make_unique<SequenceSource>(kFrames));
  ASSERT_TRUE(bus) << bus.error().message;

  CanOdometryConfig config;
  config.interface = "unix:" + dir.socket();
  uint64_t increments = 0, bad = 0;
  int64_t last_t = 0;
  uint64_t backwards_in_time = 0;
  CanOdometryDriver driver;
  ASSERT_TRUE(driver.configure(config, [&](const OdometryIncrement& inc) {
    ++increments;
    if (inc.d_left_ticks != 1 || inc.d_right_ticks != 3) ++bad;
    if (inc.t_ns < last_t) ++backwards_in_time;
    last_t = inc.t_ns;
    return true;
  }));
  ASSERT_TRUE(driver.start());
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(testing::spin_until(
      driver, [&] { return increments == kFrames - 1; }, 60.0))
      << increments << " increments";
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "[ measured ] " << kFrames << " frames over unix: in " << seconds << " s ("
            << kFrames / seconds / 1e3 << " kframes/s), lost/reordered " << bad << "\n";
  EXPECT_EQ(bad, 0u);
  EXPECT_EQ(backwards_in_time, 0u);
  EXPECT_EQ(driver.counters().frames, kFrames);
  EXPECT_EQ(driver.counters().drops, 0u);
  EXPECT_EQ(driver.counters().errors, 0u);
  EXPECT_EQ((*bus)->frames_sent(), kFrames);
  // Each increment turns by (3 - 1) ticks / 40000 per metre / 0.56 m track.
  EXPECT_NEAR(driver.pose().theta, wrap_angle((kFrames - 1) * 2.0 / 40000.0 / 0.56), 1e-6);
}

TEST(CanUnixTransport, ChannelOverSocketpairKeepsFramesAndStampsThem) {
  int fds[2];
  ASSERT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds), 0);
  CanChannel a, b;
  a.adopt(fds[0]);
  b.adopt(fds[1]);
  const int64_t before = monotonic_ns();
  for (int k = 0; k < 100; ++k) {
    ASSERT_EQ(a.send(encode_ticks(CanFrameLayout{}, k, -k), 100), SendStatus::kSent);
  }
  for (int k = 0; k < 100; ++k) {
    can_frame f;
    int64_t t = 0;
    ASSERT_EQ(b.receive(f, t, 100), ReceiveStatus::kFrame);
    TickCounts c;
    ASSERT_EQ(decode_ticks(CanFrameLayout{}, f, c), DecodeStatus::kOk);
    EXPECT_EQ(c.left, k);
    EXPECT_EQ(c.right, -k);
    // Kernel timestamps moved onto the monotonic clock: after we started sending, not in the future.
    EXPECT_GE(t, before - 1'000'000);
    EXPECT_LE(t, monotonic_ns() + 1'000'000);
  }
  can_frame f;
  int64_t t = 0;
  EXPECT_EQ(b.receive(f, t, 20), ReceiveStatus::kTimeout);  // poll() bounded, never blocks forever
  const char junk[3] = {1, 2, 3};
  ASSERT_EQ(::send(fds[0], junk, sizeof junk, 0), 3);
  EXPECT_EQ(b.receive(f, t, 100), ReceiveStatus::kBadDatagram);
  a.close();
  EXPECT_EQ(b.receive(f, t, 100), ReceiveStatus::kDown);  // end of file: the peer is gone
}

TEST(CanUnixTransport, OpeningExplainsFailures) {
  CanChannel c;
  const uint32_t id = 0x181;
  Status s = c.open("unix:/nonexistent/bus.sock", &id, 1);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("unix:/nonexistent/bus.sock"), std::string::npos);
  // SocketCAN: either the kernel has no AF_CAN, or there is no such interface; never a crash.
  s = c.open("nosuchcan7", &id, 1);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("nosuchcan7"), std::string::npos) << s.error().message;
  EXPECT_FALSE(c.open("a_name_longer_than_ifnamsiz", &id, 1));
}

}  // namespace
}  // namespace lineloc::drivers
