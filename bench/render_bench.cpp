// Rendering raw XB3 frames of the campus world (config/maps/campus.yaml, trees on) with the shipped
// simulated camera (config/cameras/xb3_sim.yaml, 1280x960): a whole six-view scan (3 sensors each, the
// target is <= 3 s wall on the 2-core machine), and the first-hit queries of one sensor image alone
// through the renderer's azimuth bins and through sim/world's grid ray caster, which is why the renderer
// has its own. Each from the first scan stop of a seeded route. Run with --benchmark_repetitions=3.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "core/camera/camera_description.hpp"
#include "core/map/map_yaml.hpp"
#include "sim/render/view_intersector.hpp"
#include "sim/render/world_renderer.hpp"
#include "sim/session/simulated_session.hpp"
#include "sim/world/ray_caster.hpp"

namespace {

using namespace lineloc;
using namespace lineloc::sim;

struct Scene {
  SimulatedSession session;
  CameraDescription camera;
  std::unique_ptr<WorldRenderer> renderer;
  std::string error;
};

const Scene& scene() {
  static const Scene s = [] {
    Scene out;
    auto map = load_map(std::string(LINELOC_CONFIG_DIR) + "/maps/campus.yaml");
    auto camera = read_camera_description(std::string(LINELOC_CONFIG_DIR) + "/cameras/xb3_sim.yaml");
    if (!map || !camera) {
      out.error = !map ? map.error().message : camera.error().message;
      return out;
    }
    SimOptions o;
    o.seed = 1;
    o.drive.scans = 1;
    auto session = plan_session(*map, o);
    if (!session) {
      out.error = session.error().message;
      return out;
    }
    out.session = std::move(*session);
    out.camera = *camera;
    auto renderer = WorldRenderer::create(out.session.world, out.camera, {}, 1);
    if (!renderer) {
      out.error = renderer.error().message;
      return out;
    }
    out.renderer = std::move(*renderer);
    return out;
  }();
  return s;
}

ViewRequest view(int v) {
  ViewRequest r;
  r.pose = scene().session.run.scans[0].true_pose;
  r.pan = deg2rad(60.0 * v);
  r.tilt = deg2rad(20.0);
  r.view = v;
  return r;
}

void BM_RenderSixViewScan(benchmark::State& state) {
  if (!scene().error.empty()) return state.SkipWithError(scene().error.c_str());
  for (auto _ : state) {
    for (int v = 0; v < 6; ++v) benchmark::DoNotOptimize(scene().renderer->render(view(v)).raw.data());
  }
  state.counters["views"] = 6;
}
BENCHMARK(BM_RenderSixViewScan)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderOneViewWithLabels(benchmark::State& state) {
  if (!scene().error.empty()) return state.SkipWithError(scene().error.c_str());
  ViewRequest r = view(0);
  r.labels = true;
  r.clean_image = true;
  for (auto _ : state) benchmark::DoNotOptimize(scene().renderer->render(r).raw.data());
}
BENCHMARK(BM_RenderOneViewWithLabels)->Unit(benchmark::kMillisecond)->UseRealTime();

// The pixel rays of camera 1, view 0, in the world frame (no distortion in the shipped camera).
std::vector<Eigen::Vector3f> world_rays(Eigen::Matrix3f& rotation, Eigen::Vector3d& origin) {
  const CameraDescription& c = scene().camera;
  const Eigen::Isometry3d pose = scene().renderer->world_from_camera1(view(0));
  rotation = pose.linear().cast<float>();
  origin = pose.translation();
  const cv::Matx33d inv = c.K1.inv();
  std::vector<Eigen::Vector3f> rays;
  for (int y = 0; y < c.image_size.height; ++y) {
    for (int x = 0; x < c.image_size.width; ++x) {
      const cv::Vec3d r = inv * cv::Vec3d(x, y, 1);
      rays.push_back(rotation * Eigen::Vector3f(static_cast<float>(r[0]), static_cast<float>(r[1]), 1.0f).normalized());
    }
  }
  return rays;
}

void BM_FirstHitsOneImageAzimuthBins(benchmark::State& state) {
  if (!scene().error.empty()) return state.SkipWithError(scene().error.c_str());
  Eigen::Matrix3f rotation;
  Eigen::Vector3d origin;
  const std::vector<Eigen::Vector3f> rays = world_rays(rotation, origin);
  const std::vector<WorldWall> walls = scene().session.world.walls();
  for (auto _ : state) {
    const ViewIntersector scene_bins(walls, scene().session.world.trees, origin, {-3.2, 6.4}, 400.0);
    double sum = 0;
    for (const Eigen::Vector3f& d : rays) sum += scene_bins.intersect(d).t;
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_FirstHitsOneImageAzimuthBins)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FirstHitsOneImageRayCaster(benchmark::State& state) {
  if (!scene().error.empty()) return state.SkipWithError(scene().error.c_str());
  Eigen::Matrix3f rotation;
  Eigen::Vector3d origin;
  const std::vector<Eigen::Vector3f> rays = world_rays(rotation, origin);
  const RayCaster caster(scene().session.world);
  for (auto _ : state) {
    double sum = 0;
    for (const Eigen::Vector3f& d : rays) sum += caster.cast(origin, d.cast<double>(), 400.0).range;
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_FirstHitsOneImageRayCaster)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
