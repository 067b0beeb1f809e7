// The socket client commands of `lineloc` (protocol v1, DESIGN.md §5): pose, watch, status, set-pose,
// global. Each connects to linelocd's socket (--socket, else $LINELOC_SOCKET, else
// /run/lineloc/lineloc.sock), prints human-readable lines by default and the raw protocol lines with --json.
// Exit 0 ok, 1 the daemon is not there or refused, 2 bad arguments.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "tools/commands.hpp"
#include "tools/exit_codes.hpp"
#include "tools/socket_client.hpp"
#include "tools/socket_format.hpp"

namespace lineloc::tools {
namespace {

constexpr int kReplyTimeoutMs = 5000;
constexpr double kRad = std::numbers::pi / 180.0;

struct SocketArgs {
  std::string socket;
  bool json = false;
  long count = 0;                   // watch: 0 = for ever
  std::vector<double> position;     // set-pose: X Y [THETA]
  std::optional<double> sigma_xy;   // metres
  std::optional<double> sigma_deg;  // degrees
  std::string tum;                  // watch: also write the scan poses here (TUM)
  double max_rate = 0;              // watch: print odometry poses at most this often (0: every one)
  int particles = 0;                // watch: ask for PARTICLES with at most this many samples (v1.1)
  bool grid = false;                // watch: ask for GRID (v1.1)
};

int fail_command(const char* command, int code, const std::string& message) {
  return fail(std::string("lineloc ") + command, code, message);
}

// The next reply that is not a streamed POSE (a watching connection may interleave them).
Result<protocol::ServerMessage> next_reply(SocketClient& client, std::string* raw) {
  for (;;) {
    auto m = client.read_message(kReplyTimeoutMs, raw);
    if (!m || !std::holds_alternative<protocol::PoseMessage>(*m)) return m;
  }
}

int run_pose(const SocketArgs& a) {
  auto client = SocketClient::connect(resolve_socket_path(a.socket));
  if (!client) return fail_command("pose", kRuntimeFailure, client.error().message);
  if (Status s = client->send(protocol::PollRequest{}); !s)
    return fail_command("pose", kRuntimeFailure, s.error().message);
  std::string raw;
  auto reply = client->read_message(kReplyTimeoutMs, &raw);
  if (!reply) return fail_command("pose", kRuntimeFailure, reply.error().message);
  if (const auto* e = std::get_if<protocol::ErrorMessage>(&*reply))
    return fail_command("pose", kRuntimeFailure, e->message);
  const auto* pose = std::get_if<protocol::PoseMessage>(&*reply);
  if (pose == nullptr) return fail_command("pose", kRuntimeFailure, "expected POSE, got: " + raw);
  std::cout << (a.json ? raw : format_pose(*pose)) << "\n";
  return kOk;
}

int run_watch(const SocketArgs& a) {
  if (a.count < 0) return fail_command("watch", kBadInput, "-n must be >= 0 (0: until interrupted)");
  auto client = SocketClient::connect(resolve_socket_path(a.socket));
  if (!client) return fail_command("watch", kRuntimeFailure, client.error().message);
  if ((a.particles > 0 || a.grid) && client->version().proto_minor < 1) {
    return fail_command("watch", kRuntimeFailure,
                        "--particles and --grid need protocol 1.1; linelocd " + client->version().release +
                            " speaks 1." + std::to_string(client->version().proto_minor));
  }
  protocol::WatchRequest request;
  request.particles = a.particles;
  request.grid = a.grid;
  if (Status s = client->send(request); !s) return fail_command("watch", kRuntimeFailure, s.error().message);
  std::ofstream tum;
  if (!a.tum.empty()) {
    tum.open(a.tum, std::ios::trunc);
    if (!tum) return fail_command("watch", kBadInput, "--tum " + a.tum + ": cannot write it");
    tum << "# linelocd scan poses: t x y z qx qy qz qw (map frame)\n";
  }
  long printed = 0;
  double last_printed = -1e300;
  while (a.count == 0 || printed < a.count) {
    std::string raw;
    auto m = client->read_message(-1, &raw);
    if (!m && client->closed() && a.count == 0) {
      std::cerr << "lineloc watch: linelocd closed the connection (it stopped)\n";
      return kOk;  // watching until the daemon ends is a normal way to finish
    }
    if (!m) return fail_command("watch", kRuntimeFailure, m.error().message);
    if (const auto* pose = std::get_if<protocol::PoseMessage>(&*m)) {
      // Odometry poses come at CAN rate; a person reading along wants a few a second (scan poses always).
      const bool thinned = a.max_rate > 0 && pose->source == protocol::PoseSource::kOdom &&
                           pose->t_mono - last_printed < 1.0 / a.max_rate;
      if (thinned) continue;
      last_printed = pose->t_mono;
      std::cout << (a.json ? raw : format_pose(*pose)) << std::endl;  // flushed: watch is read live
      if (tum.is_open() && pose->source == protocol::PoseSource::kScan) {
        char line[256];
        std::snprintf(line, sizeof line, "%.6f %.4f %.4f 0 0 0 %.9f %.9f\n", pose->t, pose->x, pose->y,
                      std::sin(pose->theta / 2), std::cos(pose->theta / 2));
        tum << line << std::flush;
      }
      ++printed;
    } else if (const auto* p = std::get_if<protocol::ParticlesMessage>(&*m)) {
      std::cout << (a.json ? raw : format_particles(*p)) << std::endl;
    } else if (const auto* g = std::get_if<protocol::GridMessage>(&*m)) {
      std::cout << (a.json ? raw : format_grid(*g)) << std::endl;
    } else if (const auto* e = std::get_if<protocol::ErrorMessage>(&*m)) {
      std::cerr << "lineloc watch: linelocd: " << e->message << "\n";
      // A refused watch (a bad --particles, say) leaves nothing to watch.
      if (e->message.rfind("watch: ", 0) == 0) return kRuntimeFailure;
    }
  }
  return kOk;
}

int run_status(const SocketArgs& a) {
  auto client = SocketClient::connect(resolve_socket_path(a.socket));
  if (!client) return fail_command("status", kRuntimeFailure, client.error().message);
  if (Status s = client->send(protocol::StatusRequest{}); !s)
    return fail_command("status", kRuntimeFailure, s.error().message);
  std::string raw;
  auto reply = next_reply(*client, &raw);
  if (!reply) return fail_command("status", kRuntimeFailure, reply.error().message);
  if (const auto* e = std::get_if<protocol::ErrorMessage>(&*reply))
    return fail_command("status", kRuntimeFailure, e->message);
  const auto* status = std::get_if<protocol::StatusMessage>(&*reply);
  if (status == nullptr) return fail_command("status", kRuntimeFailure, "expected STATUS, got: " + raw);
  if (a.json) {
    std::cout << raw << "\n";
  } else {
    std::cout << "linelocd " << client->version().release << " (protocol " << client->version().proto_major
              << "." << client->version().proto_minor << ")\n"
              << format_status(*status);
  }
  return kOk;
}

// set_pose and global reply only when they fail; a `status` sent right after is the barrier: an ERROR before
// its STATUS is the request's refusal (core/protocol/codec.hpp).
int send_and_confirm(const char* command, const SocketArgs& a, const protocol::Request& request) {
  auto client = SocketClient::connect(resolve_socket_path(a.socket));
  if (!client) return fail_command(command, kRuntimeFailure, client.error().message);
  if (Status s = client->send(request); !s) return fail_command(command, kRuntimeFailure, s.error().message);
  if (Status s = client->send(protocol::StatusRequest{}); !s)
    return fail_command(command, kRuntimeFailure, s.error().message);
  std::string raw;
  auto reply = next_reply(*client, &raw);
  if (!reply) return fail_command(command, kRuntimeFailure, reply.error().message);
  if (const auto* e = std::get_if<protocol::ErrorMessage>(&*reply)) {
    if (a.json) std::cout << raw << "\n";
    return fail_command(command, kRuntimeFailure, "linelocd refused: " + e->message);
  }
  if (!std::holds_alternative<protocol::StatusMessage>(*reply))
    return fail_command(command, kRuntimeFailure, "unexpected reply: " + raw);
  return kOk;
}

int run_set_pose(const SocketArgs& a) {
  if (a.position.size() < 2 || a.position.size() > 3)
    return fail_command("set-pose", kBadInput, "give X Y [THETA]");
  for (const double v : a.position) {
    if (!std::isfinite(v))
      return fail_command("set-pose", kBadInput, "X, Y and THETA must be finite numbers");
  }
  protocol::SetPoseRequest r;
  r.x = a.position[0];
  r.y = a.position[1];
  if (a.position.size() == 3) r.theta = a.position[2] * kRad;
  if (a.sigma_xy) {
    if (!std::isfinite(*a.sigma_xy) || *a.sigma_xy <= 0)
      return fail_command("set-pose", kBadInput, "--sigma-xy must be > 0 (metres)");
    r.sigma_xy = *a.sigma_xy;
  }
  if (a.sigma_deg) {
    if (!r.theta)
      return fail_command("set-pose", kBadInput,
                          "--sigma-theta needs THETA (without it the orientation is unknown)");
    if (!std::isfinite(*a.sigma_deg) || *a.sigma_deg <= 0) {
      return fail_command("set-pose", kBadInput, "--sigma-theta must be > 0 (degrees)");
    }
    r.sigma_theta = *a.sigma_deg * kRad;
  }
  const int rc = send_and_confirm("set-pose", a, r);
  if (rc == kOk && !a.json) {
    std::printf("set-pose: accepted: x %.3f m, y %.3f m, sigma %.3f m, ", r.x, r.y, r.sigma_xy);
    if (r.theta) {
      std::printf("theta %.1f deg, sigma %.1f deg\n", a.position[2], r.sigma_theta / kRad);
    } else {
      std::printf("theta unknown\n");
    }
  }
  return rc;
}

int run_global(const SocketArgs& a) {
  const int rc = send_and_confirm("global", a, protocol::GlobalRequest{});
  if (rc == kOk && !a.json) std::cout << "global: accepted: localizing over the whole map\n";
  return rc;
}

CLI::App* add(CLI::App& app, const std::shared_ptr<SocketArgs>& args, const char* name, const char* help) {
  CLI::App* cmd = app.add_subcommand(name, help);
  cmd->add_option(
      "--socket", args->socket,
      "linelocd's socket (default: $LINELOC_SOCKET, else " + std::string(kDefaultSocketPath) + ")");
  cmd->add_flag("--json", args->json, "print the protocol's JSON lines as they come");
  return cmd;
}

}  // namespace

void register_socket_commands(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<SocketArgs>();
  add(app, args, "pose", "Print linelocd's latest pose (x, y in metres; theta and sigmas in degrees, cm).")
      ->callback([args, &ctx] { ctx.exit_code = run_pose(*args); });
  CLI::App* watch = add(app, args, "watch", "Print linelocd's poses as they are published.");
  watch->add_option("-n,--count", args->count,
                    "stop after COUNT poses (0: until interrupted or the daemon stops)");
  watch->add_option("--tum", args->tum, "also write each scan's pose to this TUM file (for lineloc eval)");
  watch->add_option("--max-rate", args->max_rate, "print odometry poses at most HZ times a second (0: all)")
      ->check(CLI::NonNegativeNumber);
  watch
      ->add_option("--particles", args->particles,
                   "also print a summary of each PARTICLES message with at most N samples (protocol 1.1)")
      ->check(CLI::Range(0, protocol::kMaxWatchParticles));
  watch->add_flag("--grid", args->grid, "also print a summary of each scan's GRID image (protocol 1.1)");
  watch->callback([args, &ctx] { ctx.exit_code = run_watch(*args); });
  add(app, args, "status", "Print linelocd's state: drivers, queues, scans, socket counters.")
      ->callback([args, &ctx] { ctx.exit_code = run_status(*args); });
  CLI::App* set_pose =
      add(app, args, "set-pose",
          "Restart localization around a known position: X Y in metres (map frame), THETA in "
          "degrees (absent: orientation unknown).");
  set_pose->add_option("position", args->position, "X Y [THETA]")->required()->expected(2, 3);
  set_pose->add_option("--sigma-xy", args->sigma_xy, "position uncertainty, metres (default 1)");
  set_pose->add_option("--sigma-theta", args->sigma_deg, "orientation uncertainty, degrees (default 10)");
  set_pose->callback([args, &ctx] { ctx.exit_code = run_set_pose(*args); });
  add(app, args, "global", "Restart localization as global localization over the whole map.")
      ->callback([args, &ctx] { ctx.exit_code = run_global(*args); });
}

}  // namespace lineloc::tools
