// The driver's health and counters against the simulated bus's faults: controller problems degrade it,
// bus-off takes it down and the restart brings it back, silence degrades it after the timeout, a hang-up
// is reconnected with backoff, and dropped frames cost no travel (the counters are cumulative).
#include <linux/can/error.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "drivers/sim/sim_can_bus.hpp"
#include "tests/unit/drivers/can_test_support.hpp"

namespace lineloc::drivers {
namespace {

using testing::spin_until;

class CanDriverHealth : public ::testing::Test {
 protected:
  void start_bus(double rate_hz, double drop_probability, uint64_t foreign_every = 0) {
    sim::SimCanBusOptions options;
    options.socket_path = dir_.socket();
    options.rate_hz = rate_hz;
    options.drop_probability = drop_probability;
    options.seed = 7;
    auto bus = sim::SimCanBus::start(options, std::make_unique<testing::SequenceSource>(0, foreign_every));
    ASSERT_TRUE(bus) << bus.error().message;
    bus_ = std::move(*bus);
    CanOdometryConfig config;
    config.interface = "unix:" + dir_.socket();
    config.timeout = 0.2;
    ASSERT_TRUE(driver_.configure(
        config,
        [this](const OdometryIncrement& inc) {
          left_ticks_ += inc.d_left_ticks;
          ++increments_;
          if (inc.d_left_ticks > 1) ++gaps_spanned_;
          if (inc.d_left_ticks < 1 || inc.d_right_ticks != 3 * inc.d_left_ticks) ++inconsistent_;
          return true;
        },
        ReconnectBackoff{20'000'000, 200'000'000}));
    ASSERT_TRUE(driver_.start());
  }
  Health health() const { return driver_.health(monotonic_ns()); }
  bool flowing() {  // frames arrive and the driver says ok
    const uint64_t seen = increments_;
    return spin_until(
        driver_, [&] { return increments_ > seen + 5 && health() == Health::kOk; }, 3.0);
  }

  testing::TempSocketDir dir_;
  std::unique_ptr<sim::SimCanBus> bus_;
  CanOdometryDriver driver_;
  int64_t left_ticks_ = 0;
  uint64_t increments_ = 0;
  uint64_t gaps_spanned_ = 0;
  uint64_t inconsistent_ = 0;
};

TEST_F(CanDriverHealth, ControllerProblemDegradesUntilItHolds) {
  start_bus(500, 0);
  ASSERT_TRUE(flowing());
  bus_->inject_error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_PASSIVE);
  ASSERT_TRUE(spin_until(
      driver_, [&] { return health() == Health::kDegraded; }, 2.0));
  EXPECT_EQ(driver_.bus_counters().controller_problems, 1u);
  bus_->inject_error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_ACTIVE);  // back to error-active
  EXPECT_TRUE(flowing());
  EXPECT_EQ(driver_.bus_counters().error_frames, 2u);
}

TEST_F(CanDriverHealth, BusOffIsDownAndTheRestartRecovers) {
  start_bus(500, 0);
  ASSERT_TRUE(flowing());
  bus_->bus_off(0.3);
  ASSERT_TRUE(spin_until(
      driver_, [&] { return health() == Health::kDown; }, 2.0));
  EXPECT_EQ(driver_.bus_counters().bus_off, 1u);
  ASSERT_TRUE(flowing());
  EXPECT_EQ(driver_.bus_counters().restarts, 1u);
  const auto j = nlohmann::json::parse(driver_.health_json(monotonic_ns()));
  EXPECT_EQ(j["bus_off"], 1);
  EXPECT_EQ(j["restarts"], 1);
  EXPECT_EQ(j["health"], "ok");
}

TEST_F(CanDriverHealth, SilenceDegradesAfterTheTimeout) {
  start_bus(500, 0);
  ASSERT_TRUE(flowing());
  bus_->silence(0.6);
  const int64_t silent_from = monotonic_ns();
  ASSERT_TRUE(spin_until(
      driver_, [&] { return health() == Health::kDegraded; }, 2.0));
  EXPECT_GE(monotonic_ns() - silent_from, 150'000'000);  // not before the 0.2 s timeout (minus a frame)
  EXPECT_GT(driver_.counters().snapshot().last_data_age_s(monotonic_ns()), 0.19);
  EXPECT_TRUE(flowing());
}

TEST_F(CanDriverHealth, HangUpIsReconnectedWithBackoff) {
  start_bus(500, 0);
  ASSERT_TRUE(flowing());
  bus_->hang_up();
  ASSERT_TRUE(spin_until(
      driver_, [&] { return health() == Health::kDown; }, 2.0));
  ASSERT_TRUE(flowing());
  EXPECT_EQ(driver_.counters().reconnects, 1u);
  EXPECT_EQ(bus_->connections(), 2u);
}

TEST_F(CanDriverHealth, DroppedFramesLoseNoTravel) {
  start_bus(0, 0.2, 10);  // 20% lost, and foreign ids in between
  ASSERT_TRUE(spin_until(
      driver_, [&] { return increments_ >= 5000; }, 10.0));
  EXPECT_GT(bus_->frames_dropped(), 500u);
  // Frame k carries (k, 3k): an increment after lost frames spans them with the right travel on both wheels.
  EXPECT_GT(gaps_spanned_, 100u);
  EXPECT_EQ(inconsistent_, 0u);
  EXPECT_GT(left_ticks_, static_cast<int64_t>(increments_));
  EXPECT_EQ(driver_.counters().errors, 0u);
  const auto j = nlohmann::json::parse(driver_.health_json(monotonic_ns()));
  EXPECT_GT(j["ignored_frames"].get<uint64_t>(), 0u);
}

TEST(CanDriverLifecycle, StatesAndMisuseAreErrorsNotCrashes) {
  CanOdometryDriver driver;
  EXPECT_EQ(driver.lifecycle(), Lifecycle::kUnconfigured);
  EXPECT_FALSE(driver.start());
  EXPECT_EQ(driver.spin_once(0), 0);
  CanOdometryConfig config;
  config.interface = "unix:/nonexistent/bus.sock";
  EXPECT_FALSE(driver.configure(config, nullptr));
  ASSERT_TRUE(driver.configure(config, [](const OdometryIncrement&) { return true; }));
  EXPECT_EQ(driver.lifecycle(), Lifecycle::kConfigured);
  const Status s = driver.start();
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("/nonexistent/bus.sock"), std::string::npos);
  EXPECT_EQ(driver.lifecycle(), Lifecycle::kConfigured);
  EXPECT_EQ(driver.health(monotonic_ns()), Health::kDown);
  config.track_width = 0;
  EXPECT_FALSE(driver.configure(config, [](const OdometryIncrement&) { return true; }));
}

}  // namespace
}  // namespace lineloc::drivers
