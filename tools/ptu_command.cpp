// `lineloc ptu`: drive the Biclops pan-tilt head from a shell. The actions run in order on one connection and
// each prints one JSON object on stdout; `--sim` runs them against the simulated head on a pty, so the
// command can be tried without hardware.
#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivers/biclops/biclops_driver.hpp"
#include "drivers/sim/biclops_sim.hpp"
#include "tools/commands.hpp"
#include "tools/exit_codes.hpp"

namespace lineloc::tools {
namespace {

namespace bc = drivers::biclops;

struct PtuAction {
  enum Kind { kHome, kMove, kSweep, kStatus } kind;
  bc::PanTilt target;
};

struct PtuArgs {
  std::string port;
  int baud = 9600;
  bool sim = false;
  uint64_t sim_seed = 1;
  double velocity = 90, settle = 0.25;
  std::vector<std::string> words;
};

bool number(const std::string& s, double* v) {
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0';
}

// The action words as actions, or an error naming the bad word.
Result<std::vector<PtuAction>> parse_actions(const std::vector<std::string>& w,
                                             const bc::SoftLimits& limits) {
  std::vector<PtuAction> out;
  bool homed = false;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (w[i] == "home") {
      out.push_back({PtuAction::kHome, {}});
      homed = true;
    } else if (w[i] == "status") {
      out.push_back({PtuAction::kStatus, {}});
    } else if (w[i] == "sweep" || w[i] == "move") {
      if (!homed) return Error{w[i] + " needs 'home' before it (the head's zero is unknown until homing)"};
      if (w[i] == "sweep") {
        out.push_back({PtuAction::kSweep, {}});
        continue;
      }
      double pan = 0, tilt = 0;
      if (i + 2 >= w.size() || !number(w[i + 1], &pan) || !number(w[i + 2], &tilt))
        return Error{"move needs two numbers: move PAN TILT (degrees)"};
      if (!limits.contains(bc::Axis::kPan, pan) || !limits.contains(bc::Axis::kTilt, tilt))
        return Error{"move " + w[i + 1] + " " + w[i + 2] + ": outside pan -180..180, tilt -60..60 deg"};
      out.push_back({PtuAction::kMove, {pan, tilt}});
      i += 2;
    } else {
      return Error{"unknown action '" + w[i] + "' (expected home, move PAN TILT, sweep or status)"};
    }
  }
  if (out.empty()) return Error{"no action given (home, move PAN TILT, sweep, status)"};
  return out;
}

nlohmann::json pan_tilt_json(const bc::PanTilt& p) {
  return {{"pan_deg", p.pan_deg}, {"tilt_deg", p.tilt_deg}};
}

// Runs one action; prints its JSON line. False when it failed.
bool run_action(bc::BiclopsDriver& d, const PtuAction& a) {
  static const char* const kNames[] = {"home", "move", "sweep", "status"};
  nlohmann::json j = {{"action", kNames[a.kind]}};
  std::string error;
  if (a.kind == PtuAction::kHome) {
    auto r = d.home();
    if (r) {
      j["position"] = pan_tilt_json(r->position);
      j["home_counts"] = {{"pan", r->home_counts[0]}, {"tilt", r->home_counts[1]}};
    } else {
      error = r.error().message;
    }
  } else if (a.kind == PtuAction::kMove) {
    auto r = d.move_to(a.target);
    j["target"] = pan_tilt_json(a.target);
    if (r)
      j["actual"] = pan_tilt_json(*r);
    else
      error = r.error().message;
  } else if (a.kind == PtuAction::kSweep) {
    auto r = d.sweep();
    if (r) {
      j["stops"] = nlohmann::json::array();
      for (const bc::PanTilt& p : *r) j["stops"].push_back(pan_tilt_json(p));
    } else {
      error = r.error().message;
    }
  } else {
    j["homed"] = d.homed();
    j["version"] = d.version();
    auto r = d.position();
    if (r)
      j["actual"] = pan_tilt_json(*r);
    else
      error = r.error().message;
    j["health"] = nlohmann::json::parse(d.health_json(drivers::monotonic_ns()));
  }
  j["ok"] = error.empty();
  if (!error.empty()) j["error"] = error;
  std::cout << j.dump() << std::endl;
  if (!error.empty()) std::cerr << "lineloc ptu: " << kNames[a.kind] << ": " << error << "\n";
  return error.empty();
}

int run_ptu(const PtuArgs& args) {
  if (args.sim == !args.port.empty())
    return fail("lineloc ptu", kBadInput, "give exactly one of --port DEV and --sim");
  bc::BiclopsOptions o;
  o.link.port = args.port;
  o.link.baud = args.baud;
  o.velocity_deg_s = args.velocity;
  o.homing_velocity_deg_s = args.velocity / 2;
  o.acceleration_deg_s2 = args.velocity * 4;
  o.settle_s = args.settle;
  Result<std::vector<PtuAction>> actions = parse_actions(args.words, o.limits);
  if (!actions) return fail("lineloc ptu", kBadInput, actions.error().message);

  std::unique_ptr<drivers::sim::BiclopsSim> sim;
  std::string sim_dir;
  if (args.sim) {
    char tmpl[] = "/tmp/lineloc-ptu-XXXXXX";
    if (!mkdtemp(tmpl))
      return fail("lineloc ptu", kRuntimeFailure, "cannot create a folder for the simulated head's pty");
    sim_dir = tmpl;
    drivers::sim::BiclopsSimOptions so;
    so.path = sim_dir + "/biclops";
    so.seed = args.sim_seed;
    sim = std::make_unique<drivers::sim::BiclopsSim>(so);
    if (Status st = sim->start(); !st) return fail("lineloc ptu", kRuntimeFailure, st.error().message);
    o.link.port = so.path;
    std::cerr << "lineloc ptu: simulated head on " << so.path << "\n";
  }
  int code = kOk;
  {
    bc::BiclopsDriver driver;
    Status st = driver.configure(o);
    if (!st) code = fail("lineloc ptu", kBadInput, st.error().message);
    if (code == kOk && !(st = driver.start()))
      code = fail("lineloc ptu", kRuntimeFailure, st.error().message);
    for (std::size_t i = 0; code == kOk && i < actions->size(); ++i)
      if (!run_action(driver, (*actions)[i])) code = kRuntimeFailure;
    driver.stop();
  }
  if (sim) {
    sim->stop();
    std::error_code ec;
    std::filesystem::remove_all(sim_dir, ec);
  }
  return code;
}

}  // namespace

void register_ptu_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<PtuArgs>();
  CLI::App* cmd = app.add_subcommand(
      "ptu",
      "Drive the Biclops pan-tilt head: each ACTION runs in order on one connection and prints one JSON "
      "object. Actions: home (host-driven homing; needed before any motion), move PAN TILT (degrees, pan "
      "-180..180, tilt -60..60), sweep (tilt 20, six pan stops over 360 deg), status (position, health "
      "and counters). Example: lineloc ptu --port /dev/ttyUSB0 home move 90 20 status");
  cmd->add_option("--port", args->port, "serial device of the head, e.g. /dev/ttyUSB0");
  cmd->add_option("--baud", args->baud, "baud rate")
      ->capture_default_str()
      ->check(CLI::IsMember({1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200, 230400}));
  cmd->add_flag("--sim", args->sim, "use a simulated head on a pty instead of --port");
  cmd->add_option("--sim-seed", args->sim_seed, "seed of the simulated head's power-on pose")
      ->capture_default_str();
  cmd->add_option("--velocity", args->velocity, "slew speed, deg/s (homing at half of it)")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  cmd->add_option("--settle", args->settle, "seconds to wait after a move completes, before reading back")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("actions", args->words, "home | move PAN TILT | sweep | status, any number, in order")
      ->required();
  cmd->callback([args, &ctx] { ctx.exit_code = run_ptu(*args); });
}

}  // namespace lineloc::tools
