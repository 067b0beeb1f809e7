// Each `lineloc` subcommand registers itself on the CLI11 app. A command's callback returns its exit code
// through `exit_code` (0 ok, 1 runtime failure, 2 bad input) instead of calling exit().
#pragma once

#include <CLI/CLI.hpp>

namespace lineloc::tools {

struct CommandContext {
  int exit_code = 0;
};

void register_map_command(CLI::App& app, CommandContext& ctx);     // map import | info | render
void register_sim_command(CLI::App& app, CommandContext& ctx);     // sim
void register_replay_command(CLI::App& app, CommandContext& ctx);  // replay
void register_eval_command(CLI::App& app, CommandContext& ctx);    // eval
void register_demo_command(CLI::App& app, CommandContext& ctx);    // demo (the README's main job)
void register_suite_command(CLI::App& app, CommandContext& ctx);   // suite (acceptance over many sessions)
void register_probe_command(CLI::App& app, CommandContext& ctx);   // probe (devices found on this machine)
void register_camera_command(CLI::App& app, CommandContext& ctx);  // camera (grab frames through the decoder)
void register_ptu_command(CLI::App& app, CommandContext& ctx);     // ptu (Biclops pan-tilt head)
void register_odom_command(CLI::App& app, CommandContext& ctx);    // odom (CAN wheel odometry)
void register_disparity_command(CLI::App& app, CommandContext& ctx);         // disparity (stereo pair -> PFM)
void register_stereo_eval_command(CLI::App& app, CommandContext& ctx);       // stereo-eval (Middlebury score)
void register_train_classifier_command(CLI::App& app, CommandContext& ctx);  // train-classifier
void register_classify_command(CLI::App& app, CommandContext& ctx);          // classify (building mask)
void register_eval_classifier_command(CLI::App& app, CommandContext& ctx);   // eval-classifier
void register_export_views_command(CLI::App& app, CommandContext& ctx);      // export-views (training views)
void register_calibrate_command(CLI::App& app, CommandContext& ctx);         // calibrate (chessboard stereo)
void register_ui_command(CLI::App& app, CommandContext& ctx);                // ui (browser interface server)
void register_socket_commands(CLI::App& app,
                              CommandContext& ctx);  // pose | watch | status | set-pose | global

}  // namespace lineloc::tools
