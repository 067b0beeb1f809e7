// What the live relay hands each browser (GET /api/live): server-sent-event framing and a bounded queue
// per client. The relay thread only ever pushes (never waits on a client); each client's HTTP thread pops.
// A client that falls behind loses its OLDEST lines, not the connection: the live view only shows the
// newest pose, particles and grid, and an EventSource that was dropped would reconnect and miss them all
// the same. The queue says how many it dropped so the stream can tell the browser.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace lineloc::tools::ui {

// "data: <line>\n\n" (a trailing '\r' or '\n' of the line is dropped; protocol lines hold no newline).
std::string sse_event(std::string_view line);
// {"class":"UI","daemon":"connected"|"absent","detail":"..."}
std::string ui_state_line(bool connected, const std::string& detail);
// {"class":"UI","dropped":N}: this client was too slow and lost N lines.
std::string ui_dropped_line(std::uint64_t dropped);

struct LiveQueueLimits {
  std::size_t max_lines = 1024;
  std::size_t max_bytes = std::size_t{8} << 20;  // GRID lines carry a PNG: a few tens of KB each
};

class LiveQueue {
 public:
  explicit LiveQueue(LiveQueueLimits limits = {}) : limits_(limits) {}

  // Appends a line, dropping the oldest ones while over a limit. Never blocks on the reader.
  void push(std::string line);
  // Everything queued (oldest first), waiting up to `timeout` for something; empty after a timeout or
  // once closed. `dropped` receives the lines dropped since the last pop.
  std::vector<std::string> pop_all(std::chrono::milliseconds timeout, std::uint64_t* dropped = nullptr);
  // Wakes the reader for good (server shutdown).
  void close();
  bool closed() const;

 private:
  LiveQueueLimits limits_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::string> lines_;
  std::size_t bytes_ = 0;
  std::uint64_t dropped_ = 0;
  bool closed_ = false;
};

}  // namespace lineloc::tools::ui
