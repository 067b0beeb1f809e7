#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/map/map_yaml.hpp"
#include "core/session/session.hpp"
#include "sim/session/session_output.hpp"
#include "sim/session/simulated_session.hpp"
#include "sim/world/block_map.hpp"

namespace lineloc::sim {
namespace {
namespace fs = std::filesystem;

// A fresh folder under the test temp dir, removed at the end of the test.
class SessionTempDir {
 public:
  SessionTempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::path(::testing::TempDir()) /
            ("lineloc_sim_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~SessionTempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Relative path -> bytes of every file in a session folder.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).generic_string()] = slurp(e.path());
  }
  return out;
}

SimOptions small_sim_options(std::uint64_t seed) {
  SimOptions o;
  o.seed = seed;
  o.drive.scans = 6;
  o.scan.rays = 3000;
  return o;
}

fs::path simulate(const SimOptions& o, const fs::path& out) {
  auto session = plan_session(make_block_map({}), o);
  EXPECT_TRUE(session) << session.error().message;
  auto written = write_simulated_session(*session, out, false);
  EXPECT_TRUE(written) << written.error().message;
  return out;
}

TEST(SimSession, SameSeedGivesByteIdenticalSessions) {
  SessionTempDir tmp;
  const auto a = contents(simulate(small_sim_options(7), tmp.path() / "a"));
  const auto b = contents(simulate(small_sim_options(7), tmp.path() / "b"));
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) EXPECT_TRUE(b.at(name) == bytes) << name;
  for (const char* f : {"session.yaml", "map.yaml", "world.yaml", "trees.txt", "odometry.tum",
                        "groundtruth.tum", "scans.txt", "truth.yaml", "scans/0000.ply", "scans/0005.ply"}) {
    EXPECT_TRUE(a.count(f)) << f;
  }
  const auto c = contents(simulate(small_sim_options(8), tmp.path() / "c"));
  EXPECT_NE(a.at("odometry.tum"), c.at("odometry.tum"));
  EXPECT_NE(a.at("scans/0000.ply"), c.at("scans/0000.ply"));
}

TEST(SimSession, LoadsAsASessionWithANoisyInitialPose) {
  SessionTempDir tmp;
  const fs::path dir = simulate(small_sim_options(3), tmp.path() / "s");
  auto session = load_session(dir);
  ASSERT_TRUE(session) << session.error().message;
  ASSERT_EQ(session->scans.size(), 6u);
  ASSERT_TRUE(session->groundtruth);
  ASSERT_TRUE(session->initial_pose);
  EXPECT_FALSE(session->initial_pose->theta);
  EXPECT_EQ(session->initial_pose->sigma_xy, 5.0);
  const Pose2 start = session->groundtruth->front().pose;
  const double offset = std::hypot(session->initial_pose->x - start.x, session->initial_pose->y - start.y);
  EXPECT_GT(offset, 0.0);
  EXPECT_LT(offset, 5.0 * 5);
  EXPECT_EQ(session->map_path.filename(), "map.yaml");
  auto map = load_map(session->map_path);
  ASSERT_TRUE(map) << map.error().message;
  auto scan = read_ply(*session->scans[2].ply);
  ASSERT_TRUE(scan) << scan.error().message;
  EXPECT_GT(scan->points.size(), 1000u);
  // The scan's stamp lies inside the odometry and the robot stands still around it.
  auto a = interpolate_pose(session->odometry, session->scans[2].t - 2.0);
  auto b = interpolate_pose(session->odometry, session->scans[2].t + 2.0);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->x, b->x);
}

TEST(SimSession, NoClassifierChangesOnlyTheBuildingField) {
  SessionTempDir tmp;
  SimOptions off = small_sim_options(5);
  off.write_classifier = false;
  const auto a = contents(simulate(small_sim_options(5), tmp.path() / "a"));
  const auto b = contents(simulate(off, tmp.path() / "b"));
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) {
    if (name.starts_with("scans/")) continue;
    EXPECT_TRUE(b.at(name) == bytes) << name;
  }
  for (int i = 0; i < 6; ++i) {
    const std::string name = "scans/000" + std::to_string(i) + ".ply";
    auto with = read_ply(tmp.path() / "a" / name);
    auto without = read_ply(tmp.path() / "b" / name);
    ASSERT_TRUE(with && without);
    EXPECT_EQ(b.at(name).find("property float building"), std::string::npos);
    ASSERT_EQ(with->points.size(), without->points.size());
    for (std::size_t k = 0; k < with->points.size(); ++k) {
      ASSERT_EQ(with->points[k].x, without->points[k].x);
      ASSERT_EQ(with->points[k].y, without->points[k].y);
      ASSERT_EQ(with->points[k].z, without->points[k].z);
    }
  }
}

TEST(SimSession, GlobalDropsOnlyTheInitialPose) {
  SessionTempDir tmp;
  SimOptions global = small_sim_options(6);
  global.global = true;
  const auto a = contents(simulate(small_sim_options(6), tmp.path() / "a"));
  const auto b = contents(simulate(global, tmp.path() / "b"));
  for (const auto& [name, bytes] : a) {
    if (name == "session.yaml") continue;
    EXPECT_TRUE(b.at(name) == bytes) << name;
  }
  EXPECT_NE(a.at("session.yaml").find("initial_pose"), std::string::npos);
  EXPECT_EQ(b.at("session.yaml").find("initial_pose"), std::string::npos);
}

TEST(SimSession, KidnapLeavesEverythingBeforeItUnchanged) {
  SessionTempDir tmp;
  SimOptions kidnapped = small_sim_options(9);
  kidnapped.drive.kidnap_before_scan = 3;
  const auto a = contents(simulate(small_sim_options(9), tmp.path() / "a"));
  const auto b = contents(simulate(kidnapped, tmp.path() / "b"));
  for (int i = 0; i < 3; ++i) {
    const std::string name = "scans/000" + std::to_string(i) + ".ply";
    EXPECT_TRUE(a.at(name) == b.at(name)) << name;
  }
  EXPECT_NE(a.at("scans/0003.ply"), b.at("scans/0003.ply"));
  EXPECT_NE(b.at("truth.yaml").find("kidnap"), std::string::npos);
  auto ga = read_tum(tmp.path() / "a" / "groundtruth.tum");
  auto gb = read_tum(tmp.path() / "b" / "groundtruth.tum");
  auto sb = load_session(tmp.path() / "b");
  ASSERT_TRUE(ga && gb && sb);
  const double kidnap_after = sb->scans[2].t;  // the robot is carried away after scan 2's acquisition
  for (std::size_t i = 0; i < gb->size() && (*gb)[i].t <= kidnap_after; ++i) {
    ASSERT_EQ((*ga)[i].pose.x, (*gb)[i].pose.x);
  }
}

TEST(SimSession, RefusesANonEmptyFolderUnlessForced) {
  SessionTempDir tmp;
  const fs::path out = tmp.path() / "s";
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "x";
  auto session = plan_session(make_block_map({}), small_sim_options(1));
  ASSERT_TRUE(session);
  auto refused = write_simulated_session(*session, out, false);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("--force"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "keep.txt"));
  auto forced = write_simulated_session(*session, out.string() + "/", true);  // a trailing slash too
  ASSERT_TRUE(forced) << forced.error().message;
  EXPECT_FALSE(fs::exists(out / "keep.txt"));
  EXPECT_TRUE(fs::exists(out / "session.yaml"));
  // Nothing temporary left beside it.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(tmp.path())) entries += e.exists();
  EXPECT_EQ(entries, 1);
}

TEST(SimSession, CampusMapSimulates) {
  const fs::path campus = fs::path(LINELOC_CONFIG_DIR) / "maps" / "campus.yaml";
  if (!fs::exists(campus)) GTEST_SKIP() << campus << " not there yet (generated by lineloc map import)";
  auto map = load_map(campus);
  ASSERT_TRUE(map) << map.error().message;
  SimOptions o;
  o.seed = 2;
  o.drive.scans = 4;
  auto session = plan_session(*map, o);
  ASSERT_TRUE(session) << session.error().message;
  EXPECT_GT(session->world.trees.size(), 100u);
  // The robot keeps off the real campus walls too (irregular outlines, courtyards, narrow passages).
  const std::vector<WorldWall> walls = session->world.walls();
  for (std::size_t i = 0; i < session->run.groundtruth.size(); i += 5) {
    const Vec2 p = session->run.groundtruth[i].pose.translation();
    double least = 1e9;
    for (const WorldWall& w : walls) {
      const Vec2 e = w.segment.b - w.segment.a;
      const double t = std::clamp((p - w.segment.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
      least = std::min(least, (w.segment.a + t * e - p).norm());
    }
    ASSERT_GE(least, 0.5) << p.transpose();
  }
  const ScanRenderer renderer(*session);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_GT(renderer.render(i).size(), 4000u);
}

}  // namespace
}  // namespace lineloc::sim
