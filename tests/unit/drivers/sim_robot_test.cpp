// The simulated robot: one truth behind the CAN bus, the head and the rendered camera. What the real
// CanOdometryDriver integrates from the bus follows the truth at the frames' own times (within the
// simulated odometry's error budget), no frame arrives before its step; rendered frames are the world at
// the true pose and head angles of their instant; ground truth, stops and options errors; stop() from
// another thread.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/session/session.hpp"
#include "drivers/can_odometry/can_odometry_driver.hpp"
#include "drivers/sim/sim_robot.hpp"
#include "tests/unit/drivers/sim_robot_support.hpp"

namespace lineloc::drivers::sim {
namespace {

Pose2 relative(const Pose2& from, const Pose2& to) {
  const double c = std::cos(from.theta), s = std::sin(from.theta);
  const double dx = to.x - from.x, dy = to.y - from.y;
  return {c * dx + s * dy, -s * dx + c * dy, wrap_angle(to.theta - from.theta)};
}

TEST(SimRobot, OdometryFromTheBusFollowsTheTruthAtTheFramesTimes) {
  testing::TempDir dir;
  SimRobotOptions o = testing::small_robot(dir);
  o.stand_time = 1.0;  // room for a slow (sanitized) driver start before the robot moves off
  auto robot = SimRobot::start(o);
  ASSERT_TRUE(robot) << robot.error().message;
  SimRobot& r = **robot;

  struct Sample {
    int64_t t_ns;
    Pose2 odom;
  };
  std::vector<Sample> samples;
  samples.reserve(4096);
  CanOdometryDriver driver;
  ASSERT_TRUE(driver.configure(r.odometry_config(), [&](const OdometryIncrement& inc) {
    samples.push_back({inc.t_ns, driver.pose()});
    return true;
  }));
  ASSERT_TRUE(driver.start()) << driver.last_error();
  // The robot stands at its start for stand_time / 2 + stand_time / 2 first; the driver's first frame (its
  // odom origin) must come while it still stands there, or the comparison below would have no anchor.
  while (samples.empty()) driver.spin_once(10);
  ASSERT_LT(samples.front().t_ns, r.stops().front().leave_ns);
  const int64_t give_up = r.end_ns() + 5'000'000'000LL;
  while (!r.finished(monotonic_ns()) && monotonic_ns() < give_up) driver.spin_once(10);
  for (int i = 0; i < 20; ++i) driver.spin_once(5);  // the last frames
  ASSERT_TRUE(r.finished(monotonic_ns()));

  const Pose2 start = r.run().start;
  double travelled = 0, worst_excess = -1e9;
  Pose2 previous = start;
  for (const Sample& s : samples) {
    const Pose2 truth = r.true_pose_at(s.t_ns);
    travelled += std::hypot(truth.x - previous.x, truth.y - previous.y);
    previous = truth;
    // The simulator's odometry errs by up to ~1.5 % in scale, 0.4 % left/right and 1.5 % in track width:
    // a few centimetres over these metres. A frame stamped one second off would be a metre off. A frame is
    // stamped when it is received, and on a loaded machine (the CI's parallel tests) the bus thread that
    // sends it can be scheduled late: the frame then describes the truth of a moment shortly before its
    // stamp. So it is compared with the truth anywhere in the 150 ms before it: a 50 ms window failed three
    // fresh-clone CI runs that had other work beside them (BENCHMARKS.md, sessions 19-21), and a stamp a
    // second off still fails by far.
    double xy = 1e9, yaw = 1e9;
    for (int64_t late_ns = 0; late_ns <= 150'000'000; late_ns += 5'000'000) {
      const Pose2 want = relative(start, r.true_pose_at(s.t_ns - late_ns));
      xy = std::min(xy, std::hypot(s.odom.x - want.x, s.odom.y - want.y));
      yaw = std::min(yaw, std::abs(wrap_angle(s.odom.theta - want.theta)));
    }
    worst_excess = std::max(worst_excess, xy - (0.03 + 0.04 * travelled));
    EXPECT_LT(yaw, 0.02 + 0.05 * travelled);
  }
  EXPECT_GT(travelled, 2.0);
  EXPECT_LT(worst_excess, 0.0);
  EXPECT_EQ(driver.counters().errors, 0u);
  driver.stop();
}

TEST(SimRobot, NoFrameArrivesBeforeItsStepAndTheTruthFollowsTime) {
  testing::TempDir dir;
  auto robot = SimRobot::start(testing::small_robot(dir));
  ASSERT_TRUE(robot) << robot.error().message;
  SimRobot& r = **robot;
  const CanOdometryConfig config = r.odometry_config();
  // The counters after each step, as the source computes them (the run's measured wheel travel).
  std::vector<TickCounts> after_step{{0, 0}};
  double left = 0, right = 0;
  for (const auto& step : r.run().wheel_steps) {
    left += step.left;
    right += step.right;
    after_step.push_back({std::llround(left * config.ticks_per_metre_left),
                          std::llround(right * config.ticks_per_metre_right)});
  }
  CanChannel channel;
  ASSERT_TRUE(channel.open(config.interface, &config.layout.frame_id, 1));
  // Into the drive (after the first stand), where the counters change at every step.
  const int64_t until = r.stops().front().leave_ns + 1'000'000'000LL;
  int frames = 0, early = 0, moving = 0;
  while (monotonic_ns() < until) {
    can_frame frame;
    int64_t t_ns = 0;
    if (channel.receive(frame, t_ns, 20) != ReceiveStatus::kFrame) continue;
    TickCounts counts;
    ASSERT_EQ(decode_ticks(config.layout, frame, counts), DecodeStatus::kOk);
    // Which step does the frame describe? The latest step at or before its arrival with these counters;
    // a frame sent ahead of its time matches none of them.
    const int64_t arrived = r.timeline().step_at(t_ns);
    bool found = false;
    for (int64_t k = arrived; k >= 0 && k > arrived - 100 && !found; --k) {
      const TickCounts& c = after_step[static_cast<std::size_t>(k)];
      found = c.left == counts.left && c.right == counts.right;
    }
    early += !found;
    moving += counts.left != 0;
    ++frames;
  }
  EXPECT_GT(frames, 100);
  EXPECT_GT(moving, 20);
  EXPECT_EQ(early, 0);

  // While the bus is silent the wheels turn on: frames are lost, the truth keeps moving.
  const uint64_t dropped = r.can_bus().frames_dropped();
  const int64_t t0 = monotonic_ns();
  r.can_bus().silence(0.3);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_GT(r.can_bus().frames_dropped(), dropped);
  const Pose2 a = r.true_pose_at(t0), b = r.true_pose_at(t0 + 200'000'000);
  EXPECT_GT(std::hypot(b.x - a.x, b.y - a.y) + std::abs(wrap_angle(b.theta - a.theta)), 0.01);
}

// The camera's frame is the world rendered at the true pose and head angles of the frame's instant.
TEST(SimRobot, TheCameraRendersTheTruthOfItsInstant) {
  testing::SerialOpenCv serial;
  testing::TempDir dir;
  auto robot = SimRobot::start(testing::small_robot(dir));
  ASSERT_TRUE(robot) << robot.error().message;
  SimRobot& r = **robot;
  auto camera = r.make_camera();
  ASSERT_TRUE(camera) << camera.error().message;
  auto config = r.camera_config();
  ASSERT_TRUE(config) << config.error().message;
  ASSERT_TRUE((*camera)->configure(*config)) << (*camera)->last_error();
  ASSERT_TRUE((*camera)->start());
  FrameLease lease;
  ASSERT_EQ((*camera)->next_frame(std::chrono::seconds(30), lease), FrameStatus::kOk);

  // The head stands where it was powered on (nobody homed it): its true angles are fixed.
  const BiclopsSimStats head = r.biclops().stats();
  lineloc::sim::ViewRequest request;
  request.pose = r.true_pose_at(lease.frame().timestamp_ns);
  request.pan = deg2rad(head.pan_true_deg);
  request.tilt = deg2rad(head.tilt_true_deg);
  const lineloc::sim::RenderedView want = (*camera)->renderer()->render(request);
  ASSERT_EQ(want.raw.size(), lease.frame().bytes.size());
  EXPECT_TRUE(std::equal(want.raw.begin(), want.raw.end(), lease.frame().bytes.begin()));
  // A pose a metre off renders another picture (so the equality above means something).
  request.pose.x += 1.0;
  const lineloc::sim::RenderedView off = (*camera)->renderer()->render(request);
  EXPECT_FALSE(std::equal(off.raw.begin(), off.raw.end(), lease.frame().bytes.begin()));

  // The camera keeps what it renders alive: it works on after the robot is gone.
  robot->reset();
  lease.reset();
  EXPECT_EQ((*camera)->next_frame(std::chrono::seconds(30), lease), FrameStatus::kOk);
}

TEST(SimRobot, GroundTruthStopsAndMaps) {
  testing::TempDir dir;
  SimRobotOptions o = testing::small_robot(dir);
  auto robot = SimRobot::start(o);
  ASSERT_TRUE(robot) << robot.error().message;
  const SimRobot& r = **robot;
  ASSERT_EQ(r.stops().size(), 2u);
  for (const SimStop& s : r.stops()) {
    EXPECT_LT(s.arrive_ns, s.scan_ns);
    EXPECT_LT(s.scan_ns, s.leave_ns);
    for (const int64_t t : {s.arrive_ns, s.scan_ns, s.leave_ns}) {
      const Pose2 p = r.true_pose_at(t);
      EXPECT_NEAR(p.x, s.true_pose.x, 1e-9);
      EXPECT_NEAR(p.y, s.true_pose.y, 1e-9);
      EXPECT_NEAR(p.theta, s.true_pose.theta, 1e-9);
    }
  }
  EXPECT_EQ(r.stops().front().arrive_ns, r.epoch_ns());
  EXPECT_FALSE(r.finished(r.end_ns() - 1));
  EXPECT_TRUE(r.finished(r.end_ns()));
  EXPECT_GT(std::hypot(r.stops()[1].true_pose.x - r.stops()[0].true_pose.x,
                       r.stops()[1].true_pose.y - r.stops()[0].true_pose.y),
            1.5);

  const auto gt_path = dir.path / "groundtruth.tum";
  ASSERT_TRUE(r.write_ground_truth(gt_path));
  auto gt = read_tum(gt_path);
  ASSERT_TRUE(gt) << gt.error().message;
  ASSERT_EQ(gt->size(), static_cast<std::size_t>(r.timeline().steps() / 5 + 1));
  EXPECT_NEAR(gt->front().t, r.unix_seconds(r.epoch_ns()), 1e-6);
  EXPECT_NEAR(gt->front().t, static_cast<double>(std::time(nullptr)), 120.0);  // unix time, not monotonic
  const std::size_t mid = gt->size() / 2;
  const Pose2 truth = r.true_pose_at(r.epoch_ns() + static_cast<int64_t>(mid) * 5 * 10'000'000);
  EXPECT_NEAR((*gt)[mid].pose.x, truth.x, 1e-6);
  EXPECT_NEAR((*gt)[mid].pose.y, truth.y, 1e-6);

  // The rough start: near the true one, orientation unknown.
  EXPECT_LT(std::hypot(r.initial_pose().x - r.run().start.x, r.initial_pose().y - r.run().start.y), 25.0);
  EXPECT_FALSE(r.initial_pose().theta.has_value());
  // Map errors on: the localizer's map is not the world's; off: it is the source map.
  EXPECT_NE(r.localizer_map().polygons.front().points, o.map->polygons.front().points);
  robot->reset();
  o.map_errors = false;
  auto exact = SimRobot::start(o);
  ASSERT_TRUE(exact) << exact.error().message;
  EXPECT_EQ((*exact)->localizer_map().polygons.front().points, o.map->polygons.front().points);
}

std::string start_error(const SimRobotOptions& o) {
  auto r = SimRobot::start(o);
  return r ? std::string("started") : r.error().message;
}

TEST(SimRobot, BadOptionsAreClearErrors) {
  testing::TempDir dir;
  SimRobotOptions o = testing::small_robot(dir);
  o.map_file = "/no/such/map.yaml";
  EXPECT_NE(start_error(o).find("exactly one of map_file and map (both are set)"), std::string::npos);
  o.map.reset();
  EXPECT_NE(start_error(o).find("/no/such/map.yaml"), std::string::npos) << start_error(o);
  o.map_file.reset();
  EXPECT_NE(start_error(o).find("neither is set"), std::string::npos);

  o = testing::small_robot(dir);
  o.scans = 0;
  EXPECT_NE(start_error(o).find("scans: must be >= 1"), std::string::npos);
  o = testing::small_robot(dir);
  o.biclops.path = "/no/such/folder/ptu";
  EXPECT_NE(start_error(o).find("folder /no/such/folder does not exist"), std::string::npos)
      << start_error(o);
  o = testing::small_robot(dir);
  o.can_socket_path = o.biclops.path;
  EXPECT_NE(start_error(o).find("the same path"), std::string::npos);
  o = testing::small_robot(dir);
  o.odometry.ticks_per_metre_left = 0;
  EXPECT_NE(start_error(o).find("odometry.ticks_per_metre.left"), std::string::npos);
  o = testing::small_robot(dir);
  o.camera->T_head_camera.reset();
  EXPECT_NE(start_error(o).find("T_head_camera"), std::string::npos);
  o = testing::small_robot(dir);
  o.camera.reset();
  auto robot = SimRobot::start(o);
  ASSERT_TRUE(robot) << robot.error().message;
  auto camera = (*robot)->make_camera();
  ASSERT_FALSE(camera);
  EXPECT_NE(camera.error().message.find("camera description"), std::string::npos);
  // Nothing was left behind by the failed starts, and the one that started cleans up after itself.
  robot->reset();
  EXPECT_TRUE(std::filesystem::is_empty(dir.path));
}

TEST(SimRobot, StopFromAnotherThreadIsClean) {
  testing::TempDir dir;
  auto robot = SimRobot::start(testing::small_robot(dir));
  ASSERT_TRUE(robot) << robot.error().message;
  SimRobot& r = **robot;
  CanOdometryDriver driver;
  std::atomic<uint64_t> increments{0};
  ASSERT_TRUE(driver.configure(r.odometry_config(), [&](const OdometryIncrement&) {
    increments.fetch_add(1);
    return true;
  }));
  ASSERT_TRUE(driver.start());
  std::atomic<bool> stopped{false};
  std::thread stopper([&] {
    while (increments.load() < 10) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    r.stop();
    stopped.store(true);
  });
  while (!stopped.load()) driver.spin_once(10);
  stopper.join();
  for (int i = 0; i < 5; ++i) driver.spin_once(10);  // the bus is gone: the driver notices, no crash
  EXPECT_NE(driver.health(monotonic_ns()), Health::kOk);
  EXPECT_FALSE(r.biclops().stats().connected);
  r.stop();  // idempotent
  driver.stop();
  robot->reset();
}

}  // namespace
}  // namespace lineloc::drivers::sim
