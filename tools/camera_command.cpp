// `lineloc camera`: grabs N frames from a camera source through the real frame-layout decoder and prints one
// JSON line per frame and a summary (rate, drops, errors), to check a camera, a recording or the simulator.
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/camera/deinterleave.hpp"
#include "drivers/sim/camera_sources.hpp"
#include "drivers/xb3/frame_recorder.hpp"
#include "tools/commands.hpp"

namespace lineloc::tools {
namespace {

struct CameraArgs {
  std::string source = "sim";
  int frames = 10;
  double rate_hz = 15.0;
  std::string coding = "RGB8";
  double timeout_s = 2.0;
  double drop_rate = 0;
  double corrupt_rate = 0;
  std::string record;
};

nlohmann::json frame_json(const drivers::RawFrame& f, const BayerPlanes& planes, double decode_ms) {
  nlohmann::json sensors = nlohmann::json::object();
  for (int i = 0; i < planes.count; ++i) sensors[to_string(planes.sensor[i])] = {planes.width, planes.height};
  return {{"seq", f.sequence},
          {"t", static_cast<double>(f.timestamp_ns) * 1e-9},
          {"coding", to_string(f.layout.coding)},
          {"width", f.layout.width},
          {"height", f.layout.height},
          {"bytes", f.bytes.size()},
          {"planes", sensors},
          {"decode_ms", decode_ms}};
}

int run_camera(const CameraArgs& args) {
  const auto coding = parse_colour_coding(args.coding);
  if (!coding) {
    std::cerr << "lineloc camera: --coding '" << args.coding << "': expected RGB8, RAW16 or MONO16\n";
    return 2;
  }
  drivers::CameraSourceOptions options;
  options.sim.drop_rate = args.drop_rate;
  options.sim.corrupt_rate = args.corrupt_rate;
  auto source = drivers::make_camera_source(args.source, options);
  if (!source) {
    std::cerr << "lineloc camera: " << source.error().message << "\n";
    return 2;
  }
  drivers::CameraSource& camera = **source;
  drivers::CameraConfig config;
  config.layout = {*coding, 1280, 960, default_sensor_map(*coding)};
  config.rate_hz = args.rate_hz;
  for (Status s : {camera.configure(config), camera.start()}) {
    if (!s) {
      std::cerr << "lineloc camera: " << s.error().message << "\n";
      return 1;
    }
  }
  std::optional<drivers::FrameRecorder> recorder;
  if (!args.record.empty()) recorder.emplace(args.record);
  BayerPlanes planes;
  int got = 0;
  int64_t first_ns = 0, last_ns = 0;
  const int64_t wall_start = drivers::monotonic_ns();
  const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(args.timeout_s * 1000));
  int exit_code = 0;
  while (got < args.frames) {
    drivers::FrameLease lease;
    const drivers::FrameStatus status = camera.next_frame(timeout, lease);
    if (status == drivers::FrameStatus::kEnded) break;
    if (status != drivers::FrameStatus::kOk) {
      std::cerr << "lineloc camera: " << drivers::to_string(status)
                << (camera.last_error().empty() ? "" : ": " + camera.last_error()) << "\n";
      exit_code = 1;
      break;
    }
    const drivers::RawFrame& f = lease.frame();
    const int64_t t0 = drivers::monotonic_ns();
    if (Status s = deinterleave_frame(f.bytes, f.layout, planes); !s) {
      std::cerr << "lineloc camera: " << s.error().message << "\n";
      exit_code = 1;
      break;
    }
    const double decode_ms = static_cast<double>(drivers::monotonic_ns() - t0) * 1e-6;
    if (recorder) {
      if (Status s = recorder->record(f); !s) {
        std::cerr << "lineloc camera: " << s.error().message << "\n";
        return 1;
      }
    }
    if (got == 0) first_ns = f.timestamp_ns;
    last_ns = f.timestamp_ns;
    ++got;
    std::cout << frame_json(f, planes, decode_ms).dump() << "\n";
  }
  const double wall_s = static_cast<double>(drivers::monotonic_ns() - wall_start) * 1e-9;
  const std::string health = camera.health_json();  // before stop(), which reports down
  camera.stop();
  if (recorder) {
    if (Status s = recorder->finish(); !s) {
      std::cerr << "lineloc camera: " << s.error().message << "\n";
      return 1;
    }
  }
  const auto& st = camera.stats();
  const double span_s = static_cast<double>(last_ns - first_ns) * 1e-9;
  nlohmann::json summary = {{"summary", true},
                            {"source", camera.kind()},
                            {"frames", got},
                            {"fps", got > 1 && span_s > 0 ? (got - 1) / span_s : 0.0},
                            {"wall_fps", wall_s > 0 ? got / wall_s : 0.0},
                            {"drops", st.driver.drops.load()},
                            {"corrupt", st.corrupt.load()},
                            {"errors", st.driver.errors.load()},
                            {"health", nlohmann::json::parse(health)}};
  std::cout << summary.dump() << "\n";
  return exit_code;
}

}  // namespace

void register_camera_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<CameraArgs>();
  CLI::App* cmd = app.add_subcommand("camera", "grab frames from the XB3, the simulator or a recording");
  cmd->add_option("--source", args->source, "sim | replay:DIR | dc1394 | dc1394:GUID (hex)")
      ->capture_default_str();
  cmd->add_option("-n,--frames", args->frames, "frames to grab")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--rate", args->rate_hz, "frame rate in Hz (sim: generated; all: drop detection)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--coding", args->coding, "RGB8 (three sensors) | RAW16 | MONO16 (two)")
      ->capture_default_str();
  cmd->add_option("--timeout", args->timeout_s, "seconds to wait for one frame before giving up")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--sim-drop-rate", args->drop_rate, "sim: share of frames lost")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--sim-corrupt-rate", args->corrupt_rate, "sim: share of frames corrupt")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--record", args->record,
                  "also write the frames to DIR (frames.txt + frames/), for replay:DIR");
  cmd->callback([args, &ctx] { ctx.exit_code = run_camera(*args); });
}

}  // namespace lineloc::tools
