// The simulated XB3 that sees the simulated world: each frame is rendered on demand (sim/render) from the
// robot's TRUE pose and the pan-tilt head's TRUE angles at the instant the frame is taken, both asked of
// injected callbacks (drivers/sim/sim_robot.hpp wires them to the route and the BiclopsSim; tests pass
// fixed ones), and written into the pool buffer exactly as the camera sends it in the configured layout
// (RGB8 only: the renderer draws all three sensors; the configured byte -> sensor map is honoured). The
// frame's timestamp is that instant (monotonic).
//
// Rate and deadline: a frame is taken no sooner than one period (1 / rate_hz) after the previous one, like
// a camera that exposes at its frame rate; when that instant lies beyond the deadline, next_frame sleeps to
// the deadline and times out. Rendering then takes ~0.5-1 s per 1280x960 frame on 2 cores and cannot be cut
// short: a render that started before the deadline is finished and delivered even when it ends after it
// (the picture is good and of the instant asked for; discarding it would only make the caller wait for
// another one), so next_frame may return up to one render time later than its timeout. Callers that wait
// for a view should give it a timeout of at least one render time (bench/sim_rig_bench.cpp measures it).
//
// Drop detection is off (gap_period_ns 0): frames come when asked for, not at a fixed rate.
// Allocation after start: only what the renderer itself allocates per frame (its per-sensor scene index of
// the walls and trees in view, sim/render/view_intersector.hpp); the frame bytes go straight into the pool
// buffer. Thread context: that of CameraSource (the camera thread); the callbacks run on it.
#pragma once

#include <atomic>

#include <cstdint>
#include <functional>
#include <memory>

#include "core/camera/camera_description.hpp"
#include "core/geometry/types.hpp"
#include "drivers/xb3/camera_source.hpp"
#include "sim/render/world_renderer.hpp"
#include "sim/world/world.hpp"

namespace lineloc::drivers::sim {

struct HeadAngles {
  double pan = 0;  // radians, true (relative to the home edges), positive pan turns left
  double tilt = 0;
};

struct RenderedCameraOptions {
  std::shared_ptr<const lineloc::sim::World> world;  // the truth; kept alive by the source
  CameraDescription camera;                          // must pass lineloc::sim::check_renderable
  lineloc::sim::RenderOptions render;
  uint64_t seed = 1;  // the world's look (textures) and every frame's sensor noise
  // The robot's true pose and the head's true angles at a monotonic instant (ns). Called on the camera
  // thread, once per frame; they must be safe to call from it.
  std::function<Pose2(int64_t)> true_pose;
  std::function<HeadAngles(int64_t)> true_head;
  // Frame k is lit like scan k / frames_per_light of `lineloc sim --frames` (one light per sweep of six
  // views); its sensor noise is its own.
  int frames_per_light = 6;
};

// Checks the options that do not depend on the configured layout: a world, both callbacks, a renderable
// camera, valid render options, frames_per_light >= 1.
Status check_rendered_camera_options(const RenderedCameraOptions& options);

class RenderedCameraSource : public CameraSource {
 public:
  explicit RenderedCameraSource(RenderedCameraOptions options);
  const char* kind() const override { return "sim-render"; }
  uint64_t frames_rendered() const { return frames_; }  // camera thread
  // Fault injection (any thread): the next `frames` frames are lost on the way, as when the bus drops
  // isochronous packets: next_frame returns kTimeout for each after one frame period; counted as drops.
  void drop_next(uint32_t frames) { drops_pending_.fetch_add(frames, std::memory_order_relaxed); }
  // The world and camera the frames show (camera thread, after configure).
  const lineloc::sim::WorldRenderer* renderer() const { return renderer_.get(); }

 protected:
  // Validates the options and that the layout is RGB8 of the camera's image size, then builds the
  // renderer (ray tables, surface styles: a fraction of a second at 1280x960).
  Status do_configure(const CameraConfig& config) override;
  Status do_start() override;
  void do_stop() override {}
  FrameStatus do_next_frame(int64_t deadline_ns, std::span<uint8_t> buffer, DeviceFrame& frame) override;
  int64_t gap_period_ns() const override { return 0; }

 private:
  RenderedCameraOptions options_;
  std::unique_ptr<lineloc::sim::WorldRenderer> renderer_;
  int64_t period_ns_ = 0;
  int64_t last_exposure_ns_ = 0;  // 0 = none yet
  uint64_t frames_ = 0;
  std::atomic<uint32_t> drops_pending_{0};
};

}  // namespace lineloc::drivers::sim
