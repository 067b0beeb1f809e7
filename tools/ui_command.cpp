// `lineloc ui`: the browser interface's HTTP server (issue 6): the map editor's files from ui/, the --map
// file through GET/PUT /api/map, imports, visibility, and linelocd's live stream as server-sent events.
// Exit 0 after SIGINT/SIGTERM, 1 when it cannot serve (port in use), 2 bad options.
#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>

#include "tools/commands.hpp"
#include "tools/default_paths.hpp"
#include "tools/exit_codes.hpp"
#include "tools/socket_client.hpp"
#include "tools/ui/ui_options.hpp"
#include "tools/ui/ui_server.hpp"

namespace lineloc::tools {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop = true; }

int run_ui(const ui::UiOptions& options) {
  auto token = ui::make_random_token();
  if (!token) {
    std::cerr << "lineloc ui: " << token.error().message << "\n";
    return kRuntimeFailure;
  }
  auto config =
      ui::validate_ui_options(options, default_ui_dir(), resolve_socket_path(options.socket), *token);
  if (!config) {
    std::cerr << "lineloc ui: " << config.error().message << "\n";
    return kBadInput;
  }
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGPIPE, SIG_IGN);  // a browser that goes away is a failed write, not the end of the server
  const Status served = ui::run_ui_server(
      *config,
      [&](int port) {
        std::cout << "lineloc ui: " << ui::server_url(config->bind, port) << "\n";
        if (config->token_required) std::cout << "token: " << config->token << "\n";
        if (config->read_only) std::cout << "read-only: writes are refused\n";
        std::cout << std::flush;
      },
      g_stop);
  if (!served) {
    std::cerr << "lineloc ui: " << served.error().message << "\n";
    return kRuntimeFailure;
  }
  return kOk;
}

}  // namespace

void register_ui_command(CLI::App& app, CommandContext& ctx) {
  auto options = std::make_shared<ui::UiOptions>();
  CLI::App* cmd = app.add_subcommand(
      "ui",
      "Serve the browser interface (map editor and live view) over HTTP: the files of ui/, the --map file "
      "through /api/map, and linelocd's live stream. Stops on Ctrl-C.");
  cmd->add_option(
      "--map", options->map_file,
      "the map v1 file the editor loads and saves (it may not exist yet: the first save creates it; "
      "the previous version is kept as FILE.prev). Without it no map is served or saved");
  cmd->add_option("--socket", options->socket,
                  "linelocd's socket for the live view and set-pose/global (default: $LINELOC_SOCKET, else " +
                      std::string(kDefaultSocketPath) + ")");
  cmd->add_option(
      "--bind", options->bind,
      "the IP address to listen on (default 127.0.0.1: this machine only). Any other address makes "
      "writes need the token");
  cmd->add_option("--port", options->port, "the TCP port (default 8321; 0: any free port, printed at start)");
  cmd->add_flag("--read-only", options->read_only,
                "refuse every write (saving the map, importing, set-pose, global) with 403");
  cmd->add_option(
      "--token", options->token,
      "the token writes must carry in the X-Lineloc-Token header (16..128 of [A-Za-z0-9._~-]); "
      "default: a random one, printed at start, when --bind is not loopback. Given, it is needed on "
      "loopback too");
  cmd->footer(
      "Files come from ui/ (the source tree's, else <datadir>/lineloc/ui; LINELOC_UI_DIR overrides). API: "
      "GET "
      "/api/info, GET|PUT /api/map, POST /api/import?origin=LAT,LON&bbox=S,W,N,E, GET "
      "/api/visible?x=&y=&range=, "
      "GET /api/live (server-sent events), POST /api/set_pose, POST /api/global (README, \"Browser UI\").");
  cmd->callback([options, &ctx] { ctx.exit_code = run_ui(*options); });
}

}  // namespace lineloc::tools
