// The localization thread's live view over a real replay (the daemon's threads in one process): with a
// watcher asking, every scan hands over PARTICLES (at most the asked-for samples, weights summing to 1) and a
// GRID whose PNG decodes to the stated size; with nobody asking, nothing is handed over at all.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <mutex>
#include <numeric>
#include <vector>

#include "core/common/base64.hpp"
#include "core/map/map_yaml.hpp"
#include "daemon/linelocd.hpp"
#include "drivers/common/health.hpp"
#include "sim/session/session_output.hpp"
#include "sim/session/simulated_session.hpp"

namespace lineloc::daemon {
namespace {

namespace fs = std::filesystem;

// A sink with a fixed demand that keeps what it is handed (called on the localization thread).
class RecordingSink : public LiveViewSink {
 public:
  explicit RecordingSink(LiveDemand demand) : demand_(demand) {}
  LiveDemand live_demand() const override { return demand_; }
  bool publish_live(std::unique_ptr<LiveSnapshot> snapshot) override {
    std::lock_guard lock(mutex_);
    snapshots_.push_back(std::move(snapshot));
    return true;
  }
  std::vector<std::unique_ptr<LiveSnapshot>> take() {
    std::lock_guard lock(mutex_);
    return std::move(snapshots_);
  }

 private:
  LiveDemand demand_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<LiveSnapshot>> snapshots_;
};

// Plays a `scans`-scan simulated session once, as fast as it goes, with `sink` attached.
void replay_with(LiveViewSink& sink, const fs::path& work, int scans) {
  cv::setNumThreads(0);  // as in linelocd_replay_test: OpenCV's pool is not TSan-instrumented
  fs::remove_all(work);
  fs::create_directories(work);
  auto map = load_map(fs::path(LINELOC_CONFIG_DIR) / "maps/campus.yaml");
  ASSERT_TRUE(map.ok());
  sim::SimOptions o;
  o.seed = 4;
  o.drive.scans = scans;
  auto session = sim::plan_session(*map, o);
  ASSERT_TRUE(session.ok()) << session.error().message;
  ASSERT_TRUE(sim::write_simulated_session(*session, work / "session", true).ok());
  const std::string yaml = "lineloc_daemon: 1\nprofile: replay\nmap: " +
                           (fs::path(LINELOC_CONFIG_DIR) / "maps/campus.yaml").string() +
                           "\nreplay: {session: " + (work / "session").string() + ", speed: 0}\n" +
                           "localization: {initial_particles: 2000}\n";
  auto config = parse_daemon_config(yaml, work / "replay.yaml");
  ASSERT_TRUE(config.ok()) << config.error().message;
  auto daemon = Linelocd::create(*config);
  ASSERT_TRUE(daemon.ok()) << daemon.error().message;
  (*daemon)->set_live_sink(&sink);
  ASSERT_TRUE((*daemon)->start([](const protocol::PoseMessage&) { return true; }, nullptr).ok());
  const int64_t deadline = drivers::monotonic_ns() + 300'000'000'000;
  while (!(*daemon)->finished() && drivers::monotonic_ns() < deadline) drivers::sleep_for_s(0.05);
  ASSERT_TRUE((*daemon)->finished()) << "the replay did not finish within 300 s";
  (*daemon)->stop();
  fs::remove_all(work);
}

TEST(LinelocdLiveView, EveryScanHandsOverParticlesAndGridWhenAsked) {
  const int scans = 3;
  RecordingSink sink(LiveDemand{50, true});
  replay_with(sink, fs::temp_directory_path() / "lineloc_live_view_test_asked", scans);
  const auto snapshots = sink.take();
  ASSERT_EQ(snapshots.size(), static_cast<std::size_t>(scans));
  uint64_t scan = 0;
  for (const auto& s : snapshots) {
    ASSERT_TRUE(s->particles.has_value());
    const protocol::ParticlesMessage& p = *s->particles;
    EXPECT_EQ(p.scan, ++scan);
    EXPECT_GT(p.total, 0);
    EXPECT_LE(p.x.size(), 50u);
    ASSERT_FALSE(p.w.empty());
    EXPECT_NEAR(std::accumulate(p.w.begin(), p.w.end(), 0.0), 1.0, 1e-9);
    EXPECT_FALSE(s->particles_line.empty());
    ASSERT_TRUE(s->grid.has_value());
    const protocol::GridMessage& g = *s->grid;
    EXPECT_EQ(g.scan, scan);
    EXPECT_LE(g.width, 256);
    EXPECT_LE(g.height, 256);
    auto png = base64_decode(g.png_base64);
    ASSERT_TRUE(png.ok()) << png.error().message;
    const cv::Mat image = cv::imdecode(*png, cv::IMREAD_UNCHANGED);
    EXPECT_EQ(image.type(), CV_8U);
    EXPECT_EQ(image.cols, g.width);
    EXPECT_EQ(image.rows, g.height);
    EXPECT_GT(cv::countNonZero(image), 0) << "scan " << scan << ": an empty grid";
    EXPECT_FALSE(s->grid_line.empty());
  }
}

TEST(LinelocdLiveView, NothingIsHandedOverWhenNobodyAsked) {
  RecordingSink sink(LiveDemand{});
  replay_with(sink, fs::temp_directory_path() / "lineloc_live_view_test_none", 2);
  EXPECT_TRUE(sink.take().empty());
}

}  // namespace
}  // namespace lineloc::daemon
