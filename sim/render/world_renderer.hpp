// Renders raw Bumblebee XB3 Format7 frames (RGB8: one byte per sensor per pixel) of the simulated world
// from a robot pose and a pan-tilt position, exactly as the camera sends them: each sensor's image through
// its own ray table and pose on the rig, Bayer-mosaiced with the description's tile, with shot and read
// noise, interleaved by sensor_bytes. Optionally the CamVid class labels and the clean (noise-free, not
// mosaiced) BGR image of camera 1. Rows render in parallel (cv::parallel_for_); a frame is a pure function
// of (world, camera, options, seed, request).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <span>
#include <vector>

#include "core/camera/camera_description.hpp"
#include "core/common/result.hpp"
#include "core/geometry/types.hpp"
#include "sim/render/lighting.hpp"
#include "sim/render/ray_table.hpp"
#include "sim/render/rig_sensors.hpp"
#include "sim/render/scene_shader.hpp"
#include "sim/render/sensor_model.hpp"
#include "sim/world/world.hpp"

namespace lineloc::sim {

struct RenderOptions {
  double max_range = 400.0;  // metres; walls and trees farther away are not drawn (sky shows instead)
  double exposure = 0.8;     // DN = 255 * exposure * radiance
  SensorNoise noise;
};

Status check_render_options(const RenderOptions& options);

// Whether the renderer can draw with this description: valid, both extrinsics, RGB8 sensor_bytes (three
// entries) and even image sides. Errors start with `source` (e.g. the file name).
Status check_renderable(const CameraDescription& camera, const std::string& source);

struct ViewRequest {
  Pose2 pose;      // the robot's true pose in the world
  double pan = 0;  // radians, the head's true angles
  double tilt = 0;
  std::uint64_t scan = 0;  // selects the scan's light and, with view, the sensor noise
  int view = 0;
  bool labels = false;       // fill RenderedView::labels
  bool clean_image = false;  // fill RenderedView::clean
};

struct RenderedView {
  std::vector<std::uint8_t> raw;  // expected_frame_bytes of an RGB8 frame of the description's size
  cv::Mat labels;                 // CV_8UC1 CamVid classes of camera 1, when asked
  cv::Mat clean;                  // CV_8UC3 BGR of camera 1 before mosaic and noise, when asked
};

class WorldRenderer {
 public:
  // Needs a description that passes check_renderable (the view's pose comes from its extrinsics).
  static Result<std::unique_ptr<WorldRenderer>> create(const World& world, const CameraDescription& camera,
                                                       const RenderOptions& options, std::uint64_t seed,
                                                       const std::string& camera_source = "camera");

  RenderedView render(const ViewRequest& request) const;
  // The raw frame alone, written into `raw` (at least expected_frame_bytes(layout()); every byte of the
  // frame is written), for a caller that owns its buffers (drivers/sim/rendered_camera_source.hpp); the
  // request's labels and clean_image are ignored. Allocates only the per-sensor scene index.
  void render_raw(const ViewRequest& request, std::span<std::uint8_t> raw) const;

  // Camera 1's pose in the world for a request (the optical frame: z forward, x right, y down).
  Eigen::Isometry3d world_from_camera1(const ViewRequest& request) const;

  const CameraDescription& camera() const { return camera_; }
  RawFrameLayout layout() const;

 private:
  WorldRenderer(const World& world, const CameraDescription& camera, const RenderOptions& options,
                std::uint64_t seed);

  struct SensorTarget {
    int byte = 0;               // byte of the RGB8 pixel this sensor fills
    cv::Mat* labels = nullptr;  // camera 1 only
    cv::Mat* clean = nullptr;
  };
  void render_views(const ViewRequest& request, std::span<std::uint8_t> raw, cv::Mat* labels,
                    cv::Mat* clean) const;
  void render_sensor(const RigSensor& sensor, const Eigen::Isometry3d& world_from_sensor,
                     const Lighting& light, std::uint32_t noise_stream, const SensorTarget& target,
                     std::span<std::uint8_t> raw) const;

  CameraDescription camera_;
  RenderOptions options_;
  std::uint64_t seed_;
  SceneShader shader_;
  std::array<RigSensor, 3> rig_;
  std::array<RayTable, 2> tables_;  // camera 1's (also the third sensor's) and camera 2's
  std::array<std::vector<Eigen::Vector3f>, 2> border_rays_;
  std::array<int, 3> byte_of_rig_{};  // byte index of rig_[i] in the RGB8 pixel
};

}  // namespace lineloc::sim
