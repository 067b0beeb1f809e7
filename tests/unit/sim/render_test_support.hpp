// Shared fixtures of the renderer tests: the shipped simulated XB3 (optionally scaled down, so tests stay
// fast under sanitizers), a one-building world in front of the robot, and raw-frame decoding through the
// core camera code (deinterleave + OpenCV debayer), the path the stereo pipeline takes.
#pragma once

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <string>

#include "core/camera/camera_description.hpp"
#include "core/camera/deinterleave.hpp"
#include "sim/render/world_renderer.hpp"
#include "sim/world/world.hpp"

namespace lineloc::sim::render_test {

inline CameraDescription sim_camera(double scale = 1.0) {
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

// One building: a box with its front wall at x = front, 40 m wide (y in [-20, 20]), 6 m high (sky shows
// above it); the robot stands at the origin looking along +x. Optionally one tree between them, 5 m ahead
// on camera 1's axis.
inline World wall_world(double front, bool with_tree = false) {
  World w;
  w.buildings.push_back({{{front, -20}, {front + 20, -20}, {front + 20, 20}, {front, 20}}, 6.0, "box"});
  if (with_tree) {
    Tree t;
    t.position = Vec2(5.0, 0.12);
    t.trunk_radius = 0.15;
    t.trunk_height = 0.5;
    t.crown_radius = 1.0;
    t.crown_half_height = 1.0;
    t.crown_centre_z = 1.4;
    w.trees.push_back(t);
  }
  w.extent.extend(Vec2(-30, -30));
  w.extent.extend(Vec2(front + 40, 30));
  return w;
}

// The debayered BGR image of `sensor` in a raw RGB8 frame.
inline cv::Mat decode_sensor(const std::vector<std::uint8_t>& raw, const RawFrameLayout& layout,
                             Sensor sensor, BayerTile tile) {
  BayerPlanes planes;
  const Status s = deinterleave_frame(raw, layout, planes);
  EXPECT_TRUE(s) << s.error().message;
  const std::span<const std::uint8_t> plane = planes.of(sensor);
  EXPECT_EQ(plane.size(), static_cast<std::size_t>(layout.width) * layout.height);
  const cv::Mat mosaic(layout.height, layout.width, CV_8UC1, const_cast<std::uint8_t*>(plane.data()));
  cv::Mat bgr;
  cv::cvtColor(mosaic, bgr, opencv_bayer_to_bgr(tile));
  return bgr;
}

}  // namespace lineloc::sim::render_test
