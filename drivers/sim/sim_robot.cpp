#include "drivers/sim/sim_robot.hpp"

#include <time.h>

#include <cmath>
#include <limits>
#include <system_error>

#include "core/map/map_yaml.hpp"
#include "drivers/sim/route_tick_source.hpp"

namespace lineloc::drivers::sim {
namespace {

constexpr int64_t kStepNs = 10'000'000;  // lineloc::sim::kSimStep
static_assert(lineloc::sim::kSimStep == 0.01, "the bus and the truth step at 100 Hz");

int64_t clock_ns(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// CLOCK_REALTIME - CLOCK_MONOTONIC from the tightest of a few bracketed reads.
int64_t sample_unix_offset_ns() {
  int64_t best_width = std::numeric_limits<int64_t>::max(), offset = 0;
  for (int i = 0; i < 5; ++i) {
    const int64_t m0 = clock_ns(CLOCK_MONOTONIC);
    const int64_t r = clock_ns(CLOCK_REALTIME);
    const int64_t m1 = clock_ns(CLOCK_MONOTONIC);
    if (m1 - m0 < best_width) {
      best_width = m1 - m0;
      offset = r - (m0 + (m1 - m0) / 2);
    }
  }
  return offset;
}

lineloc::sim::SimOptions session_options(const SimRobotOptions& o) {
  lineloc::sim::SimOptions s;
  s.seed = o.seed;
  s.world.trees.enabled = o.trees;
  s.map_errors = o.map_error_options;
  s.drive.scans = o.scans;
  s.drive.scan_spacing = o.scan_spacing;
  s.drive.stand_time = o.stand_time;
  s.initial_sigma = o.initial_sigma;
  return s;
}

}  // namespace

Result<std::unique_ptr<SimRobot>> SimRobot::start(const SimRobotOptions& options) {
  if (Status s = check_sim_robot_options(options); !s) return s.error();
  LineMap source;
  if (options.map_file) {
    auto map = load_map(*options.map_file);
    if (!map) return Error{"simulated robot: " + map.error().message};
    source = std::move(*map);
  } else {
    source = *options.map;
  }
  auto session = lineloc::sim::plan_session(source, session_options(options));
  if (!session) return Error{"simulated robot: " + session.error().message};
  if (!options.map_errors) {
    session->localizer_map = source;
    session->map_errors = {};
  }

  // The clock starts now, after the (slow) planning: the robot stands at its first stop from here on.
  std::unique_ptr<SimRobot> robot(new SimRobot(options, std::move(*session), clock_ns(CLOCK_MONOTONIC)));
  robot->head_ = std::make_shared<BiclopsSim>(options.biclops);
  if (Status s = robot->head_->start(); !s) return Error{"simulated robot: pan-tilt: " + s.error().message};

  SimCanBusOptions bus;
  bus.socket_path = options.can_socket_path;
  bus.rate_hz = 1.0 / lineloc::sim::kSimStep;
  bus.drop_probability = options.can_drop_probability;
  bus.seed = options.seed;
  bus.epoch_ns = robot->epoch_ns();
  auto started =
      SimCanBus::start(bus, std::make_unique<RouteTickSource>(robot->session_.run, robot->odometry_config()));
  if (!started) {
    robot->head_->stop();
    return Error{"simulated robot: CAN bus: " + started.error().message};
  }
  robot->bus_ = std::move(*started);
  return robot;
}

SimRobot::SimRobot(SimRobotOptions options, lineloc::sim::SimulatedSession session, int64_t epoch_ns)
    : options_(std::move(options)),
      session_(std::move(session)),
      world_(std::make_shared<const lineloc::sim::World>(std::move(session_.world))),
      timeline_(epoch_ns, kStepNs, session_.run.start, session_.run.true_steps),
      unix_offset_ns_(sample_unix_offset_ns()) {
  const double half = 0.5 * options_.stand_time;
  for (const lineloc::sim::ScanStop& s : session_.run.scans) {
    const int64_t k = std::llround((s.t - session_.run.t0) / lineloc::sim::kSimStep);
    const auto half_steps = std::llround(half / lineloc::sim::kSimStep);
    stops_.push_back({timeline_.time_of_step(k - half_steps), timeline_.time_of_step(k),
                      timeline_.time_of_step(k + half_steps), s.true_pose});
  }
}

void SimRobot::stop() {
  if (bus_) bus_->stop();
  if (head_) head_->stop();
}

CanOdometryConfig SimRobot::odometry_config() const {
  CanOdometryConfig c = options_.odometry;
  c.interface = "unix:" + options_.can_socket_path;
  return c;
}

Result<CameraConfig> SimRobot::camera_config(double rate_hz) const {
  if (!options_.camera) return Error{"simulated robot: no camera description given"};
  auto sensors = sensor_map_for(*options_.camera, ColourCoding::kRgb8);
  if (!sensors) return Error{"simulated robot: camera: " + sensors.error().message};
  CameraConfig c;
  c.layout.coding = ColourCoding::kRgb8;
  c.layout.width = options_.camera->image_size.width;
  c.layout.height = options_.camera->image_size.height;
  c.layout.sensors = *sensors;
  c.rate_hz = rate_hz;
  return c;
}

Result<std::unique_ptr<RenderedCameraSource>> SimRobot::make_camera() const {
  if (!options_.camera) return Error{"simulated robot: make_camera needs a camera description"};
  RenderedCameraOptions o;
  o.world = world_;
  o.camera = *options_.camera;
  o.render = options_.render;
  o.seed = options_.seed;
  // Copies, not `this`: the camera may outlive the robot.
  o.true_pose = [timeline = timeline_](int64_t t) { return timeline.pose_at(t); };
  o.true_head = [head = head_](int64_t) {
    const BiclopsSimStats s = head->stats();
    return HeadAngles{deg2rad(s.pan_true_deg), deg2rad(s.tilt_true_deg)};
  };
  if (Status s = check_rendered_camera_options(o); !s) return s.error();
  return std::make_unique<RenderedCameraSource>(std::move(o));
}

Status SimRobot::write_ground_truth(const std::filesystem::path& path) const {
  std::vector<StampedPose> poses;
  for (int64_t k = 0; k <= timeline_.steps(); k += lineloc::sim::kStepsPerSample) {
    poses.push_back({unix_seconds(timeline_.time_of_step(k)), timeline_.pose_after_steps(k)});
  }
  // write_tum writes in place; a temporary beside the target renamed over it keeps the file whole.
  const std::filesystem::path tmp = path.string() + ".tmp";
  if (Status s = write_tum(tmp, poses); !s) return s;
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    return Error{path.string() + ": cannot write the ground truth: " + why};
  }
  return ok_status();
}

}  // namespace lineloc::drivers::sim
