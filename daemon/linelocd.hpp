// linelocd's core: the threads of DESIGN.md §2 wired to the drivers and the localizer. The main thread
// creates it from a validated DaemonConfig, starts it, and supervises it (signals, sd_notify, watchdog); the
// server thread calls it as a PoseService.
//
//   odometry thread (CAN driver) --OdometryIncrement--> [odometry] --> pose thread --POSE--> server thread
//   acquisition --SweepRequest--> pan-tilt thread --CaptureRequest--> camera thread --CapturedView-->
//   acquisition acquisition --ScanJob--> localization thread --PoseUpdate--> pose thread (replay profile: the
//   replay thread stands in for the three driver threads and the acquisition)
//
// Thread context: create/start/stop on the main thread; the PoseService methods on the server thread;
// status() on any thread. Every thread beats its heartbeat at least every 250 ms while healthy.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/camera/raw_frame_layout.hpp"
#include "core/protocol/messages.hpp"
#include "daemon/config/daemon_config.hpp"
#include "daemon/pipeline/channel.hpp"
#include "daemon/pipeline/pipeline_messages.hpp"
#include "daemon/pipeline/rate_meter.hpp"
#include "daemon/pipeline/seqlock.hpp"
#include "daemon/server/live_view.hpp"
#include "daemon/server/pose_service.hpp"
#include "drivers/can_odometry/tick_integrator.hpp"

namespace lineloc {
class Localizer;
class ImageScanBuilder;
class LineMap;
class Executor;
}  // namespace lineloc
namespace lineloc::drivers {
class CameraSource;
class CanOdometryDriver;
}  // namespace lineloc::drivers
namespace lineloc::drivers::biclops {
class BiclopsDriver;
}

namespace lineloc::daemon {

class DaemonDevices;    // the devices of the profile (real or simulated), daemon/devices.hpp
class SessionRecorder;  // daemon/record/session_recorder.hpp
class RealtimeReport;   // daemon/process/realtime.hpp

enum class ThreadId { kOdometry, kPanTilt, kCamera, kAcquisition, kLocalization, kPose, kReplay, kCount };
const char* thread_name(ThreadId id);

struct DaemonCounters {
  std::atomic<uint64_t> scans{0};
  std::atomic<uint64_t> scans_abandoned{0};
  std::atomic<uint64_t> sweeps{0};
  std::atomic<uint64_t> view_retries{0};
  std::atomic<uint64_t> poses_published{0};
  std::atomic<uint64_t> publish_refused{0};
  std::atomic<uint64_t> odometry_increments{0};
  std::atomic<uint64_t> odometry_lost{0};     // increments the odometry channel refused
  std::atomic<uint64_t> odometry_applied{0};  // increments the pose thread took and applied
  std::atomic<int64_t> last_scan_ns{0};
  std::atomic<double> last_scan_duration_s{0};
  std::atomic<bool> converged{false};
};

class Linelocd final : public PoseService {
 public:
  // Loads the map, camera, classifier and stereo options, builds the localizer and opens nothing yet: every
  // configuration error (a bad camera.yaml, a corrupt model) is reported here, before any device starts.
  static Result<std::unique_ptr<Linelocd>> create(const DaemonConfig& config);
  ~Linelocd() override;

  // The threads this profile runs (their heartbeats are registered before start()).
  std::vector<ThreadId> threads() const;
  // Starts the devices and the threads. `publish` receives every POSE (from the pose thread only); `beat` is
  // called by each thread at least every 250 ms (the watchdog's heartbeats); each thread applies its
  // realtime options at its start and adds what the kernel refused to `realtime`; `record` (linelocd
  // --record) writes the run as a session into that new folder.
  Status start(std::function<bool(const protocol::PoseMessage&)> publish, std::function<void(ThreadId)> beat,
               RealtimeReport* realtime = nullptr,
               std::optional<std::filesystem::path> record = std::nullopt);
  // Main thread, before start(): where the localization thread hands its protocol v1.1 live view (PARTICLES,
  // GRID) after each scan and re-initialisation, when a watcher asked for it. Must outlive the threads.
  void set_live_sink(LiveViewSink* sink) { live_sink_ = sink; }
  // Any thread: ask every thread to finish. stop() (main thread) joins them.
  void request_stop() { stop_.store(true, std::memory_order_release); }
  void stop();
  // Like stop(), but gives up waiting after `seconds` (a scan correction cannot be interrupted): false when
  // a thread was still running, which the caller then leaves to process exit.
  bool stop_within(double seconds);
  // True once the run is over by itself (sim: stop_after_scans reached; replay: the session ended).
  // (sim: also when the route itself is over, so a run whose sweeps were abandoned still ends.)
  bool finished() const;

  // PoseService (server thread).
  std::optional<protocol::PoseMessage> latest_pose() const override;
  protocol::StatusMessage status() const override;
  Status set_pose(const protocol::SetPoseRequest& request) override;
  Status global() override;

  const DaemonConfig& config() const { return config_; }
  const DaemonCounters& counters() const { return counters_; }
  // One line of driver states for sd_notify STATUS=.
  std::string status_line() const;
  // Main thread, after stop(): completes the recording; ok when there is none.
  Status finish_recording();
  // The start the localizer was given (warm start, config, sim); for the recording's session.yaml.
  const std::optional<InitialPose>& start_pose() const { return start_pose_; }
  // Main thread, before start(): start from this pose instead (a warm start from the saved state).
  void set_start_pose(const InitialPose& pose) { start_pose_ = pose; }

  // Notes for STATUS (realtime refusals, warm start, ...); main thread before start, or the thread itself.
  void add_note(std::string note);

 private:
  explicit Linelocd(const DaemonConfig& config);

  void odometry_thread();
  void pantilt_thread();
  void camera_thread();
  void acquisition_thread();
  void localization_thread();
  void pose_thread();
  void replay_thread();
  void spawn(ThreadId id, void (Linelocd::*body)());
  // Localization thread: samples the particles and renders the local grid of `scan` (none after a reset) for
  // the live view, only as far as a watcher asked (nothing at all when none did).
  void publish_live_view(const OmniScan* scan, const PoseUpdate& update);
  const RealtimeOptions& realtime_options(ThreadId id) const;
  void beat(ThreadId id) const {
    if (beat_) beat_(id);
  }
  bool stopping() const { return stop_.load(std::memory_order_acquire); }

  DaemonConfig config_;
  std::unique_ptr<LineMap> map_;
  std::unique_ptr<Executor> executor_;
  std::unique_ptr<Localizer> localizer_;
  std::unique_ptr<ImageScanBuilder> scan_builder_;
  std::unique_ptr<DaemonDevices> devices_;
  std::unique_ptr<SessionRecorder> recorder_;
  std::optional<InitialPose> start_pose_;
  RawFrameLayout frame_layout_;  // what the camera sends (from camera.yaml)

  Channel<drivers::OdometryIncrement, 1024> odometry_{"odometry"};
  Channel<SweepRequest, 4> sweep_requests_{"sweep_requests"};
  Channel<SweepDone, 4> sweep_done_{"sweep_done"};
  Channel<CaptureRequest, 8> capture_requests_{"capture_requests"};
  Channel<CaptureDone, 8> capture_done_{"capture_done"};
  Channel<CapturedView, 16> views_{"views"};
  Channel<ScanJob, 4> scans_{"scans"};
  Channel<LocalizerCommand, 8> commands_{"commands"};
  Channel<PoseUpdate, 8> updates_{"pose_updates"};

  SeqLock<protocol::PoseMessage> latest_;
  SeqLock<MotionState> motion_;
  std::function<bool(const protocol::PoseMessage&)> publish_;
  LiveViewSink* live_sink_ = nullptr;
  std::function<void(ThreadId)> beat_;
  RealtimeReport* realtime_ = nullptr;
  std::atomic<int> running_threads_{0};
  std::vector<std::thread> threads_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> finished_{false};
  std::atomic<bool> started_{false};
  DaemonCounters counters_;
  // STATUS's per-driver rate_hz (camera, pantilt, odometry), sampled whenever STATUS is made.
  mutable std::mutex rates_mutex_;
  mutable std::array<RateMeter, 3> driver_rates_;
  mutable std::mutex notes_mutex_;
  std::vector<std::string> notes_;
};

}  // namespace lineloc::daemon
