#include "daemon/config/daemon_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace lineloc::daemon {
namespace {

namespace fs = std::filesystem;

const fs::path kConfig = LINELOC_CONFIG_DIR;

std::string minimal_sim() {
  return "lineloc_daemon: 1\nprofile: sim\nmap: maps/campus.yaml\n"
         "camera: {source: sim-render, description: cameras/xb3_sim.yaml}\n"
         "pantilt: {port: sim}\n"
         "odometry: {can: {interface: sim}}\n"
         "sim: {scans: 3}\n";
}

Result<DaemonConfig> parse_config_text(const std::string& yaml) {
  return parse_daemon_config(yaml, kConfig / "test.yaml");
}

void expect_config_error(const std::string& yaml, const std::string& fragment) {
  auto c = parse_config_text(yaml);
  ASSERT_FALSE(c.ok()) << "accepted:\n" << yaml;
  EXPECT_NE(c.error().message.find(fragment), std::string::npos) << c.error().message;
}

TEST(DaemonConfig, ShippedProfilesLoad) {
  for (const char* name : {"hardware.yaml", "sim.yaml"}) {
    auto c = load_daemon_config(kConfig / name);
    ASSERT_TRUE(c.ok()) << name << ": " << c.error().message;
    EXPECT_TRUE(fs::exists(c->localization.map));
    EXPECT_TRUE(fs::exists(c->camera.description));
  }
  auto sim = load_daemon_config(kConfig / "sim.yaml");
  ASSERT_TRUE(sim.ok());
  ASSERT_TRUE(sim->sim.has_value());
  EXPECT_EQ(sim->camera.source, "sim-render");
  EXPECT_EQ(sim->sim->world, sim->localization.map);  // the world defaults to the map
  auto hw = load_daemon_config(kConfig / "hardware.yaml");
  ASSERT_TRUE(hw.ok());
  EXPECT_EQ(hw->realtime.odometry.priority, 40);
  EXPECT_TRUE(hw->realtime.mlockall);
  EXPECT_EQ(hw->server.mode, 0660u);
}

TEST(DaemonConfig, ReplayProfileNeedsAnExistingSession) {
  const fs::path dir = fs::temp_directory_path() / "lineloc_replay_cfg_test";
  fs::create_directories(dir / "session");
  const std::string yaml =
      "lineloc_daemon: 1\nprofile: replay\nmap: " + (kConfig / "maps/campus.yaml").string() +
      "\nreplay: {session: session, speed: 0, loops: 3}\n";
  auto c = parse_daemon_config(yaml, dir / "replay.yaml");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->replay->loops, 3);
  EXPECT_EQ(c->replay->speed, 0);
  EXPECT_EQ(c->replay->session, dir / "session");
  auto missing = parse_daemon_config(
      "lineloc_daemon: 1\nprofile: replay\nmap: maps/campus.yaml\nreplay: {session: nowhere}\n",
      kConfig / "r.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("replay.session: nowhere: no such file"), std::string::npos)
      << missing.error().message;
  fs::remove_all(dir);
}

TEST(DaemonConfig, OverridesReplaceSocketAndStateDir) {
  DaemonOverrides o;
  o.socket = "/tmp/x.sock";
  o.state_dir = "/tmp/state";
  auto c = parse_daemon_config(minimal_sim(), kConfig / "t.yaml", o);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->server.socket, "/tmp/x.sock");
  EXPECT_EQ(c->state.dir, "/tmp/state");
}

TEST(DaemonConfig, ErrorsNameTheKeyPathAndLine) {
  expect_config_error("", "the file is empty");
  expect_config_error("lineloc_daemon: 2\nprofile: sim\n",
                      "test.yaml:1: lineloc_daemon: version 2 is not supported");
  expect_config_error("profile: sim\n", "lineloc_daemon: required");
  expect_config_error("lineloc_daemon: 1\nprofile: robot\nmap: maps/campus.yaml\n",
                      "profile: 'robot' is not one of");
  expect_config_error(minimal_sim() + "colour: blue\n", "test.yaml:8: colour: unknown key");
  expect_config_error("lineloc_daemon: 1\nprofile: sim\nmap: maps/none.yaml\n",
                      "map: maps/none.yaml: no such file");
  expect_config_error("lineloc_daemon: [1\n", "not valid YAML");
  std::string bad_mode = minimal_sim() + "server: {mode: '0999'}\n";
  expect_config_error(bad_mode, "server.mode: '0999' is not an octal file mode");
  expect_config_error(minimal_sim() + "logging: {level: loud}\n", "logging.level: 'loud' is not one of");
  expect_config_error(minimal_sim() + "state: {period: -1}\n", "state.period: -1 is out of range");
  expect_config_error(minimal_sim() + "realtime: {threads: {camera: {priority: 120}}}\n",
                      "realtime.threads.camera.priority: 120 is out of range [0, 99]");
  expect_config_error(minimal_sim() + "realtime: {threads: {gpu: {priority: 1}}}\n",
                      "realtime.threads.gpu: unknown key");
  expect_config_error(minimal_sim() + "acquisition: {stopped_for: fast}\n",
                      "acquisition.stopped_for: 'fast' is not a number");
  expect_config_error(minimal_sim() + "initial_pose: {x: 1, y: 2}\n", "initial_pose.sigma_xy: required");
  expect_config_error(minimal_sim() + "initial_pose: {x: 1, y: .nan, sigma_xy: 1}\n",
                      "initial_pose.y: must be a finite number");
  expect_config_error(minimal_sim() + "localization: {colour: 1}\n", "localization.colour: unknown key");
  expect_config_error(minimal_sim() + "replay: {session: x}\n",
                      "replay: only the replay profile takes a replay section");
}

TEST(DaemonConfig, SimFaultsAreScheduledByKindAndTime) {
  std::string yaml = minimal_sim();
  yaml.replace(yaml.find("sim: {scans: 3}"), 15,
               "sim: {scans: 3, faults: [{at: 31, pantilt_hangup: 3}, {at: 60, can_silence: 2.5}, "
               "{at: 80, camera_drop: 2}]}");
  auto c = parse_config_text(yaml);
  ASSERT_TRUE(c.ok()) << c.error().message;
  ASSERT_EQ(c->sim->faults.size(), 3u);
  EXPECT_EQ(c->sim->faults[0].kind, SimFault::Kind::kPanTiltHangUp);
  EXPECT_EQ(c->sim->faults[1].kind, SimFault::Kind::kCanSilence);
  EXPECT_DOUBLE_EQ(c->sim->faults[1].value, 2.5);
  EXPECT_EQ(c->sim->faults[2].kind, SimFault::Kind::kCameraDrop);
  EXPECT_DOUBLE_EQ(c->sim->faults[2].at, 80);
  const std::string base = minimal_sim().substr(0, minimal_sim().find("sim: {scans"));
  expect_config_error(base + "sim: {faults: {at: 1}}\n", "sim.faults: expected a list");
  expect_config_error(base + "sim: {faults: [{pantilt_hangup: 1}]}\n", "sim.faults[0].at: required");
  expect_config_error(base + "sim: {faults: [{at: 1}]}\n", "give exactly one of");
  expect_config_error(base + "sim: {faults: [{at: 1, can_silence: 1, camera_drop: 2}]}\n",
                      "give exactly one of");
  expect_config_error(base + "sim: {faults: [{at: 1, camera_drop: 0}]}\n",
                      "sim.faults[0].camera_drop: 0 is out of range");
  expect_config_error(base + "sim: {faults: [{at: 1, laser: 1}]}\n", "sim.faults[0].laser: unknown key");
}

TEST(DaemonConfig, ProfileSectionsMustFitTheProfile) {
  std::string hw = minimal_sim();
  hw.replace(hw.find("profile: sim"), 12, "profile: hardware");
  expect_config_error(hw, "sim: only the sim profile takes a sim section");
  std::string no_sim = minimal_sim();
  no_sim = no_sim.substr(0, no_sim.find("sim: {scans"));
  expect_config_error(no_sim, "sim: required in the sim profile");
  std::string dc = minimal_sim();
  dc.replace(dc.find("source: sim-render"), 18, "source: dc1394");
  expect_config_error(dc, "the sim profile renders its camera");
  expect_config_error("lineloc_daemon: 1\nprofile: hardware\nmap: maps/campus.yaml\n", "camera: required");
}

}  // namespace
}  // namespace lineloc::daemon
