// lineloc replay SESSION --out EST.tum: localize a recorded or simulated session offline.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "core/eval/trajectory_eval.hpp"
#include "core/map/map_yaml.hpp"
#include "core/session/session.hpp"
#include "tools/commands.hpp"
#include "tools/frame_scan_source.hpp"
#include "tools/localizer_setup.hpp"
#include "tools/progress_bar.hpp"
#include "tools/render/scan_figure.hpp"
#include "tools/replay_runner.hpp"

namespace lineloc::tools {

namespace {

struct ReplayArgs {
  std::string session;
  std::string out;
  std::string render_dir;
  std::string scans_dir;
  bool verbose = false;
  ImagePathFlags image;
  LocalizerFlags flags;
};

int run_replay(const ReplayArgs& args) {
  auto session = load_session(args.session);
  if (!session.ok()) {
    std::cerr << "lineloc: " << session.error().message << "\n";
    return 2;
  }
  MapLoadReport drops;
  auto map = load_map(session->map_path, &drops);
  if (!map.ok()) {
    std::cerr << "lineloc: " << map.error().message << "\n";
    return 2;
  }
  if (drops.anything_dropped())
    std::cerr << "lineloc: warning: " << session->map_path.string() << ": " << describe_drops(drops) << "\n";
  auto options = localizer_options(args.flags);
  if (!options.ok()) {
    std::cerr << "lineloc: " << options.error().message << "\n";
    return 2;
  }
  auto localizer = Localizer::create(*map, *options, args.flags.seed, tools_executor());
  if (!localizer.ok()) {
    std::cerr << "lineloc: " << localizer.error().message << "\n";
    return 2;
  }
  std::unique_ptr<FrameScanSource> source;
  ImagePathStats image_stats;
  auto loader = make_scan_loader(args.image, args.flags.no_classifier, *session, source, image_stats);
  if (!loader.ok()) {
    std::cerr << "lineloc: " << loader.error().message << "\n";
    return 2;
  }
  if (!args.render_dir.empty()) std::filesystem::create_directories(args.render_dir);
  if (!args.scans_dir.empty()) std::filesystem::create_directories(args.scans_dir);
  ProgressBar bar("replay");
  std::string render_error, scans_error;
  const auto start = std::chrono::steady_clock::now();
  auto result = replay_session(
      *session, **localizer,
      [&](const ScanStep& step) {
        bar.update(step.index + 1, step.count,
                   std::to_string(step.report->estimate.particles) + " particles" +
                       (step.report->estimate.converged ? ", converged" : ""));
        if (args.verbose) {
          const CorrectionReport& r = *step.report;
          std::string err;
          if (session->groundtruth && r.estimate.particles > 0) {
            if (auto gt = interpolate_pose(*session->groundtruth, step.t); gt.ok()) {
              char b[64];
              std::snprintf(b, sizeof(b), " error %.2f m %.1f deg",
                            (r.estimate.pose.translation() - gt->translation()).norm(),
                            rad2deg(std::abs(wrap_angle(r.estimate.pose.theta - gt->theta))));
              err = b;
              const auto at_truth = [&](const Pose2& p) {
                return (p.translation() - gt->translation()).norm() < 2.0 &&
                       std::abs(wrap_angle(p.theta - gt->theta)) < deg2rad(10.0);
              };
              // Where the true place stands among the pending challengers: the first within 2 m / 10 deg.
              const ParticleSet& ch = step.localizer->challengers();
              for (size_t i = 0; i < ch.poses.size(); ++i) {
                if (at_truth(ch.poses[i])) {
                  std::snprintf(b, sizeof(b), " truth challenger %zu of %zu", i + 1, ch.poses.size());
                  err += b;
                  break;
                }
              }
              // How much of the posterior sits at the true place (2 m / 10 deg): zero means the filter
              // has no particle there and only recovery can bring it back.
              const ParticleSet& ps = step.localizer->particles();
              std::vector<double> w;
              normalized_weights(ps.log_weights, w);
              double near = 0, best_near = 0;
              int count = 0;
              for (size_t i = 0; i < ps.poses.size(); ++i) {
                if (!at_truth(ps.poses[i])) continue;
                near += w[i];
                best_near = std::max(best_near, w[i]);
                ++count;
              }
              const double best = w.empty() ? 0.0 : *std::max_element(w.begin(), w.end());
              std::snprintf(b, sizeof(b), " at truth %d (share %.2g, best %.1f nats behind)", count, near,
                            count > 0 ? std::log(best / best_near) : 0.0);
              err += b;
            }
          }
          std::fprintf(
              stderr,
              "scan %d: samples %d stages %d searched %d injected %d fit %.3f share %.2f wall %.0f gain %.2f "
              "cov %.3f/%.3f particles %d drift %.2f deg/m turn %+.1f%% scale %+.2f%% moved %d "
              "modes %zu %s%s\n",
              step.index, r.samples, r.stages, r.searched, r.injected, r.fit, r.inject_share, r.visible_wall,
              r.challenger_gain, r.coverage_tracked, r.coverage_challenger, r.estimate.particles,
              rad2deg(r.odometry_drift), 100.0 * r.odometry_turn_scale, 100.0 * r.odometry_scale,
              r.buildings_moved, r.estimate.hypotheses.size(),
              r.estimate.converged ? "converged" : "searching", err.c_str());
        }
        if (!args.scans_dir.empty() && scans_error.empty()) {
          char name[32];
          std::snprintf(name, sizeof(name), "%04d.ply", step.index);
          if (Status s = write_ply(std::filesystem::path(args.scans_dir) / name, *step.scan,
                                   PlyEncoding::kBinaryLittleEndian, true);
              !s.ok()) {
            scans_error = s.error().message;
          }
        }
        if (args.render_dir.empty() || !render_error.empty()) return;
        ScanFigureInput fig;
        fig.map = &map.value();
        fig.localizer = step.localizer;
        fig.scan = step.scan;
        fig.report = step.report;
        fig.index = step.index;
        if (session->groundtruth) {
          if (auto gt = interpolate_pose(*session->groundtruth, step.t); gt.ok()) fig.groundtruth = *gt;
        }
        char name[32];
        std::snprintf(name, sizeof(name), "scan_%04d.png", step.index);
        if (Status s = render_scan_figure(std::filesystem::path(args.render_dir) / name, fig); !s.ok()) {
          render_error = s.error().message;
        }
      },
      *loader);
  bar.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!result.ok()) {
    std::cerr << "lineloc: " << result.error().message << "\n";
    return 2;
  }
  if (!render_error.empty()) std::cerr << "lineloc: warning: --render stopped: " << render_error << "\n";
  if (!scans_error.empty()) {
    std::cerr << "lineloc: --write-scans failed: " << scans_error << "\n";
    return 1;
  }
  if (Status s = write_tum(args.out, result->estimates); !s.ok()) {
    std::cerr << "lineloc: " << s.error().message << "\n";
    return 1;
  }
  std::printf("replayed %zu scans in %.2f s (%.0f ms per scan); wrote %zu estimates to %s\n",
              session->scans.size(), seconds, 1000.0 * seconds / std::max<size_t>(1, session->scans.size()),
              result->estimates.size(), args.out.c_str());
  if (std::string line = image_stats.summary(); !line.empty()) std::printf("%s\n", line.c_str());
  if (session->groundtruth && !result->estimates.empty()) {
    if (auto ev = evaluate_trajectory(*session->groundtruth, result->estimates); ev.ok()) {
      std::printf(
          "against groundtruth.tum: ATE RMSE %.3f m, yaw RMSE %.2f deg, converged at scan %d; after "
          "convergence ATE RMSE %.3f m, yaw RMSE %.2f deg\n",
          ev->all.ate_rmse_m, ev->all.yaw_rmse_deg, ev->converged_at_strict, ev->after_strict.ate_rmse_m,
          ev->after_strict.yaw_rmse_deg);
    }
  }
  return 0;
}

}  // namespace

void register_replay_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Localize a session (DESIGN.md §5) offline; writes one TUM pose per scan: the estimate after "
      "that scan's correction");
  cmd->add_option("session", args->session, "session folder (holds session.yaml)")->required();
  cmd->add_option("--out", args->out, "estimated trajectory, TUM format")->required();
  cmd->add_option("--render", args->render_dir, "write one PNG per scan into this folder");
  cmd->add_option("--write-scans", args->scans_dir,
                  "write each scan as localized (e.g. the image path's points) as NNNN.ply into this folder "
                  "(x, y, z, building; the range sigma is not stored)");
  cmd->add_flag("-v,--verbose", args->verbose,
                "print one line per scan (filter state, error when ground truth exists)");
  args->image.add_to(*cmd);
  args->flags.add_to(*cmd);
  cmd->callback([args, &ctx] { ctx.exit_code = run_replay(*args); });
}

}  // namespace lineloc::tools
