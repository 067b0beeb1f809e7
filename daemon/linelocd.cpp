#include "daemon/linelocd.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <ctime>

#include "core/camera/camera_description.hpp"
#include "core/classifier/building_classifier.hpp"
#include "core/common/executor.hpp"
#include "core/map/map_yaml.hpp"
#include "core/mcl/localizer.hpp"
#include "core/scan/image_scan_builder.hpp"
#include "core/stereo/stereo_options_yaml.hpp"
#include "daemon/devices.hpp"
#include "daemon/pipeline/daemon_clock.hpp"
#include "daemon/process/realtime.hpp"
#include "daemon/record/session_recorder.hpp"
#include "daemon/sim_world.hpp"
#include "drivers/common/health.hpp"
#include "drivers/sim/sim_robot.hpp"

namespace lineloc::daemon {

const char* thread_name(ThreadId id) {
  switch (id) {
    case ThreadId::kOdometry:
      return "odometry";
    case ThreadId::kPanTilt:
      return "pantilt";
    case ThreadId::kCamera:
      return "camera";
    case ThreadId::kAcquisition:
      return "acquisition";
    case ThreadId::kLocalization:
      return "localization";
    case ThreadId::kPose:
      return "pose";
    case ThreadId::kReplay:
      return "replay";
    case ThreadId::kCount:
      break;
  }
  return "?";
}

Linelocd::Linelocd(const DaemonConfig& config) : config_(config) {}

Linelocd::~Linelocd() { stop(); }

Result<std::unique_ptr<Linelocd>> Linelocd::create(const DaemonConfig& config) {
  std::unique_ptr<Linelocd> d(new Linelocd(config));
  auto map = load_map(config.localization.map);
  if (!map.ok()) return map.error();
  d->map_ = std::make_unique<LineMap>(std::move(*map));
  // Correction and stereo are data-parallel through OpenCV's pool (DESIGN.md §1: core takes an executor).
  d->executor_ = std::make_unique<OpenCvExecutor>();
  auto localizer =
      Localizer::create(*d->map_, config.localization.options, config.localization.seed, *d->executor_);
  if (!localizer.ok()) return Error{config.localization.map.string() + ": " + localizer.error().message};
  d->localizer_ = std::move(*localizer);

  const bool image_path = config.profile != "replay" || !config.camera.description.empty();
  if (image_path && !config.camera.description.empty()) {
    auto camera = read_camera_description(config.camera.description);
    if (!camera.ok()) return camera.error();
    ImageScanOptions options;
    if (!config.camera.stereo.empty()) {
      auto stereo = load_stereo_options(config.camera.stereo);
      if (!stereo.ok()) return stereo.error();
      options.stereo = *stereo;
    }
    std::shared_ptr<const BuildingClassifier> classifier;
    if (!config.camera.classifier.empty()) {
      auto c = BuildingClassifier::load(config.camera.classifier);
      if (!c.ok()) return c.error();
      classifier = std::make_shared<const BuildingClassifier>(std::move(*c));
    }
    auto sensors = sensor_map_for(*camera, ColourCoding::kRgb8);
    if (!sensors.ok()) return Error{config.camera.description.string() + ": " + sensors.error().message};
    // Format7 mode 3 at the calibration's resolution, RGB8: all three sensors (DESIGN.md §3).
    d->frame_layout_ =
        RawFrameLayout{ColourCoding::kRgb8, camera->image_size.width, camera->image_size.height, *sensors};
    auto builder = ImageScanBuilder::create(*camera, options, classifier);
    if (!builder.ok()) return Error{config.camera.description.string() + ": " + builder.error().message};
    d->scan_builder_ = std::move(*builder);
  }
  return d;
}

std::vector<ThreadId> Linelocd::threads() const {
  if (config_.profile == "replay") return {ThreadId::kPose, ThreadId::kLocalization, ThreadId::kReplay};
  return {ThreadId::kPose,   ThreadId::kLocalization, ThreadId::kOdometry,
          ThreadId::kCamera, ThreadId::kPanTilt,      ThreadId::kAcquisition};
}

Status Linelocd::start(std::function<bool(const protocol::PoseMessage&)> publish,
                       std::function<void(ThreadId)> beat, RealtimeReport* realtime,
                       std::optional<std::filesystem::path> record) {
  if (started_.exchange(true)) return Error{"linelocd: already started"};
  // spdlog's registry is created on first use; create it here, before the threads that log race to it.
  spdlog::default_logger();
  publish_ = std::move(publish);
  beat_ = std::move(beat);
  realtime_ = realtime;
  if (config_.profile != "replay") {
    auto devices = DaemonDevices::create(config_);
    if (!devices.ok()) return devices.error();
    devices_ = std::move(*devices);
    if (!start_pose_) start_pose_ = devices_->profile_start();
    if (SimWorld* sim = devices_->sim()) {
      // The simulated world is the truth; the localizer gets the map as drawn, errors and all.
      map_ = std::make_unique<LineMap>(sim->localizer_map());
      auto localizer =
          Localizer::create(*map_, config_.localization.options, config_.localization.seed, *executor_);
      if (!localizer.ok()) return Error{"sim: " + localizer.error().message};
      localizer_ = std::move(*localizer);
    }
  }
  if (!start_pose_) start_pose_ = config_.localization.initial_pose;
  if (record) {
    if (!devices_) return Error{"--record: the replay profile plays a session; record with hardware or sim"};
    auto recorder =
        SessionRecorder::open(*record, config_.localization.map, config_.camera.description, start_pose_);
    if (!recorder.ok()) return recorder.error();
    recorder_ = std::move(*recorder);
  }
  localizer_->reset(start_pose_);
  for (ThreadId id : threads()) {
    switch (id) {
      case ThreadId::kPose:
        spawn(id, &Linelocd::pose_thread);
        break;
      case ThreadId::kLocalization:
        spawn(id, &Linelocd::localization_thread);
        break;
      case ThreadId::kReplay:
        spawn(id, &Linelocd::replay_thread);
        break;
      case ThreadId::kOdometry:
        spawn(id, &Linelocd::odometry_thread);
        break;
      case ThreadId::kCamera:
        spawn(id, &Linelocd::camera_thread);
        break;
      case ThreadId::kPanTilt:
        spawn(id, &Linelocd::pantilt_thread);
        break;
      case ThreadId::kAcquisition:
        spawn(id, &Linelocd::acquisition_thread);
        break;
      case ThreadId::kCount:
        break;
    }
  }
  return ok_status();
}

const RealtimeOptions& Linelocd::realtime_options(ThreadId id) const {
  const RealtimeConfig& r = config_.realtime;
  switch (id) {
    case ThreadId::kOdometry:
      return r.odometry;
    case ThreadId::kPanTilt:
      return r.pantilt;
    case ThreadId::kCamera:
      return r.camera;
    case ThreadId::kAcquisition:
      return r.acquisition;
    case ThreadId::kLocalization:
      return r.localization;
    case ThreadId::kPose:
      return r.pose;
    default:
      return r.localization;
  }
}

void Linelocd::spawn(ThreadId id, void (Linelocd::*body)()) {
  running_threads_.fetch_add(1);
  threads_.emplace_back([this, id, body] {
    const auto notes = apply_thread_options(thread_name(id), realtime_options(id));
    if (realtime_) realtime_->add(notes);
    (this->*body)();
    running_threads_.fetch_sub(1, std::memory_order_acq_rel);
  });
}

void Linelocd::stop() { (void)stop_within(1e9); }

bool Linelocd::stop_within(double seconds) {
  request_stop();
  if (devices_) devices_->pantilt().cancel();  // a move in progress gives up soon
  const int64_t deadline = drivers::monotonic_ns() + static_cast<int64_t>(seconds * 1e9);
  while (running_threads_.load(std::memory_order_acquire) > 0 && drivers::monotonic_ns() < deadline) {
    drivers::sleep_for_s(0.005);
  }
  if (running_threads_.load(std::memory_order_acquire) > 0) return false;
  for (auto& t : threads_) {
    if (t.joinable()) t.join();
  }
  threads_.clear();
  if (devices_) devices_->stop_sim();
  return true;
}

bool Linelocd::finished() const {
  if (finished_.load(std::memory_order_acquire)) return true;
  if (config_.sim && devices_ && devices_->sim() && config_.sim->stop_after_scans > 0) {
    // The robot stopped at the end of its route: give the last sweep and correction time to finish.
    const int64_t grace_ns = static_cast<int64_t>((config_.sim->stand_time + 30.0) * 1e9);
    return devices_->sim()->robot().finished(drivers::monotonic_ns() - grace_ns);
  }
  return false;
}

Status Linelocd::finish_recording() { return recorder_ ? recorder_->finish() : ok_status(); }

std::optional<protocol::PoseMessage> Linelocd::latest_pose() const {
  protocol::PoseMessage m;
  if (!latest_.load(m)) return std::nullopt;
  return m;
}

namespace {

protocol::DriverStatus driver_status(const char* name, const char* kind, drivers::Health health,
                                     const drivers::DriverCounters& c, int64_t now_ns) {
  protocol::DriverStatus d;
  d.name = name;
  d.kind = kind;
  d.state = drivers::to_string(health);
  const auto s = c.snapshot();
  d.frames = s.frames;
  d.errors = s.errors;
  d.retries = s.retries;
  d.drops = s.drops;
  d.reconnects = s.reconnects;
  d.last_data_age_s = s.last_data_age_s(now_ns);
  return d;
}

}  // namespace

protocol::StatusMessage Linelocd::status() const {
  protocol::StatusMessage m;
  const int64_t now = drivers::monotonic_ns();
  m.t = unix_now();
  m.t_mono = 1e-9 * static_cast<double>(now);
  m.profile = config_.profile;
  if (devices_) {
    const auto& cam = devices_->camera();
    m.drivers.push_back(driver_status("camera", cam.kind(), cam.health(), cam.stats().driver, now));
    const auto& ptu = devices_->pantilt();
    m.drivers.push_back(driver_status("pantilt", "serial", ptu.health(), ptu.counters(), now));
    const auto& odo = devices_->odometry();
    const bool unix_bus = devices_->odometry_config().interface.rfind("unix:", 0) == 0;
    m.drivers.push_back(
        driver_status("odometry", unix_bus ? "unix" : "can", odo.health(now), odo.counters(), now));
    std::lock_guard<std::mutex> lock(rates_mutex_);
    for (std::size_t i = 0; i < m.drivers.size() && i < driver_rates_.size(); ++i) {
      m.drivers[i].rate_hz = driver_rates_[i].update(now, m.drivers[i].frames);
    }
  }
  m.queues = {
      odometry_.status(),     sweep_requests_.status(), sweep_done_.status(), capture_requests_.status(),
      capture_done_.status(), views_.status(),          scans_.status(),      commands_.status(),
      updates_.status()};
  m.pipeline.odometry_increments = counters_.odometry_increments.load();
  m.pipeline.odometry_applied = counters_.odometry_applied.load();
  m.pipeline.odometry_lost = counters_.odometry_lost.load();
  m.pipeline.sweeps = counters_.sweeps.load();
  m.pipeline.view_retries = counters_.view_retries.load();
  m.pipeline.poses_published = counters_.poses_published.load();
  m.pipeline.publish_refused = counters_.publish_refused.load();
  m.scans = counters_.scans.load();
  m.scans_abandoned = counters_.scans_abandoned.load();
  m.last_scan_duration_s = counters_.last_scan_duration_s.load();
  m.converged = counters_.converged.load();
  bool degraded = false;
  for (const auto& d : m.drivers) degraded = degraded || d.state != "ok";
  m.state = !started_.load() ? "starting" : degraded ? "degraded" : "ok";
  {
    std::lock_guard<std::mutex> lock(notes_mutex_);
    m.notes = notes_;
  }
  return m;
}

std::string Linelocd::status_line() const {
  const auto s = status();
  std::string line = s.state;
  for (const auto& d : s.drivers) line += " " + d.name + "=" + d.state;
  line += " scans=" + std::to_string(s.scans);
  line += s.converged ? " converged" : " searching";
  return line;
}

void Linelocd::add_note(std::string note) {
  std::lock_guard<std::mutex> lock(notes_mutex_);
  notes_.push_back(std::move(note));
}

Status Linelocd::set_pose(const protocol::SetPoseRequest& r) {
  if (!std::isfinite(r.x) || !std::isfinite(r.y) || !(r.sigma_xy > 0)) {
    return Error{"set_pose: x, y must be finite and sigma_xy positive"};
  }
  const auto box = map_->extent();
  const double margin = 100.0;
  if (r.x < box.min.x() - margin || r.x > box.max.x() + margin || r.y < box.min.y() - margin ||
      r.y > box.max.y() + margin) {
    return Error{"set_pose: (" + std::to_string(r.x) + ", " + std::to_string(r.y) +
                 ") is more than 100 m outside the map"};
  }
  LocalizerCommand c;
  InitialPose p;
  p.x = r.x;
  p.y = r.y;
  p.sigma_xy = r.sigma_xy;
  if (r.theta) {
    p.theta = *r.theta;
    p.sigma_theta = r.sigma_theta;
  }
  c.pose = p;
  if (!commands_.push(std::move(c)))
    return Error{"set_pose: the localizer is busy (command queue full), retry"};
  return ok_status();
}

Status Linelocd::global() {
  LocalizerCommand c;
  c.global = true;
  if (!commands_.push(std::move(c)))
    return Error{"global: the localizer is busy (command queue full), retry"};
  return ok_status();
}

}  // namespace lineloc::daemon
