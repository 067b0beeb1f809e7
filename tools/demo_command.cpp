// lineloc demo: the README's main job on the embedded default. Simulates a run of the robot on the campus
// map (trees, classifier errors, a map a little off the world, drifting odometry), localizes it from a rough
// start with unknown heading, prints the error against ground truth and writes the figures.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "core/eval/trajectory_eval.hpp"
#include "core/map/map_yaml.hpp"
#include "sim/session/session_output.hpp"
#include "sim/session/simulated_session.hpp"
#include "tools/commands.hpp"
#include "tools/default_paths.hpp"
#include "tools/exit_codes.hpp"
#include "tools/localizer_setup.hpp"
#include "tools/plot/trajectory_plot.hpp"
#include "tools/progress_bar.hpp"
#include "tools/render/run_figure.hpp"
#include "tools/replay_runner.hpp"

namespace lineloc::tools {

namespace {

struct DemoArgs {
  std::string map;
  std::string out = "lineloc-demo";
  uint64_t sim_seed = 1;
  int scans = 40;
  bool global = false;
  LocalizerFlags flags;
};

int run_demo(const DemoArgs& args) {
  const std::filesystem::path map_path =
      args.map.empty() ? default_map_path() : std::filesystem::path(args.map);
  auto world_map = load_map(map_path);
  if (!world_map.ok()) return fail("lineloc", kBadInput, world_map.error().message);
  sim::SimOptions so;
  so.seed = args.sim_seed;
  so.drive.scans = args.scans;
  so.global = args.global;
  if (Status s = sim::check_sim_options(so); !s.ok()) return fail("lineloc", kBadInput, s.error().message);
  std::printf("map: %s (%zu buildings)\n", map_path.c_str(), world_map->polygons.size());
  std::printf("simulating %d scans (seed %llu)...\n", args.scans,
              static_cast<unsigned long long>(args.sim_seed));
  std::fflush(stdout);
  auto planned = sim::plan_session(*world_map, so);
  if (!planned.ok()) return fail("lineloc", kRuntimeFailure, planned.error().message);
  const std::filesystem::path out(args.out);
  const std::filesystem::path session_dir = out / "session";
  std::filesystem::create_directories(out);
  ProgressBar sim_bar("simulate");
  auto written = sim::write_simulated_session(
      *planned, session_dir, /*force=*/true,
      [&](size_t done, size_t total) { sim_bar.update(static_cast<int>(done), static_cast<int>(total)); });
  sim_bar.finish();
  if (!written.ok()) return fail("lineloc", kRuntimeFailure, written.error().message);

  auto session = load_session(session_dir);
  if (!session.ok()) return fail("lineloc", kRuntimeFailure, session.error().message);
  auto map = load_map(session->map_path);
  if (!map.ok()) return fail("lineloc", kRuntimeFailure, map.error().message);
  auto options = localizer_options(args.flags);
  if (!options.ok()) return fail("lineloc", kBadInput, options.error().message);
  auto loc = Localizer::create(*map, *options, args.flags.seed, tools_executor());
  if (!loc.ok()) return fail("lineloc", kRuntimeFailure, loc.error().message);
  std::printf("localizing (%s start)...\n",
              session->initial_pose ? "rough (sigma 5 m, heading unknown)" : "global");
  std::fflush(stdout);
  ProgressBar bar("localize");
  const auto start = std::chrono::steady_clock::now();
  auto result = replay_session(*session, **loc, [&](const ScanStep& step) {
    bar.update(step.index + 1, step.count, step.report->estimate.converged ? "converged" : "");
  });
  bar.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!result.ok()) return fail("lineloc", kRuntimeFailure, result.error().message);
  if (Status s = write_tum(out / "estimate.tum", result->estimates); !s.ok())
    return fail("lineloc", kRuntimeFailure, s.error().message);
  auto ev = evaluate_trajectory(*session->groundtruth, result->estimates);
  if (!ev.ok()) return fail("lineloc", kRuntimeFailure, ev.error().message);

  std::printf("\n%zu scans localized in %.1f s (%.0f ms per scan)\n", session->scans.size(), seconds,
              1000.0 * seconds / std::max<size_t>(1, session->scans.size()));
  std::printf("error against ground truth:\n");
  std::printf("  converged (error < 1 m and < 5 deg from then on) at scan %d\n", ev->converged_at_strict);
  std::printf("  after convergence: ATE RMSE %.3f m, yaw RMSE %.2f deg, max %.2f m\n",
              ev->after_strict.ate_rmse_m, ev->after_strict.yaw_rmse_deg, ev->after_strict.max_m);
  std::printf("  all scans:         ATE RMSE %.3f m, yaw RMSE %.2f deg\n", ev->all.ate_rmse_m,
              ev->all.yaw_rmse_deg);
  char title[160];
  std::snprintf(title, sizeof(title), "lineloc demo: %zu scans, ATE RMSE after convergence %.2f m",
                session->scans.size(), ev->after_strict.ate_rmse_m);
  if (Status s =
          render_run_figure(out / "run.png", *map, *session->groundtruth, *ev, (*loc)->particles(), title);
      !s.ok()) {
    return fail("lineloc", kRuntimeFailure, s.error().message);
  }
  if (Status s =
          write_trajectory_plot(out / "trajectory.png", *session->groundtruth, *ev, TrajectoryEvalOptions{});
      !s.ok()) {
    return fail("lineloc", kRuntimeFailure, s.error().message);
  }
  std::printf("wrote %s/session (the simulated session), estimate.tum, run.png and trajectory.png\n",
              out.c_str());
  return 0;
}

}  // namespace

void register_demo_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "demo",
      "Simulate a run on the embedded campus map, localize it, print the error and write the figures");
  cmd->add_option("--map", args->map, "world map (default: the embedded campus map)");
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_option("--sim-seed", args->sim_seed, "seed of the simulated run")->capture_default_str();
  cmd->add_option("--scans", args->scans, "scans in the run")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_flag("--global", args->global, "no initial pose: global localization");
  args->flags.add_to(*cmd);
  cmd->callback([args, &ctx] { ctx.exit_code = run_demo(*args); });
}

}  // namespace lineloc::tools
