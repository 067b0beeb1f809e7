#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/session/session.hpp"

namespace lineloc {
namespace {
namespace fs = std::filesystem;

// Writes a session with the writers, then loads it back.
class WriteSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "lineloc_wsession_XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    root_ = tmpl;
    dir_ = root_ / "sim_run";
    fs::create_directories(dir_ / "scans");
    fs::create_directories(root_ / "maps");
    std::ofstream(root_ / "maps" / "m.yaml") << "lineloc_map: 1\n";
    ASSERT_TRUE(write_tum(dir_ / "odometry.tum", {{0, {}}, {1, {1, 0, 0}}}).ok());
    for (const char* name : {"a.ply", "b.ply"}) {
      ASSERT_TRUE(write_ply(dir_ / "scans" / name, OmniScan{}, PlyEncoding::kAscii, true).ok());
    }
  }
  void TearDown() override { fs::remove_all(root_); }

  static std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  Session load() {
    auto s = load_session(dir_);
    EXPECT_TRUE(s.ok()) << s.error().message;
    return s.ok() ? *s : Session{};
  }

  fs::path root_, dir_;
};

TEST_F(WriteSessionTest, RoundTripWithFullInitialPose) {
  const InitialPose pose{12.25, -7.0 / 3, 3.5, 2.0943951023931953, 0.1};
  ASSERT_TRUE(write_session_yaml(dir_, "../maps/m.yaml", pose).ok());
  ASSERT_TRUE(
      write_scans_txt(dir_, {{0.25, dir_ / "scans" / "a.ply"}, {0.75, dir_ / "scans" / "b.ply"}}).ok());
  const Session s = load();
  EXPECT_EQ(s.map_path, (root_ / "maps" / "m.yaml").lexically_normal());
  ASSERT_TRUE(s.initial_pose.has_value());
  EXPECT_EQ(s.initial_pose->x, pose.x);
  EXPECT_EQ(s.initial_pose->y, pose.y);  // exact: shortest round-trip digits
  EXPECT_EQ(s.initial_pose->sigma_xy, pose.sigma_xy);
  EXPECT_EQ(s.initial_pose->theta, pose.theta);
  EXPECT_EQ(s.initial_pose->sigma_theta, pose.sigma_theta);
  ASSERT_EQ(s.scans.size(), 2u);
  EXPECT_EQ(s.scans[1].t, 0.75);
  EXPECT_EQ(s.scans[1].ply.value(), dir_ / "scans" / "b.ply");
  EXPECT_NE(read_text(dir_ / "session.yaml").find("radians"), std::string::npos);
}

TEST_F(WriteSessionTest, RoundTripWithoutThetaAndWithoutInitialPose) {
  ASSERT_TRUE(write_scans_txt(dir_, {{0.5, dir_ / "scans" / "a.ply"}}).ok());
  ASSERT_TRUE(
      write_session_yaml(dir_, "../maps/m.yaml", InitialPose{1, 2, 3, std::nullopt, std::nullopt}).ok());
  Session s = load();
  ASSERT_TRUE(s.initial_pose.has_value());
  EXPECT_FALSE(s.initial_pose->theta.has_value());
  EXPECT_FALSE(s.initial_pose->sigma_theta.has_value());

  ASSERT_TRUE(write_session_yaml(dir_, "../maps/m.yaml", std::nullopt).ok());
  s = load();
  EXPECT_FALSE(s.initial_pose.has_value());
}

TEST_F(WriteSessionTest, AbsolutePathsAreStoredRelative) {
  ASSERT_TRUE(write_session_yaml(dir_, root_ / "maps" / "m.yaml", std::nullopt).ok());
  ASSERT_TRUE(write_scans_txt(dir_, {{1, dir_ / "scans" / "a.ply"}, {2, std::nullopt}}).ok());
  EXPECT_NE(read_text(dir_ / "session.yaml").find("map: ../maps/m.yaml"), std::string::npos)
      << read_text(dir_ / "session.yaml");
  const std::string scans = read_text(dir_ / "scans.txt");
  EXPECT_NE(scans.find("1 scans/a.ply\n"), std::string::npos) << scans;
  EXPECT_NE(scans.find("\n2\n"), std::string::npos) << scans;
}

TEST_F(WriteSessionTest, WritersRefuseWhatCannotBeReadBack) {
  EXPECT_FALSE(write_scans_txt(dir_, {{2, std::nullopt}, {1, std::nullopt}}).ok());    // backwards
  EXPECT_FALSE(write_scans_txt(dir_, {{1, dir_ / "scans" / "with space.ply"}}).ok());  // unsplittable
  EXPECT_FALSE(write_session_yaml(dir_, "../maps/m.yaml", InitialPose{1, 2, 3, std::nullopt, 0.1}).ok());
  EXPECT_FALSE(write_session_yaml(root_ / "no_such_dir", "m.yaml", std::nullopt).ok());
}

}  // namespace
}  // namespace lineloc
