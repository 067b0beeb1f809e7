#include "drivers/can_odometry/can_odometry_driver.hpp"

#include <poll.h>

#include <algorithm>
#include <nlohmann/json.hpp>

namespace lineloc::drivers {
namespace {

constexpr int kBatch = 256;                           // frames per spin_once before returning
constexpr int64_t kControllerHoldNs = 1'000'000'000;  // a controller problem degrades health this long

int ms_until(int64_t from_ns, int64_t to_ns) {
  return static_cast<int>(std::max<int64_t>(0, (to_ns - from_ns + 999'999) / 1'000'000));
}

}  // namespace

Status CanOdometryDriver::configure(const CanOdometryConfig& config, OdometrySink sink,
                                    ReconnectBackoff backoff) {
  if (lifecycle() == Lifecycle::kRunning) return Error{"can odometry: configure while running; stop first"};
  if (Status s = check_config(config); !s) return s;
  if (!sink) return Error{"can odometry: no sink for the odometry increments"};
  if (backoff.initial_ns <= 0 || backoff.max_ns < backoff.initial_ns) {
    return Error{"can odometry: the reconnect backoff must be > 0 and max >= initial"};
  }
  config_ = config;
  sink_ = std::move(sink);
  backoff_ = backoff;
  bus_health_.set_limits(static_cast<int64_t>(config.timeout * 1e9), kControllerHoldNs);
  integrator_ = TickIntegrator(config);
  lifecycle_.store(Lifecycle::kConfigured, std::memory_order_relaxed);
  return ok_status();
}

Status CanOdometryDriver::start() {
  if (lifecycle() == Lifecycle::kUnconfigured) return Error{"can odometry: start before configure"};
  if (lifecycle() == Lifecycle::kRunning) return ok_status();
  const uint32_t id = config_.layout.frame_id;
  reconnect_requested_.store(false);  // a fresh open is the reconnect any earlier event asked for
  if (Status s = channel_.open(config_.interface, &id, 1); !s) {
    last_error_ = s.error().message;
    return s;
  }
  kernel_drops_seen_ = channel_.kernel_drops();
  retry_delay_ns_ = backoff_.initial_ns;
  bus_health_.on_link_up(monotonic_ns());
  lifecycle_.store(Lifecycle::kRunning, std::memory_order_relaxed);
  return ok_status();
}

void CanOdometryDriver::stop() {
  channel_.close();
  bus_health_.on_link_down();
  if (lifecycle() != Lifecycle::kUnconfigured)
    lifecycle_.store(Lifecycle::kStopped, std::memory_order_relaxed);
}

int CanOdometryDriver::spin_once(int timeout_ms) {
  if (lifecycle() != Lifecycle::kRunning) return 0;
  if (reconnect_requested_.exchange(false, std::memory_order_acq_rel)) {
    if (channel_.is_open()) {
      channel_.close();
      bus_health_.on_link_down();
    }
    retry_delay_ns_ = backoff_.initial_ns;
    next_retry_ns_ = 0;  // reopen below, now
  }
  int delivered = 0;
  if (!channel_.is_open()) {
    const int64_t now = monotonic_ns();
    if (now < next_retry_ns_) {
      // Sleep until the retry is due, but never longer than asked.
      poll(nullptr, 0, std::min(timeout_ms, ms_until(now, next_retry_ns_)));
      return 0;
    }
    try_reconnect(now);
    if (!channel_.is_open()) return 0;
  }
  can_frame frame;
  int64_t t_ns = 0;
  for (int i = 0; i < kBatch; ++i) {
    const ReceiveStatus st = channel_.receive(frame, t_ns, i == 0 ? timeout_ms : 0);
    if (st == ReceiveStatus::kTimeout) break;
    if (st == ReceiveStatus::kDown) {
      link_lost(monotonic_ns());
      break;
    }
    if (st == ReceiveStatus::kBadDatagram) {
      counters_.errors.fetch_add(1, std::memory_order_relaxed);
      continue;
    }
    handle_frame(frame, t_ns, delivered);
  }
  if (const uint64_t drops = channel_.kernel_drops(); drops != kernel_drops_seen_) {
    counters_.drops.fetch_add(drops - kernel_drops_seen_, std::memory_order_relaxed);
    kernel_drops_seen_ = drops;
  }
  return delivered;
}

void CanOdometryDriver::handle_frame(const can_frame& frame, int64_t t_ns, int& delivered) {
  TickCounts counts;
  switch (decode_ticks(config_.layout, frame, counts)) {
    case DecodeStatus::kOk:
      break;
    case DecodeStatus::kErrorFrame:
      bus_health_.on_error_frame(decode_error_frame(frame), t_ns);
      counters_.errors.fetch_add(1, std::memory_order_relaxed);
      return;
    case DecodeStatus::kShortFrame:  // our id with too little payload: a misconfigured layout or device
      counters_.errors.fetch_add(1, std::memory_order_relaxed);
      return;
    case DecodeStatus::kWrongId:
    case DecodeStatus::kRemoteFrame:
      ignored_.fetch_add(1, std::memory_order_relaxed);
      return;
  }
  bus_health_.on_data(t_ns);
  counters_.note_data(t_ns);
  OdometryIncrement inc;
  if (!integrator_.update(counts, t_ns, inc)) return;  // the first frame is the reference
  if (sink_(inc)) {
    ++delivered;
  } else {
    counters_.drops.fetch_add(1, std::memory_order_relaxed);
  }
}

void CanOdometryDriver::link_lost(int64_t now_ns) {
  channel_.close();
  bus_health_.on_link_down();
  counters_.errors.fetch_add(1, std::memory_order_relaxed);
  next_retry_ns_ = now_ns + retry_delay_ns_;
}

void CanOdometryDriver::try_reconnect(int64_t now_ns) {
  const uint32_t id = config_.layout.frame_id;
  if (Status s = channel_.open(config_.interface, &id, 1); !s) {
    last_error_ = s.error().message;
    retry_delay_ns_ = std::min(retry_delay_ns_ * 2, backoff_.max_ns);
    next_retry_ns_ = now_ns + retry_delay_ns_;
    return;
  }
  // The counters are cumulative, so the integrator keeps its reference: the first frame after the gap
  // carries the whole travel (as long as the wheels turned less than half the counter range).
  kernel_drops_seen_ = channel_.kernel_drops();
  retry_delay_ns_ = backoff_.initial_ns;
  counters_.reconnects.fetch_add(1, std::memory_order_relaxed);
  bus_health_.on_link_up(now_ns);
}

Health CanOdometryDriver::health(int64_t now_ns) const {
  if (lifecycle() != Lifecycle::kRunning) return Health::kDown;
  return bus_health_.health(now_ns);
}

CanBusCounters CanOdometryDriver::bus_counters() const { return bus_health_.counters(); }

std::string CanOdometryDriver::health_json(int64_t now_ns) const {
  nlohmann::json j = nlohmann::json::parse(
      drivers::health_json("can_odometry", lifecycle(), health(now_ns), counters_, now_ns));
  const CanBusCounters bus = bus_counters();
  j["error_frames"] = bus.error_frames;
  j["bus_off"] = bus.bus_off;
  j["restarts"] = bus.restarts;
  j["controller_problems"] = bus.controller_problems;
  j["ignored_frames"] = ignored_.load(std::memory_order_relaxed);
  return j.dump();
}

}  // namespace lineloc::drivers
