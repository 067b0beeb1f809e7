// lineloc suite SESSION...: replay many sessions and report the acceptance figures over all of them
// (ATE/yaw after convergence, how many converged within N scans, re-convergence after a kidnapping).
// Optional thresholds turn it into a pass/fail check for CTest.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/eval/trajectory_eval.hpp"
#include "core/map/map_yaml.hpp"
#include "tools/commands.hpp"
#include "tools/frame_scan_source.hpp"
#include "tools/localizer_setup.hpp"
#include "tools/progress_bar.hpp"
#include "tools/replay_runner.hpp"

namespace lineloc::tools {

namespace {

struct SuiteArgs {
  std::vector<std::string> sessions;
  LocalizerFlags flags;
  ImagePathFlags image;
  double good_ate = 0.5;  // "converged with ATE after <= this" is counted per session
  int kidnap_scan = -1;   // >= 0: also measure re-convergence from this scan on
  int within = 3;         // "converged within N scans"
  std::string json_out;
  double max_ate = -1, max_yaw = -1;
  int min_converged = -1;
};

struct SessionFigures {
  std::string name;
  int scans = 0;
  int converged_at = -1;    // strict: error < 1 m and yaw < 5 deg for every later scan
  int reconverged_at = -1;  // same, counted from the kidnap scan
  double ate_after = NAN, yaw_after = NAN, max_after = NAN;
  double ms_per_scan = 0;
  std::string image_path;        // the image path's timing summary, when scans came from frames
  std::vector<ScanError> after;  // errors after (re)convergence, pooled over sessions
};

// First index >= from after which every scan is within the thresholds; -1 when never.
int converged_from(const std::vector<ScanError>& e, int from, const TrajectoryEvalOptions& o) {
  int at = -1;
  for (int i = static_cast<int>(e.size()) - 1; i >= from; --i) {
    if (e[i].position_m < o.converged_position_m && std::abs(e[i].yaw_deg) < o.converged_yaw_deg) {
      at = i;
    } else {
      break;
    }
  }
  return at;
}

Result<SessionFigures> run_one(const std::string& dir, const SuiteArgs& args,
                               const LocalizerOptions& options) {
  auto session = load_session(dir);
  if (!session.ok()) return session.error();
  if (!session->groundtruth) return Error{dir + ": no groundtruth.tum: a suite needs ground truth"};
  auto map = load_map(session->map_path);
  if (!map.ok()) return map.error();
  auto loc = Localizer::create(*map, options, args.flags.seed, tools_executor());
  if (!loc.ok()) return loc.error();
  std::unique_ptr<FrameScanSource> source;
  ImagePathStats stats;
  auto loader = make_scan_loader(args.image, args.flags.no_classifier, *session, source, stats);
  if (!loader.ok()) return loader.error();
  const auto start = std::chrono::steady_clock::now();
  auto out = replay_session(*session, **loc, nullptr, *loader);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!out.ok()) return out.error();
  auto ev = evaluate_trajectory(*session->groundtruth, out->estimates);
  if (!ev.ok()) return Error{dir + ": " + ev.error().message};
  SessionFigures f;
  f.name = dir;
  f.scans = static_cast<int>(session->scans.size());
  f.ms_per_scan = 1000.0 * s / std::max(1, f.scans);
  f.image_path = stats.summary();
  const TrajectoryEvalOptions eo;
  f.converged_at = converged_from(ev->per_scan, 0, eo);
  int first = f.converged_at;
  if (args.kidnap_scan >= 0) {
    f.reconverged_at = converged_from(ev->per_scan, args.kidnap_scan, eo);
    first = f.reconverged_at;
  }
  if (first >= 0) {
    f.after.assign(ev->per_scan.begin() + first, ev->per_scan.end());
    const ErrorSummary sum = summarize_errors(ev->per_scan, first);
    f.ate_after = sum.ate_rmse_m;
    f.yaw_after = sum.yaw_rmse_deg;
    f.max_after = sum.max_m;
  }
  return f;
}

int run_suite(const SuiteArgs& args) {
  auto options = localizer_options(args.flags);
  if (!options.ok()) {
    std::cerr << "lineloc: " << options.error().message << "\n";
    return 2;
  }
  std::vector<SessionFigures> all;
  ProgressBar bar("suite");
  std::printf("%-28s %5s %9s %11s %9s %9s %8s %9s\n", "session", "scans", "conv_at", "reconv_at", "ate_after",
              "yaw_after", "max_m", "ms/scan");
  for (size_t i = 0; i < args.sessions.size(); ++i) {
    bar.update(static_cast<int>(i), static_cast<int>(args.sessions.size()), args.sessions[i]);
    auto f = run_one(args.sessions[i], args, *options);
    if (!f.ok()) {
      std::cerr << "lineloc: " << f.error().message << "\n";
      return 2;
    }
    std::printf("%-28s %5d %9d %11d %9.3f %9.2f %8.2f %9.0f\n",
                std::filesystem::path(f->name).filename().c_str(), f->scans, f->converged_at,
                f->reconverged_at, f->ate_after, f->yaw_after, f->max_after, f->ms_per_scan);
    if (!f->image_path.empty()) std::printf("  %s\n", f->image_path.c_str());
    std::fflush(stdout);
    all.push_back(std::move(f.value()));
  }
  bar.finish();
  std::vector<ScanError> pooled;
  int within = 0;
  int good = 0;  // (re)converged, and ATE after it within good_ate
  for (const SessionFigures& f : all) {
    if (!std::isnan(f.ate_after) && f.ate_after <= args.good_ate) ++good;
    pooled.insert(pooled.end(), f.after.begin(), f.after.end());
    const int at = args.kidnap_scan >= 0 ? f.reconverged_at - args.kidnap_scan : f.converged_at;
    // "within N scans": converged after at most N corrections (scan index < N from the start).
    if (at >= 0 && at < args.within) ++within;
  }
  const ErrorSummary pooled_sum = summarize_errors(pooled, 0);
  std::printf("sessions that (re)converged with ATE RMSE after <= %.2f m: %d of %zu\n", args.good_ate, good,
              all.size());
  std::printf(
      "sessions %zu: after (re)convergence ATE RMSE %.3f m, yaw RMSE %.2f deg, max %.2f m over %d scans; "
      "converged within %d scans: %d of %zu\n",
      all.size(), pooled_sum.ate_rmse_m, pooled_sum.yaw_rmse_deg, pooled_sum.max_m, pooled_sum.n, args.within,
      within, all.size());
  if (!args.json_out.empty()) {
    nlohmann::json j;
    j["sessions"] = nlohmann::json::array();
    for (const SessionFigures& f : all) {
      j["sessions"].push_back({{"session", f.name},
                               {"scans", f.scans},
                               {"converged_at", f.converged_at},
                               {"reconverged_at", f.reconverged_at},
                               {"ate_after", f.ate_after},
                               {"yaw_after", f.yaw_after},
                               {"ms_per_scan", f.ms_per_scan}});
    }
    j["ate_rmse_after"] = pooled_sum.ate_rmse_m;
    j["yaw_rmse_after_deg"] = pooled_sum.yaw_rmse_deg;
    j["converged_within"] = args.within;
    j["converged_count"] = within;
    j["good_ate"] = args.good_ate;
    j["good_count"] = good;
    std::ofstream(args.json_out) << j.dump(2) << "\n";
  }
  bool pass = true;
  if (args.max_ate >= 0 && !(pooled_sum.ate_rmse_m <= args.max_ate)) pass = false;
  if (args.max_yaw >= 0 && !(pooled_sum.yaw_rmse_deg <= args.max_yaw)) pass = false;
  if (args.min_converged >= 0 && within < args.min_converged) pass = false;
  if (!pass) std::printf("FAIL: thresholds not met\n");
  return pass ? 0 : 1;
}

}  // namespace

void register_suite_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<SuiteArgs>();
  CLI::App* cmd =
      app.add_subcommand("suite", "Replay many sessions and report accuracy and convergence over all");
  cmd->add_option("sessions", args->sessions, "session folders (with groundtruth.tum)")->required();
  cmd->add_option("--kidnap-scan", args->kidnap_scan, "measure re-convergence from this scan index on");
  cmd->add_option("--within", args->within, "count sessions converged within this many scans");
  cmd->add_option("--json", args->json_out, "also write the figures as JSON");
  cmd->add_option("--max-ate", args->max_ate,
                  "fail (exit 1) when pooled ATE RMSE after convergence exceeds this");
  cmd->add_option("--max-yaw", args->max_yaw,
                  "fail when pooled yaw RMSE (deg) after convergence exceeds this");
  cmd->add_option("--min-converged", args->min_converged,
                  "fail when fewer sessions converged within --within");
  cmd->add_option("--good-ate", args->good_ate,
                  "count the sessions that (re)converged with ATE RMSE after at most this (m)")
      ->capture_default_str();
  args->flags.add_to(*cmd);
  args->image.add_to(*cmd);
  cmd->callback([args, &ctx] { ctx.exit_code = run_suite(*args); });
}

}  // namespace lineloc::tools
