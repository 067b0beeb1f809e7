// `lineloc eval`: accuracy of an estimated trajectory (e.g. from `lineloc replay --out`) against ground
// truth, both TUM files in the map frame, compared without alignment.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/eval/trajectory_eval.hpp"
#include "core/session/session.hpp"
#include "tools/commands.hpp"
#include "tools/plot/trajectory_plot.hpp"

namespace lineloc::tools {
namespace {

struct EvalArgs {
  std::string groundtruth;
  std::string estimate;
  std::string plot;
  bool json = false;
  bool per_scan = false;
  TrajectoryEvalOptions options;
};

nlohmann::json trajectory_eval_json(const TrajectoryEvalResult& r, const EvalArgs& args) {
  // nlohmann writes NaN (a figure over no scans) as null.
  nlohmann::json j = {
      {"n_scans", r.per_scan.size()},
      {"ate_rmse", r.all.ate_rmse_m},
      {"mean", r.all.mean_m},
      {"max", r.all.max_m},
      {"yaw_rmse_deg", r.all.yaw_rmse_deg},
      {"converged_at", r.converged_at},
      {"converged_at_strict", r.converged_at_strict},
      {"ate_rmse_after", r.after.ate_rmse_m},
      {"yaw_rmse_after", r.after.yaw_rmse_deg},
      {"ate_rmse_after_strict", r.after_strict.ate_rmse_m},
      {"yaw_rmse_after_strict", r.after_strict.yaw_rmse_deg},
      {"thresholds",
       {{"position_m", args.options.converged_position_m},
        {"yaw_deg", args.options.converged_yaw_deg},
        {"time_tolerance_s", args.options.time_tolerance_s}}},
  };
  if (args.per_scan) {
    nlohmann::json scans = nlohmann::json::array();
    for (const ScanError& e : r.per_scan) {
      scans.push_back({{"t", e.t}, {"position_m", e.position_m}, {"yaw_deg", e.yaw_deg}});
    }
    j["per_scan"] = std::move(scans);
  }
  return j;
}

std::string figure(double v, const char* unit, int decimals) {
  if (std::isnan(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f %s", decimals, v, unit);
  return buf;
}

std::string scan_index(int i) { return i < 0 ? "never" : "scan " + std::to_string(i); }

void print_eval_table(const TrajectoryEvalResult& r, const EvalArgs& args) {
  const TrajectoryEvalOptions& o = args.options;
  char pos[32], yaw[32];
  std::snprintf(pos, sizeof(pos), "%g m", o.converged_position_m);
  std::snprintf(yaw, sizeof(yaw), "%g deg", o.converged_yaw_deg);
  const auto row = [](const std::string& name, const std::string& value) {
    std::printf("%-34s %s\n", name.c_str(), value.c_str());
  };
  row("scans", std::to_string(r.per_scan.size()));
  row("ATE RMSE (no alignment)", figure(r.all.ate_rmse_m, "m", 3));
  row("mean position error", figure(r.all.mean_m, "m", 3));
  row("max position error", figure(r.all.max_m, "m", 3));
  row("yaw RMSE", figure(r.all.yaw_rmse_deg, "deg", 2));
  row(std::string("converged (error < ") + pos + ")", scan_index(r.converged_at));
  row(std::string("converged (< ") + pos + ", yaw < " + yaw + ")", scan_index(r.converged_at_strict));
  row("ATE RMSE after convergence", figure(r.after.ate_rmse_m, "m", 3));
  row("yaw RMSE after convergence", figure(r.after.yaw_rmse_deg, "deg", 2));
  if (args.per_scan) {
    std::printf("\n%6s %18s %12s %10s\n", "scan", "t", "position_m", "yaw_deg");
    for (std::size_t i = 0; i < r.per_scan.size(); ++i) {
      const ScanError& e = r.per_scan[i];
      std::printf("%6zu %18.6f %12.3f %10.2f\n", i, e.t, e.position_m, e.yaw_deg);
    }
  }
}

int run_eval(const EvalArgs& args) {
  auto gt = read_tum(args.groundtruth);
  if (!gt) {
    std::cerr << "lineloc: " << gt.error().message << "\n";
    return 2;
  }
  auto est = read_tum(args.estimate);
  if (!est) {
    std::cerr << "lineloc: " << est.error().message << "\n";
    return 2;
  }
  auto result = evaluate_trajectory(*gt, *est, args.options);
  if (!result) {
    std::cerr << "lineloc: " << args.estimate << " vs " << args.groundtruth << ": " << result.error().message
              << "\n";
    return 2;
  }
  if (args.json) {
    std::cout << trajectory_eval_json(*result, args).dump() << "\n";
  } else {
    print_eval_table(*result, args);
  }
  if (!args.plot.empty()) {
    if (Status s = write_trajectory_plot(args.plot, *gt, *result, args.options); !s) {
      std::cerr << "lineloc: " << s.error().message << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace

void register_eval_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "eval",
      "Compare an estimated trajectory with ground truth (TUM files, same map frame, no alignment): ATE "
      "RMSE, "
      "mean/max position error, yaw RMSE, the scan after which the estimate stays converged, and the RMSE "
      "after it. Each estimate is compared with ground truth interpolated at its timestamp.");
  cmd->add_option("--gt", args->groundtruth, "ground-truth trajectory (TUM: t x y z qx qy qz qw)")
      ->required();
  cmd->add_option("--est", args->estimate, "estimated trajectory, one pose per scan (TUM)")->required();
  cmd->add_option("--plot", args->plot,
                  "write a PNG: both trajectories in metres (equal axes) and the per-scan position error");
  cmd->add_flag("--json", args->json, "print one JSON object instead of the table");
  cmd->add_flag("--per-scan", args->per_scan, "also print every scan's position and yaw error");
  cmd->add_option("--converge-m", args->options.converged_position_m,
                  "position error (m) under which the estimate counts as converged")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--converge-yaw-deg", args->options.converged_yaw_deg,
                  "yaw error (deg) that the strict convergence also requires to stay under")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--time-tolerance", args->options.time_tolerance_s,
                  "seconds an estimate may lie outside the ground truth's time span")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->callback([args, &ctx] { ctx.exit_code = run_eval(*args); });
}

}  // namespace lineloc::tools
