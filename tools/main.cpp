// lineloc: the command-line companion of linelocd (socket client and offline tools).
#include <iostream>

#include "tools/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"lineloc: stereo localization against a line-drawing building map"};
  app.set_version_flag("--version", std::string("lineloc ") + LINELOC_VERSION);
  app.require_subcommand(1);
  lineloc::tools::CommandContext ctx;
  lineloc::tools::register_map_command(app, ctx);
  lineloc::tools::register_sim_command(app, ctx);
  lineloc::tools::register_replay_command(app, ctx);
  lineloc::tools::register_eval_command(app, ctx);
  lineloc::tools::register_demo_command(app, ctx);
  lineloc::tools::register_suite_command(app, ctx);
  lineloc::tools::register_probe_command(app, ctx);
  lineloc::tools::register_camera_command(app, ctx);
  lineloc::tools::register_ptu_command(app, ctx);
  lineloc::tools::register_odom_command(app, ctx);
  lineloc::tools::register_disparity_command(app, ctx);
  lineloc::tools::register_stereo_eval_command(app, ctx);
  lineloc::tools::register_train_classifier_command(app, ctx);
  lineloc::tools::register_classify_command(app, ctx);
  lineloc::tools::register_eval_classifier_command(app, ctx);
  lineloc::tools::register_export_views_command(app, ctx);
  lineloc::tools::register_calibrate_command(app, ctx);
  lineloc::tools::register_socket_commands(app, ctx);
  lineloc::tools::register_ui_command(app, ctx);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; any other parse error is bad input: exit 2 like the commands' own checks.
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "lineloc: " << e.what() << "\n";
    return 1;
  }
  return ctx.exit_code;
}
