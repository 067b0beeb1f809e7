// The simulated robot of linelocd's `sim` profile on the campus map (config/maps/campus.yaml, trees on)
// with the shipped simulated XB3 (config/cameras/xb3_sim.yaml, 1280x960): the time to render one view
// through the rendered camera, and one six-view sweep as the daemon takes it (the real BiclopsDriver with
// its default velocity, acceleration and settle time driving the simulated head on its pty through
// kSweepPansDeg at tilt 20 deg, a frame rendered at each stop), and the sweep's moves alone. This is what
// the route's stand time must cover. Run with --benchmark_repetitions=3.
#include <benchmark/benchmark.h>

#include <stdlib.h>

#include <filesystem>
#include <memory>
#include <string>

#include "drivers/biclops/biclops_driver.hpp"
#include "drivers/sim/sim_robot.hpp"

namespace {

using namespace lineloc;
using namespace lineloc::drivers;
namespace sim = lineloc::drivers::sim;

struct Rig {
  std::string dir;
  std::unique_ptr<sim::SimRobot> robot;
  std::unique_ptr<sim::RenderedCameraSource> camera;
  biclops::BiclopsDriver head;
  std::string error;

  Rig() {
    char pattern[] = "/tmp/lineloc-simrig-bench-XXXXXX";
    dir = mkdtemp(pattern);
    sim::SimRobotOptions o;
    o.map_file = std::string(LINELOC_CONFIG_DIR) + "/maps/campus.yaml";
    o.scans = 2;
    o.stand_time = 3600;  // the robot stands at its first stop throughout
    auto camera_description =
        read_camera_description(std::string(LINELOC_CONFIG_DIR) + "/cameras/xb3_sim.yaml");
    if (!camera_description) {
      error = camera_description.error().message;
      return;
    }
    o.camera = *camera_description;
    o.biclops.path = dir + "/ptu";
    o.can_socket_path = dir + "/can.sock";
    auto r = sim::SimRobot::start(o);
    if (!r) {
      error = r.error().message;
      return;
    }
    robot = std::move(*r);
    auto c = robot->make_camera();
    auto config = robot->camera_config();
    if (!c || !config) {
      error = !c ? c.error().message : config.error().message;
      return;
    }
    camera = std::move(*c);
    if (Status s = camera->configure(*config); !s) error = s.error().message;
    if (Status s = camera->start(); error.empty() && !s) error = s.error().message;
    biclops::BiclopsOptions head_options;  // the driver's defaults: 90 deg/s, 360 deg/s^2, settle 0.25 s
    head_options.link.port = robot->pty_path();
    Status s = head.configure(head_options);
    if (s) s = head.start();
    if (s) {
      auto homed = head.home();
      if (!homed) s = homed.error();
    }
    if (error.empty() && !s) error = s.error().message;
  }
  ~Rig() {
    head.stop();
    camera.reset();
    robot.reset();
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

Rig& rig() {
  static Rig r;
  return r;
}

bool render_one(benchmark::State& state) {
  FrameLease lease;
  const FrameStatus st = rig().camera->next_frame(std::chrono::seconds(30), lease);
  if (st != FrameStatus::kOk) {
    state.SkipWithError(to_string(st));
    return false;
  }
  benchmark::DoNotOptimize(lease.frame().bytes.data());
  return true;
}

void BM_RenderOneView(benchmark::State& state) {
  if (!rig().error.empty()) return state.SkipWithError(rig().error.c_str());
  for (auto _ : state) {
    if (!render_one(state)) break;
  }
}
BENCHMARK(BM_RenderOneView)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(6);

void sweep(benchmark::State& state, bool render) {
  if (!rig().error.empty()) return state.SkipWithError(rig().error.c_str());
  for (auto _ : state) {
    bool ok = true;
    auto result = rig().head.sweep([&](int, const biclops::PanTilt&) {
      if (render && ok) ok = render_one(state);
    });
    if (!result) {
      state.SkipWithError(result.error().message.c_str());
      break;
    }
    if (!ok) break;
  }
}

void BM_SweepMovesOnly(benchmark::State& state) { sweep(state, false); }
void BM_SweepWithSixRenders(benchmark::State& state) { sweep(state, true); }
BENCHMARK(BM_SweepMovesOnly)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_SweepWithSixRenders)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
