// The real SocketCAN path on a virtual CAN interface: runs where the kernel has vcan (an existing vcan*
// interface, or one we may create), skips elsewhere (the CI kernel has no AF_CAN).
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/unit/drivers/can_test_support.hpp"

namespace lineloc::drivers {
namespace {

// An up vcan interface, or "" when there is none and none can be made.
std::string find_or_make_vcan() {
  const int probe = socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (probe < 0) return "";  // no AF_CAN in this kernel
  ::close(probe);
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/sys/class/net", ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("vcan", 0) == 0) return name;
  }
  if (std::system(
          "ip link add dev vcan_ll type vcan >/dev/null 2>&1 && ip link set up vcan_ll >/dev/null 2>&1") ==
      0) {
    return "vcan_ll";
  }
  return "";
}

TEST(CanVcan, FramesOverSocketCanWithKernelFilters) {
  const std::string iface = find_or_make_vcan();
  if (iface.empty()) GTEST_SKIP() << "no AF_CAN/vcan in this kernel (and cannot create one)";
  CanOdometryConfig config;
  config.interface = iface;
  uint64_t increments = 0, bad = 0;
  CanOdometryDriver driver;
  ASSERT_TRUE(driver.configure(config, [&](const OdometryIncrement& inc) {
    ++increments;
    if (inc.d_left_ticks != 1 || inc.d_right_ticks != 3) ++bad;
    return true;
  }));
  ASSERT_TRUE(driver.start()) << driver.last_error();
  CanChannel sender;
  ASSERT_TRUE(sender.open(iface, nullptr, 0));
  testing::SequenceSource source(1000, 5);  // foreign ids are filtered by the kernel
  can_frame f;
  while (source.next(f)) {
    ASSERT_EQ(sender.send(f, 100), SendStatus::kSent);
    driver.spin_once(0);
  }
  EXPECT_TRUE(testing::spin_until(
      driver, [&] { return increments == 999; }, 5.0))
      << increments;
  EXPECT_EQ(bad, 0u);
  EXPECT_EQ(driver.counters().frames, 1000u);
}

}  // namespace
}  // namespace lineloc::drivers
