// `lineloc sim`: writes a simulated session v1 (DESIGN.md §5) from a building map: a true world (the map's
// buildings extruded, trees), a route through its streets with wheel odometry, omnidirectional stereo
// scans with an imperfect building classifier, and a localizer map with errors. Ground truth goes beside
// it (groundtruth.tum, world.yaml, trees.txt, truth.yaml); the localizer reads only what a real run has.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numeric>
#include <optional>
#include <string>

#include "core/camera/camera_description.hpp"
#include "core/map/map_yaml.hpp"
#include "sim/session/session_output.hpp"
#include "sim/session/simulated_session.hpp"
#include "tools/commands.hpp"
#include "tools/default_paths.hpp"
#include "tools/exit_codes.hpp"
#include "tools/progress_bar.hpp"
#include "tools/text_format.hpp"

namespace lineloc::tools {
namespace {

struct SimArgs {
  std::string map;
  std::string out;
  bool force = false;
  std::string trees = "on";
  bool no_classifier = false;
  std::optional<int> kidnap;
  bool frames = false;
  std::string camera;
  bool labels = false;
  bool debug_images = false;
  sim::SimOptions options;
};

// The shipped simulated XB3 beside the default map: <data>/maps/campus.yaml -> <data>/cameras/xb3_sim.yaml.
std::string default_camera_path() {
  return (default_map_path().parent_path().parent_path() / "cameras" / "xb3_sim.yaml").string();
}

// --frames: reads and checks the camera description up front, so a bad one fails before any work.
int setup_frames(SimArgs& args) {
  sim::FrameOptions& f = args.options.frames;
  if (!args.frames) {
    if (args.labels || args.debug_images || !args.camera.empty()) {
      return fail("lineloc", kBadInput, "--camera, --labels and --debug-images need --frames");
    }
    return kOk;
  }
  const std::string path = args.camera.empty() ? default_camera_path() : args.camera;
  Result<CameraDescription> camera = read_camera_description(path);
  if (!camera) return fail("lineloc", kBadInput, camera.error().message);
  if (Status st = sim::check_renderable(*camera, path); !st)
    return fail("lineloc", kBadInput, st.error().message);
  f.enabled = true;
  f.camera = std::move(*camera);
  f.camera_source = path;
  f.labels = args.labels;
  f.debug_images = args.debug_images;
  return kOk;
}

int run_sim(SimArgs& args) {
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  sim::SimOptions& o = args.options;
  if (args.trees != "on" && args.trees != "off")
    return fail("lineloc", kBadInput, "--trees '" + args.trees + "': expected on or off");
  o.world.trees.enabled = args.trees == "on";
  o.write_classifier = !args.no_classifier;
  o.drive.kidnap_before_scan = args.kidnap;
  if (const int code = setup_frames(args); code != kOk) return code;
  if (Status st = sim::check_sim_options(o); !st) return fail("lineloc", kBadInput, st.error().message);
  std::error_code ec;
  if (std::filesystem::exists(args.out, ec) && (!std::filesystem::is_directory(args.out, ec) ||
                                                (!std::filesystem::is_empty(args.out, ec) && !args.force))) {
    return fail("lineloc", kBadInput,
                args.out + ": exists and is not an empty folder (use --force to replace it)");
  }

  MapLoadReport report;
  Result<LineMap> map = load_map(args.map, &report);
  if (!map) return fail("lineloc", kBadInput, map.error().message);
  if (report.anything_dropped())
    std::cerr << "lineloc: warning: " << args.map << ": " << describe_drops(report) << "\n";

  std::cerr << "lineloc sim: world, route and odometry (seed " << o.seed << ")...\n";
  Result<sim::SimulatedSession> session = sim::plan_session(*map, o);
  if (!session) return fail("lineloc", kBadInput, args.map + ": " + session.error().message);

  if (o.frames.enabled) {
    std::cerr << "lineloc sim: rendering " << o.scan.pans_deg.size() << " raw frames per scan ("
              << o.frames.camera->image_size.width << "x" << o.frames.camera->image_size.height
              << ", 3 sensors) from " << o.frames.camera_source << "\n";
  }
  ProgressBar bar(o.frames.enabled ? "lineloc sim: scans and frames" : "lineloc sim: scans");
  auto written =
      sim::write_simulated_session(*session, args.out, args.force, [&](std::size_t done, std::size_t total) {
        bar.update(static_cast<int>(done), static_cast<int>(total));
      });
  bar.finish();
  if (!written) return fail("lineloc", kRuntimeFailure, written.error().message);

  const std::vector<std::size_t>& pts = written->points_per_scan;
  const double mean =
      pts.empty() ? 0.0 : std::accumulate(pts.begin(), pts.end(), 0.0) / static_cast<double>(pts.size());
  const auto [lo, hi] = std::minmax_element(pts.begin(), pts.end());
  const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
  const sim::SimulatedSession& s = *session;
  std::size_t missing = 0;
  for (const sim::FeatureError& f : s.map_errors.polygons) missing += f.missing;
  std::cout << "wrote " << args.out << " in " << fixed(seconds, 1) << " s\n"
            << "  scans: " << pts.size() << ", points per scan: mean " << fixed(mean, 0) << " (min " << *lo
            << ", max " << *hi << ")" << (o.write_classifier ? "" : ", no building field") << "\n"
            << (o.frames.enabled ? "  frames: " + std::to_string(written->frames) + " raw RGB8 frames" +
                                       (o.frames.labels ? " with labels" : "") + "\n"
                                 : std::string())
            << "  route: " << fixed(s.run.route_length, 1) << " m driven, "
            << fixed(s.run.groundtruth.back().t - s.run.groundtruth.front().t, 1) << " s\n"
            << "  world: " << s.world.buildings.size() << " buildings, " << s.world.free_walls.size()
            << " free walls, " << s.world.trees.size() << " trees; map.yaml misses " << missing
            << " buildings\n"
            << "  start: "
            << (s.initial_pose ? "initial_pose sigma " + fixed(s.initial_pose->sigma_xy, 1) + " m"
                               : "global (no initial_pose)");
  if (s.run.kidnap) {
    const sim::Kidnap& k = *s.run.kidnap;
    std::cout << ", kidnapped before scan " << k.before_scan << " ("
              << fixed((k.to.translation() - k.from.translation()).norm(), 1) << " m)";
  }
  std::cout << "\n";
  return kOk;
}

}  // namespace

void register_sim_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<SimArgs>();
  sim::SimOptions& o = args->options;
  CLI::App* cmd = app.add_subcommand(
      "sim",
      "Simulate a session v1 from a building map: the map's buildings extruded into a true world with trees, "
      "a route through its streets with drifting wheel odometry, omnidirectional XB3 stereo scans (six "
      "views, "
      "tilt 20 deg) with noise and an imperfect building classifier, and a localizer map with shifted, "
      "rotated and missing buildings. Ground truth (groundtruth.tum, world.yaml, trees.txt, truth.yaml) is "
      "written beside it. The same seed gives byte-identical sessions.");
  cmd->add_option("--map", args->map, "map v1 YAML file the world is built from")->required();
  cmd->add_option("--out,-o", args->out, "session folder to create (must not exist or be empty)")->required();
  cmd->add_flag("--force", args->force, "replace a non-empty session folder");
  cmd->add_option("--seed", o.seed, "random seed: the same seed gives the same session")
      ->capture_default_str();
  cmd->add_option("--scans", o.drive.scans, "number of scans (stops) along the route")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--scan-spacing", o.drive.scan_spacing, "metres driven between two scans")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 1000.0));
  cmd->add_flag("--no-classifier", args->no_classifier, "write the PLYs without the building field");
  cmd->add_flag("--global", o.global, "no initial_pose in session.yaml (global localization)");
  cmd->add_option("--kidnap", args->kidnap,
                  "teleport the robot 40-60 m (random heading) before scan K (1..scans-1), without odometry");
  cmd->add_option("--initial-sigma", o.initial_sigma, "metres of noise on the initial position (per axis)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_option("--trees", args->trees, "trees along the streets: on or off")->capture_default_str();
  cmd->add_option("--tree-density", o.world.trees.density,
                  "scale of the tree planting probability (1 = default)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--tree-error", o.classifier.tree_error, "mean fraction of tree points called building")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--building-miss", o.classifier.building_miss_rate,
                  "fraction of building points the classifier calls not building")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--sigma-d", o.scan.stereo.sigma_d, "stereo disparity noise, pixels")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--rays", o.scan.rays, "rays cast per scan (all six views)")
      ->capture_default_str()
      ->check(CLI::Range(6, 10000000));
  cmd->add_option("--range", o.scan.stereo.max_depth, "stereo range limit (depth), metres")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 500.0));
  cmd->add_option("--map-drawing", o.map_errors.drawing_sigma,
                  "every building's drawing error in map.yaml: Gaussian shift sigma per axis, metres")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--map-drawing-rotation", o.map_errors.drawing_rotation_deg,
                  "every building's drawing error: rotation sigma, degrees")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 180.0));
  cmd->add_option("--map-bad", o.map_errors.badly_drawn_fraction,
                  "fraction of badly drawn buildings, whose error uses --map-shift and --map-rotation")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--map-shift", o.map_errors.max_shift,
                  "largest shift of a building in map.yaml (badly drawn ones: uniform over the disc), metres")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--map-rotation", o.map_errors.max_rotation_deg,
                  "largest rotation of a building (badly drawn ones: uniform), degrees")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 180.0));
  cmd->add_option("--map-missing", o.map_errors.missing_fraction,
                  "fraction of buildings missing from map.yaml")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag(
      "--frames", args->frames,
      "also render raw XB3 frames per scan (six pan stops, tilt 20 deg, from the true pose): frames/, "
      "frames.txt with the measured pan-tilt angles, camera.yaml");
  cmd->add_option("--camera", args->camera,
                  "camera description to render with (default: the shipped config/cameras/xb3_sim.yaml)");
  cmd->add_flag("--labels", args->labels, "with --frames: CamVid class labels of camera 1 in labels/*.png");
  cmd->add_flag("--debug-images", args->debug_images,
                "with --frames: the clean (noise-free, not mosaiced) BGR image of camera 1 in images/*.png");
  cmd->callback([args, &ctx] { ctx.exit_code = run_sim(*args); });
}

}  // namespace lineloc::tools
