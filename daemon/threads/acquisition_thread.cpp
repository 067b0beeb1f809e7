// The acquisition thread: the state machine of DESIGN.md §2 / issue 5. It waits until odometry says the robot
// has stood still for acquisition.stopped_for (and has travelled acquisition.min_travel since the last scan),
// asks the pan-tilt thread for a sweep, collects the six views from the camera thread, runs stereo and the
// classifier on them (off the driver threads), and hands the OmniScan to the localization thread. A sweep
// that fails, or during which the robot moved, is abandoned, counted and reported; it is tried again while
// the robot still stands (so a head that hung up resumes its sweeps once it is back).
#include <spdlog/spdlog.h>

#include <array>
#include <cmath>
#include <ctime>

#include "core/common/executor.hpp"
#include "core/scan/image_scan_builder.hpp"
#include "daemon/linelocd.hpp"
#include "daemon/pipeline/daemon_clock.hpp"
#include "daemon/record/session_recorder.hpp"
#include "drivers/common/health.hpp"

namespace lineloc::daemon {

namespace {

constexpr int kViews = 6;

double mono_s() { return 1e-9 * static_cast<double>(drivers::monotonic_ns()); }

}  // namespace

void Linelocd::acquisition_thread() {
  uint64_t sweep_id = 0;
  uint64_t scan_id = 0;
  bool scanned_before = false;
  double travelled_at_scan = 0;
  const OpenCvExecutor per_view(1);  // one view per task: six views keep two cores busy
  // Longest a sweep may take: six moves, each bounded by the motion timeout, and six captures.
  const double sweep_budget_s = kViews * (config_.pantilt.options.motion_timeout_s +
                                          config_.camera.frame_timeout * config_.camera.view_attempts) +
                                10.0;
  while (!stopping()) {
    beat(ThreadId::kAcquisition);
    MotionState m;
    const int64_t now = drivers::monotonic_ns();
    const bool have_odometry = motion_.load(m);
    const bool odometry_alive =
        have_odometry && now - m.last_data_ns < static_cast<int64_t>(config_.odometry.timeout * 1e9);
    const bool standing = odometry_alive && now - m.last_motion_ns >=
                                                static_cast<int64_t>(config_.acquisition.stopped_for * 1e9);
    const bool far_enough =
        !scanned_before || m.travelled - travelled_at_scan >= config_.acquisition.min_travel;
    if (!standing || !far_enough) {
      drivers::sleep_for_s(0.05);
      continue;
    }
    ++sweep_id;
    counters_.sweeps.fetch_add(1, std::memory_order_relaxed);
    const int64_t t_start = drivers::monotonic_ns();
    if (!sweep_requests_.push(SweepRequest{sweep_id})) {
      drivers::sleep_for_s(0.1);
      continue;
    }
    std::array<CapturedView, kViews> views;
    int got = 0;
    std::optional<SweepDone> done;
    const double deadline = mono_s() + sweep_budget_s;
    while (!done && !stopping() && mono_s() < deadline) {
      beat(ThreadId::kAcquisition);
      CapturedView v;
      while (views_.pop(v)) {
        if (v.sweep != sweep_id || v.view < 0 || v.view >= kViews) continue;  // a late view of an old sweep
        if (!views[v.view].lease) ++got;
        views[v.view] = std::move(v);
      }
      SweepDone d;
      while (sweep_done_.pop(d)) {
        if (d.sweep == sweep_id) done = d;
      }
      if (!done) {
        views_.wait(100);
      }
    }
    // Views that arrived between the last pop and SweepDone.
    for (CapturedView v; views_.pop(v);) {
      if (v.sweep == sweep_id && v.view >= 0 && v.view < kViews) {
        if (!views[v.view].lease) ++got;
        views[v.view] = std::move(v);
      }
    }
    if (stopping()) break;
    MotionState after;
    motion_.load(after);
    std::string failure;
    if (!done) {
      failure = "the sweep did not finish within " + std::to_string(static_cast<int>(sweep_budget_s)) + " s";
    } else if (!done->ok) {
      failure = done->reason.data();
    } else if (got != kViews) {
      failure = "only " + std::to_string(got) + " of 6 views arrived";
    } else if (std::abs(after.travelled - m.travelled) > config_.acquisition.moved_abort) {
      failure = "the robot moved during the sweep";
    }
    if (!failure.empty()) {
      counters_.scans_abandoned.fetch_add(1, std::memory_order_relaxed);
      spdlog::warn("acquisition: scan abandoned: {}", failure);
      drivers::sleep_for_s(1.0);  // then try again if the robot still stands here
      continue;
    }
    std::array<RawView, kViews> raw;
    for (int i = 0; i < kViews; ++i) {
      const auto& f = views[i].lease.frame();
      raw[i].bytes = f.bytes;
      raw[i].layout = f.layout;
      raw[i].pan = views[i].pan_deg * M_PI / 180.0;
      raw[i].tilt = views[i].tilt_deg * M_PI / 180.0;
    }
    const int64_t t_scan = views[0].lease.frame().timestamp_ns;
    auto scan = scan_builder_->build(raw, unix_at(t_scan), per_view, mono_s);
    if (scan.ok() && recorder_) {
      std::array<RecordedView, kViews> rec;
      for (int i = 0; i < kViews; ++i)
        rec[i] = {&views[i].lease.frame(), views[i].pan_deg, views[i].tilt_deg};
      if (Status s = recorder_->record_scan(unix_at(t_scan), rec, *scan); !s.ok()) {
        spdlog::error("record: {}", s.error().message);
      }
    }
    for (auto& v : views) v.lease.reset();  // the buffers go back to the camera's pool
    if (!scan.ok()) {
      counters_.scans_abandoned.fetch_add(1, std::memory_order_relaxed);
      spdlog::error("acquisition: stereo failed: {}", scan.error().message);
      continue;
    }
    ScanJob job;
    job.id = ++scan_id;
    job.scan = std::move(*scan);
    job.odom = m.odom;
    job.t_ns = t_scan;
    job.t_unix = unix_at(t_scan);
    job.build_s = 1e-9 * static_cast<double>(drivers::monotonic_ns() - t_start);
    if (!scans_.push(std::move(job))) {
      counters_.scans_abandoned.fetch_add(1, std::memory_order_relaxed);
      spdlog::warn("acquisition: the localizer is behind; scan dropped");
      continue;
    }
    scanned_before = true;
    travelled_at_scan = m.travelled;
  }
}

}  // namespace lineloc::daemon
