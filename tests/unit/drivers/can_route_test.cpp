// End to end over the simulated bus: wheel-tick frames for a simulated route, through the socket, the
// codec and the integrator, give back the simulator's own odometry within float tolerance; 4-byte counters
// at 10^8 ticks per metre wrap several times along the way.
#include <gtest/gtest.h>

#include "drivers/sim/route_tick_source.hpp"
#include "drivers/sim/sim_can_bus.hpp"
#include "tests/unit/drivers/can_test_support.hpp"

namespace lineloc::drivers {
namespace {

TEST(CanRoute, IntegratedPoseMatchesTheSimulatedRoute) {
  auto run = sim::drive_route(sim::block_town(), 6, 10.0, 0.5, 3);
  ASSERT_TRUE(run) << run.error().message;
  ASSERT_GT(run->route_length, 40.0);
  CanOdometryConfig config;
  config.ticks_per_metre_left = 1e8;  // fine enough that rounding is far below the tolerance
  config.ticks_per_metre_right = 1e8;
  config.layout.right.order = ByteOrder::kBig;
  config.layout.right.is_signed = false;
  config.track_width = run->odometry_errors.assumed_track_width;  // what the simulated robot believes

  testing::TempSocketDir dir;
  sim::SimCanBusOptions options;
  options.socket_path = dir.socket();
  options.rate_hz = 0;
  // Start near the top of the range: the first metres already wrap both counters.
  auto bus = sim::SimCanBus::start(
      options, std::make_unique<sim::RouteTickSource>(*run, config, 2147483000LL, 4294967000LL));
  ASSERT_TRUE(bus) << bus.error().message;
  config.interface = "unix:" + dir.socket();

  std::vector<Pose2> poses;  // after every frame
  CanOdometryDriver driver;
  ASSERT_TRUE(driver.configure(config, [&](const OdometryIncrement&) {
    poses.push_back(driver.pose());
    return true;
  }));
  ASSERT_TRUE(driver.start());
  const std::size_t steps = run->wheel_steps.size();
  ASSERT_TRUE(testing::spin_until(
      driver, [&] { return poses.size() == steps; }, 20.0))
      << poses.size();

  // odometry[i] is the simulator's pose after step 5 i.
  double worst_xy = 0, worst_theta = 0;
  for (std::size_t i = 1; i < run->odometry.size(); ++i) {
    const Pose2& want = run->odometry[i].pose;
    const Pose2& got = poses[5 * i - 1];
    worst_xy = std::max(worst_xy, std::hypot(got.x - want.x, got.y - want.y));
    worst_theta = std::max(worst_theta, std::abs(wrap_angle(got.theta - want.theta)));
  }
  EXPECT_LT(worst_xy, 1e-5);
  EXPECT_LT(worst_theta, 1e-6);
  EXPECT_EQ(driver.counters().errors, 0u);
}

}  // namespace
}  // namespace lineloc::drivers
