// The Biclops pan-tilt head: lifecycle (configure, start, stop), host-driven homing, absolute moves in
// degrees inside soft limits with motion-complete detection and a settle time, actual-position readback and
// the six-stop sweep (DESIGN.md §3). No motion is accepted before homing succeeds: the encoders read 0
// wherever the head was at power-on. Thread context: one thread drives it; health(), lifecycle() and
// counters() may be read from any thread. Nothing throws; moves and readbacks do not allocate unless they
// fail.
#pragma once

#include <array>
#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include "core/common/result.hpp"
#include "drivers/biclops/biclops_link.hpp"
#include "drivers/biclops/units.hpp"
#include "drivers/common/health.hpp"

namespace lineloc::drivers::biclops {

struct BiclopsOptions {
  LinkOptions link;
  SoftLimits limits;
  double velocity_deg_s = 90;
  double acceleration_deg_s2 = 360;
  double homing_velocity_deg_s = 45;
  double settle_s = 0.25;         // after MotionComplete, before the position counts (camera shake)
  double poll_interval_s = 0.02;  // GetEventStatus period while waiting for motion
  double motion_timeout_s = 20;   // covers the longest move plus a reconnect
  double position_tolerance_deg = 0.5;
  int move_attempts = 3;  // a move that ends off target (e.g. a reply garbled into "done") is redone
  double sweep_tilt_deg = 20;
};

Status check_options(const BiclopsOptions& o);

// The sweep's pan stops, 60 deg apart over 360 deg, in travel order inside +-180 deg.
constexpr std::array<double, 6> kSweepPansDeg{-120, -60, 0, 60, 120, 180};

struct HomingResult {
  std::array<int32_t, kAxisCount> home_counts{};  // encoder reading of the home edge before re-zeroing
  PanTilt position;
};

class BiclopsDriver {
 public:
  BiclopsDriver() = default;
  BiclopsDriver(const BiclopsDriver&) = delete;
  BiclopsDriver& operator=(const BiclopsDriver&) = delete;
  ~BiclopsDriver() { stop(); }

  Status configure(const BiclopsOptions& options);
  // Opens the port, reads the version, sets motor and profile parameters on both axes.
  Status start();
  // Closes the port. Call it from the driving thread; from elsewhere call cancel() first and let the
  // driving thread return.
  void stop();
  // Makes a running request, move or reconnect on the driving thread give up soon (any thread).
  void cancel() {
    if (link_) link_->cancel();
  }
  // Close and reopen the port now instead of waiting for a timeout: at the next request, or at once if the
  // link is waiting out a reconnect backoff; counted in counters().reconnects (any thread, after configure();
  // e.g. the USB hotplug monitor when the adapter arrives).
  void request_reconnect() {
    if (link_) link_->request_reconnect();
  }
  // Health reads kDown until a request succeeds again (any thread, after configure(); the adapter left).
  void mark_down() {
    if (link_) link_->mark_down();
  }

  Result<HomingResult> home();
  // Moves both axes to `target` and returns the actual position after settling.
  Result<PanTilt> move_to(PanTilt target);
  Result<PanTilt> position();
  // Tilt sweep_tilt_deg, then each pan of kSweepPansDeg; `at_stop(i, actual)` runs once the head has settled
  // at stop i (that is where the camera captures).
  using StopCallback = std::function<void(int stop, const PanTilt& actual)>;
  Result<std::array<PanTilt, 6>> sweep(const StopCallback& at_stop = {});

  Lifecycle lifecycle() const { return lifecycle_.load(); }
  Health health() const { return link_ ? link_->health() : Health::kDown; }
  const DriverCounters& counters() const;
  int64_t last_reconnect_ns() const { return link_ ? link_->last_reconnect_ns() : 0; }
  bool homed() const { return homed_; }
  uint32_t version() const { return version_; }
  std::string health_json(int64_t now_ns) const;

 private:
  Status require_running() const;
  Result<Reply> req(Axis axis, Opcode op, std::span<const uint16_t> words = {});
  Status set32(Axis axis, Opcode op, int32_t value);
  Status set16(Axis axis, Opcode op, uint16_t value);
  Status set_profile(Axis axis, double velocity_deg_s);
  Result<int32_t> actual_counts(Axis axis);
  Result<int32_t> stable_counts(Axis axis);
  // Polls GetEventStatus on the axes in `mask` until each shows one of `bits`; returns the last status words.
  // Polls the axes in `mask` until each shows one of `bits`. A limit or motion error fails the wait unless
  // the same event word also holds one of `despite` (homing: the edge was latched before the axis ran on into
  // its limit while slow, retried replies kept the host from stopping it).
  Result<std::array<uint16_t, kAxisCount>> wait_events(uint16_t mask, uint16_t bits, uint16_t despite = 0);
  Result<PanTilt> move_once(const std::array<int32_t, kAxisCount>& counts);
  Status move_axis_and_wait(Axis axis, int32_t counts);
  // Moves toward `toward_counts` with the capture armed; the latched count at the home edge.
  Result<int32_t> capture_edge(Axis axis, int32_t toward_counts);
  Result<int32_t> home_axis(Axis axis);
  Status zero_at(Axis axis, int32_t home_counts);

  BiclopsOptions o_;
  std::optional<BiclopsLink> link_;
  std::atomic<Lifecycle> lifecycle_{Lifecycle::kUnconfigured};
  bool homed_ = false;
  uint32_t version_ = 0;
  DriverCounters no_counters_;  // reported before configure()
};

}  // namespace lineloc::drivers::biclops
