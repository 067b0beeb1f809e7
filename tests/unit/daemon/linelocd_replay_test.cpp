// The daemon's threads in one process (the replay profile: replay, localization and pose threads over the
// real channels and seqlocks), so the TSan build exercises their hand-overs. A short simulated session is
// played as fast as possible; every scan must come out as a POSE and no odometry may be lost.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <atomic>
#include <filesystem>
#include <mutex>
#include <vector>

#include "core/map/map_yaml.hpp"
#include "daemon/linelocd.hpp"
#include "drivers/common/health.hpp"
#include "sim/session/session_output.hpp"
#include "sim/session/simulated_session.hpp"

namespace lineloc::daemon {
namespace {

namespace fs = std::filesystem;

fs::path write_session(const fs::path& dir, int scans) {
  auto map = load_map(fs::path(LINELOC_CONFIG_DIR) / "maps/campus.yaml");
  EXPECT_TRUE(map.ok());
  sim::SimOptions o;
  o.seed = 2;
  o.drive.scans = scans;
  auto session = sim::plan_session(*map, o);
  EXPECT_TRUE(session.ok()) << session.error().message;
  auto written = sim::write_simulated_session(*session, dir, true);
  EXPECT_TRUE(written.ok()) << written.error().message;
  return dir;
}

TEST(LinelocdReplay, EveryScanBecomesAPoseAndNoOdometryIsLost) {
  // OpenCV's thread pool is not TSan-instrumented: run its parallel loops inline so that a race report can
  // only come from the daemon's own threads.
  cv::setNumThreads(0);
  const fs::path work = fs::temp_directory_path() / "lineloc_linelocd_replay_test";
  fs::remove_all(work);
  fs::create_directories(work / "state");
  const int scans = 4;
  write_session(work / "session", scans);
  const std::string yaml = "lineloc_daemon: 1\nprofile: replay\nmap: " +
                           (fs::path(LINELOC_CONFIG_DIR) / "maps/campus.yaml").string() +
                           "\nreplay: {session: " + (work / "session").string() + ", speed: 0, loops: 2}\n" +
                           "localization: {initial_particles: 2000}\n";
  auto config = parse_daemon_config(yaml, work / "replay.yaml");
  ASSERT_TRUE(config.ok()) << config.error().message;
  auto daemon = Linelocd::create(*config);
  ASSERT_TRUE(daemon.ok()) << daemon.error().message;

  std::mutex mutex;
  std::vector<protocol::PoseMessage> poses;
  std::atomic<int> beats{0};
  Status started = (*daemon)->start(
      [&](const protocol::PoseMessage& m) {
        std::lock_guard<std::mutex> lock(mutex);
        poses.push_back(m);
        return true;
      },
      [&](ThreadId) { beats.fetch_add(1, std::memory_order_relaxed); });
  ASSERT_TRUE(started.ok()) << started.error().message;
  const int64_t deadline = drivers::monotonic_ns() + 300'000'000'000;
  while (!(*daemon)->finished() && drivers::monotonic_ns() < deadline) drivers::sleep_for_s(0.05);
  ASSERT_TRUE((*daemon)->finished()) << "the replay did not finish within 300 s";
  (*daemon)->stop();

  std::lock_guard<std::mutex> lock(mutex);
  int scan_poses = 0;
  uint64_t last_seq = 0;
  for (const auto& p : poses) {
    EXPECT_EQ(p.seq, last_seq + 1);  // one publisher, no gaps
    last_seq = p.seq;
    scan_poses += p.source == protocol::PoseSource::kScan ? 1 : 0;
  }
  EXPECT_EQ(scan_poses, 2 * scans);  // two loops
  EXPECT_EQ((*daemon)->counters().odometry_lost.load(), 0u);
  EXPECT_GT((*daemon)->counters().odometry_increments.load(), 0u);
  EXPECT_EQ((*daemon)->counters().scans.load(), static_cast<uint64_t>(2 * scans));
  EXPECT_GT(beats.load(), 0);
  auto latest = (*daemon)->latest_pose();
  ASSERT_TRUE(latest.has_value());
  EXPECT_EQ(latest->seq, last_seq);
  const auto status = (*daemon)->status();
  EXPECT_EQ(status.profile, "replay");
  EXPECT_EQ(status.scans, static_cast<uint64_t>(2 * scans));
  fs::remove_all(work);
}

TEST(LinelocdReplay, SetPoseOutsideTheMapIsRefused) {
  auto config =
      parse_daemon_config("lineloc_daemon: 1\nprofile: replay\nmap: maps/campus.yaml\nreplay: {session: " +
                              fs::temp_directory_path().string() + "}\n",
                          fs::path(LINELOC_CONFIG_DIR) / "x.yaml");
  ASSERT_TRUE(config.ok()) << config.error().message;
  auto daemon = Linelocd::create(*config);
  ASSERT_TRUE(daemon.ok());
  protocol::SetPoseRequest far;
  far.x = 1e6;
  far.y = 0;
  EXPECT_FALSE((*daemon)->set_pose(far).ok());
  protocol::SetPoseRequest near;
  near.x = 400;
  near.y = -40;
  EXPECT_TRUE((*daemon)->set_pose(near).ok());
}

}  // namespace
}  // namespace lineloc::daemon
