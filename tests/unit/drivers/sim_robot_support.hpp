// Shared by the rendered-camera and simulated-robot tests: the shipped simulated XB3 scaled down (the
// layout, not the detail, is under test, and sanitizer builds stay fast), a temporary folder for the
// devices, a small simulated robot, and OpenCV held to one thread while a test renders (its thread pool is
// not instrumented, so TSan could not see its synchronization).
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <opencv2/core/utility.hpp>
#include <string>

#include "core/camera/camera_description.hpp"
#include "drivers/sim/route_tick_source.hpp"
#include "drivers/sim/sim_robot_options.hpp"

namespace lineloc::drivers::sim::testing {

inline CameraDescription small_sim_camera(double scale) {
  auto camera = read_camera_description(std::string(LINELOC_CONFIG_DIR) + "/cameras/xb3_sim.yaml");
  EXPECT_TRUE(camera) << camera.error().message;
  CameraDescription c = *camera;
  c.image_size =
      cv::Size(static_cast<int>(c.image_size.width * scale), static_cast<int>(c.image_size.height * scale));
  for (cv::Matx33d* k : {&c.K1, &c.K2}) {
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 3; ++j) (*k)(i, j) *= scale;
    }
  }
  return c;
}

struct SerialOpenCv {
  int before = cv::getNumThreads();
  SerialOpenCv() { cv::setNumThreads(0); }
  ~SerialOpenCv() { cv::setNumThreads(before); }
};

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    char pattern[] = "/tmp/lineloc-simrig-test-XXXXXX";
    path = mkdtemp(pattern);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

// block_town, two stops 2.5 m apart with 0.4 s standing (a few seconds in all), no trees, a 160x120 camera.
inline SimRobotOptions small_robot(const TempDir& dir, uint64_t seed = 3) {
  SimRobotOptions o;
  o.map = block_town();
  o.seed = seed;
  o.trees = false;
  o.scans = 2;
  o.scan_spacing = 2.5;
  o.stand_time = 0.4;
  o.camera = small_sim_camera(0.125);
  o.biclops.path = (dir.path / "ptu").string();
  o.biclops.seed = seed;
  o.can_socket_path = (dir.path / "can.sock").string();
  return o;
}

}  // namespace lineloc::drivers::sim::testing
