#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/session/session.hpp"

namespace lineloc {
namespace {
namespace fs = std::filesystem;

// Builds a complete, valid session in a temporary folder; each test then breaks one file.
class LoadSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "lineloc_session_XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    root_ = tmpl;
    dir_ = root_ / "run1";
    fs::create_directories(dir_ / "scans");
    fs::create_directories(dir_ / "frames");
    fs::create_directories(root_ / "maps");
    write(root_ / "maps" / "campus.yaml", "lineloc_map: 1\n");
    write(dir_ / "session.yaml",
          "lineloc_session: 1\n"
          "map: ../maps/campus.yaml\n"
          "initial_pose: {x: 10.5, y: -3, sigma_xy: 2.0, theta: 1.5707963267948966, sigma_theta: 0.3}\n");
    write(dir_ / "odometry.tum", "100 0 0 0 0 0 0 1\n101 1 0 0 0 0 0 1\n102 2 0 0 0 0 0 1\n");
    write(dir_ / "groundtruth.tum", "100 10 -3 0 0 0 0.7071067811865476 0.7071067811865476\n");
    write(dir_ / "scans" / "000.ply", "ply\n");  // contents are not read by load_session
    write(dir_ / "scans.txt", "# t [ply]\n100.5 scans/000.ply\n101.5   # built from frames\n");
    for (int v = 0; v < 2; ++v) write(dir_ / "frames" / ("1_" + std::to_string(v) + ".ppm"), "P6\n");
    write(dir_ / "frames.txt",
          "101.2 1 0 0 20 frames/1_0.ppm\n"
          "101.3 1 1 60.5 20 frames/1_1.ppm\n");
    write(dir_ / "camera.yaml", "%YAML:1.0\n");
  }
  void TearDown() override { fs::remove_all(root_); }

  static void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

  void expect_error(std::initializer_list<std::string> parts) {
    auto session = load_session(dir_);
    ASSERT_FALSE(session.ok()) << "loaded";
    for (const std::string& part : parts) {
      EXPECT_NE(session.error().message.find(part), std::string::npos)
          << "'" << part << "' missing from: " << session.error().message;
    }
  }
  void expect_yaml_error(const std::string& yaml, std::initializer_list<std::string> parts) {
    SCOPED_TRACE(yaml);
    write(dir_ / "session.yaml", yaml);
    expect_error(parts);
  }

  fs::path root_, dir_;
};

TEST_F(LoadSessionTest, LoadsEveryFile) {
  auto s = load_session(dir_);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_TRUE(s->dir.is_absolute());
  EXPECT_EQ(s->map_path, (root_ / "maps" / "campus.yaml").lexically_normal());
  ASSERT_TRUE(s->initial_pose.has_value());
  EXPECT_DOUBLE_EQ(s->initial_pose->x, 10.5);
  EXPECT_DOUBLE_EQ(s->initial_pose->y, -3);
  EXPECT_DOUBLE_EQ(s->initial_pose->sigma_xy, 2.0);
  EXPECT_DOUBLE_EQ(s->initial_pose->theta.value(), 1.5707963267948966);  // radians, as written
  EXPECT_DOUBLE_EQ(s->initial_pose->sigma_theta.value(), 0.3);
  ASSERT_EQ(s->odometry.size(), 3u);
  EXPECT_DOUBLE_EQ(s->odometry[2].pose.x, 2);
  ASSERT_EQ(s->scans.size(), 2u);
  EXPECT_DOUBLE_EQ(s->scans[0].t, 100.5);
  EXPECT_EQ(s->scans[0].ply.value(), dir_ / "scans" / "000.ply");
  EXPECT_FALSE(s->scans[1].ply.has_value());
  ASSERT_TRUE(s->groundtruth.has_value());
  EXPECT_EQ(s->groundtruth->size(), 1u);
  ASSERT_EQ(s->frames.size(), 2u);
  EXPECT_EQ(s->frames[1].scan, 1);
  EXPECT_EQ(s->frames[1].view, 1);
  EXPECT_DOUBLE_EQ(s->frames[1].pan_deg, 60.5);
  EXPECT_DOUBLE_EQ(s->frames[1].tilt_deg, 20);
  EXPECT_EQ(s->frames[1].image, dir_ / "frames" / "1_1.ppm");
  EXPECT_EQ(s->camera_yaml.value(), dir_ / "camera.yaml");
}

TEST_F(LoadSessionTest, OptionalPartsMayBeAbsent) {
  write(dir_ / "session.yaml", "lineloc_session: 1\nmap: ../maps/campus.yaml\n");
  write(dir_ / "scans.txt", "100.5 scans/000.ply\n");
  fs::remove(dir_ / "groundtruth.tum");
  fs::remove(dir_ / "frames.txt");
  fs::remove(dir_ / "camera.yaml");
  auto s = load_session(dir_);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_FALSE(s->initial_pose.has_value());
  EXPECT_FALSE(s->groundtruth.has_value());
  EXPECT_TRUE(s->frames.empty());
  EXPECT_FALSE(s->camera_yaml.has_value());
}

TEST_F(LoadSessionTest, PositionOnlyInitialPose) {
  write(dir_ / "session.yaml",
        "lineloc_session: 1\nmap: ../maps/campus.yaml\ninitial_pose:\n  x: 1\n  y: 2\n"
        "  sigma_xy: 5\n");
  auto s = load_session(dir_);
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_TRUE(s->initial_pose.has_value());
  EXPECT_FALSE(s->initial_pose->theta.has_value());
  EXPECT_FALSE(s->initial_pose->sigma_theta.has_value());
}

TEST_F(LoadSessionTest, SessionYamlErrors) {
  expect_yaml_error("lineloc_session: 1\nmap: [unclosed\n", {"session.yaml:", "malformed YAML"});
  expect_yaml_error("lineloc_session: 2\nmap: ../maps/campus.yaml\n",
                    {"session.yaml:1:", "unknown version 2"});
  expect_yaml_error("lineloc_session: one\nmap: ../maps/campus.yaml\n",
                    {"session.yaml:1:", "integer version"});
  expect_yaml_error("map: ../maps/campus.yaml\n", {"session.yaml", "lineloc_session: missing"});
  expect_yaml_error("lineloc_session: 1\n", {"session.yaml", "map: missing"});
  expect_yaml_error("lineloc_session: 1\nmap: {a: 1}\n", {"session.yaml:2:", "map: expected a path"});
  expect_yaml_error("lineloc_session: 1\nmap: nowhere.yaml\n",
                    {"session.yaml:2:", "nowhere.yaml does not exist"});
  expect_yaml_error("lineloc_session: 1\nmap: ../maps/campus.yaml\nodometry: x.tum\n",
                    {"session.yaml:3:", "odometry: unknown key"});
  expect_yaml_error("- 1\n- 2\n", {"session.yaml:1:", "expected a mapping"});
}

TEST_F(LoadSessionTest, InitialPoseErrors) {
  const std::string head = "lineloc_session: 1\nmap: ../maps/campus.yaml\n";
  expect_yaml_error(head + "initial_pose: {x: 1, y: 2, sigma_xy: 1, z: 0}\n",
                    {"session.yaml:3:", "initial_pose.z: unknown key"});
  expect_yaml_error(head + "initial_pose: {x: abc, y: 2, sigma_xy: 1}\n",
                    {"session.yaml:3:", "initial_pose.x: expected a number"});
  expect_yaml_error(head + "initial_pose:\n  x: 1\n  y: 2\n  sigma_xy: 1\n  theta: [1, 2]\n",
                    {"session.yaml:7:", "initial_pose.theta: expected a number"});
  expect_yaml_error(head + "initial_pose: {x: 1, y: 2, sigma_xy: .nan}\n",
                    {"session.yaml:3:", "initial_pose.sigma_xy: must be a finite number"});
  expect_yaml_error(head + "initial_pose: {x: 1, y: 2, sigma_xy: -1}\n",
                    {"session.yaml:3:", "initial_pose.sigma_xy: must not be negative"});
  expect_yaml_error(head + "initial_pose: {x: 1, y: 2}\n",
                    {"session.yaml:3:", "initial_pose.sigma_xy: missing"});
  expect_yaml_error(head + "initial_pose: {x: 1, y: 2, sigma_xy: 1, sigma_theta: 0.1}\n",
                    {"session.yaml:3:", "sigma_theta: given without theta"});
  expect_yaml_error(head + "initial_pose: [1, 2, 3]\n",
                    {"session.yaml:3:", "initial_pose: expected a mapping"});
  expect_yaml_error(head + "initial_pose: {x: 1, y: true, sigma_xy: 1}\n",
                    {"session.yaml:3:", "initial_pose.y: expected a number"});
}

TEST_F(LoadSessionTest, MissingRequiredFiles) {
  fs::remove(dir_ / "odometry.tum");
  expect_error({"odometry.tum", "missing"});
  write(dir_ / "odometry.tum", "0 0 0 0 0 0 0 1\n");
  fs::remove(dir_ / "scans.txt");
  expect_error({"scans.txt", "missing"});
  fs::remove(dir_ / "session.yaml");
  expect_error({"session.yaml", "missing"});
  fs::remove_all(dir_);
  expect_error({"run1", "no such directory"});
}

TEST_F(LoadSessionTest, TrajectoryErrorsNameTheirFile) {
  write(dir_ / "odometry.tum", "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 1\n");
  expect_error({"odometry.tum:2:", "expected 8 columns"});
  write(dir_ / "odometry.tum", "0 0 0 0 0 0 0 1\n");
  write(dir_ / "groundtruth.tum", "5 0 0 0 0 0 0 1\n4 0 0 0 0 0 0 1\n");
  expect_error({"groundtruth.tum:2:", "time goes backwards"});
}

TEST_F(LoadSessionTest, ScansTxtErrors) {
  const auto scans = [&](const std::string& text, std::initializer_list<std::string> parts) {
    SCOPED_TRACE(text);
    write(dir_ / "scans.txt", text);
    expect_error(parts);
  };
  scans("100 scans/000.ply extra\n", {"scans.txt:1:", "found 3 columns"});
  scans("# header\n1x scans/000.ply\n", {"scans.txt:2:", "'1x' is not a number"});
  scans("nan scans/000.ply\n", {"scans.txt:1:", "not a finite number"});
  scans("101 scans/000.ply\n100 scans/000.ply\n", {"scans.txt:2:", "time goes backwards"});
  scans("100 scans/001.ply\n", {"scans.txt:1:", "001.ply does not exist"});
  scans("100 scans/000.ply\n101\n102\n", {"scans.txt:3:", "scan 2 has no PLY path"});
}

TEST_F(LoadSessionTest, FramesTxtErrors) {
  const auto frames = [&](const std::string& text, std::initializer_list<std::string> parts) {
    SCOPED_TRACE(text);
    write(dir_ / "frames.txt", text);
    expect_error(parts);
  };
  frames("101.2 1 0 0 20\n", {"frames.txt:1:", "expected 6 columns", "found 5"});
  frames("101.2 1.5 0 0 20 frames/1_0.ppm\n", {"frames.txt:1:", "scan: '1.5' is not an integer"});
  frames("101.2 2 0 0 20 frames/1_0.ppm\n", {"frames.txt:1:", "scan 2 does not exist"});
  frames("101.2 1 6 0 20 frames/1_0.ppm\n", {"frames.txt:1:", "view 6 is outside 0..5"});
  frames("101.2 1 0 zero 20 frames/1_0.ppm\n", {"frames.txt:1:", "pan_deg: 'zero' is not a number"});
  frames("101.2 1 0 0 20 frames/1_9.ppm\n", {"frames.txt:1:", "1_9.ppm does not exist"});
  frames("101.3 1 0 0 20 frames/1_0.ppm\n101.2 1 1 0 20 frames/1_1.ppm\n",
         {"frames.txt:2:", "time goes backwards"});
  frames("101.2 0 0 0 20 frames/1_0.ppm\n",
         {"scans.txt:3:", "scan 1 has no PLY path and frames.txt has no frames"});
}

}  // namespace
}  // namespace lineloc
