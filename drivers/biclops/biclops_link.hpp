// Request/response over the serial port, per DESIGN.md §3: each command waits for its reply with a timeout;
// a missing or broken reply is retried up to `max_retries` times, each retry after a resync (flush, send 0x00
// until a byte comes back, then NoOp); a hang-up closes the port and reopens the same path with backoff
// (health kDown meanwhile) and then resends. request_reconnect() (e.g. from the USB hotplug monitor when the
// adapter reappears) makes the next request, or a reconnect already waiting out its backoff, close and reopen
// at once instead of waiting for a timeout. Thread context: one thread calls open/request/close; health(),
// counters(), cancel(), request_reconnect() and mark_down() may be called from any thread. request() does not
// allocate unless it fails.
// Counters: frames = valid replies, errors = failed attempts, retries = resends, drops = replies that never
// came (timeouts), reconnects = reopenings after a hang-up.
#pragma once

#include <atomic>
#include <cstdint>
#include <span>
#include <string>

#include "core/common/result.hpp"
#include "drivers/biclops/packet.hpp"
#include "drivers/biclops/reply_parser.hpp"
#include "drivers/biclops/serial_port.hpp"
#include "drivers/common/health.hpp"

namespace lineloc::drivers::biclops {

struct LinkOptions {
  std::string port;  // e.g. /dev/ttyUSB0, or the simulator's symlink
  int baud = 9600;
  uint8_t address = 0;
  double reply_timeout_s = 0.1;      // 9600 baud moves ~1 byte/ms, so a reply is due within a few ms
  int max_retries = 4;               // attempts = 1 + max_retries
  double resync_byte_wait_s = 0.02;  // wait for an answer after each 0x00 (doubles each resync round)
  int resync_max_bytes = 16;         // a partial packet needs at most 7 zeros, a NoOp of zeros 4 more
  double reconnect_initial_s = 0.05;
  double reconnect_max_s = 0.5;  // backoff cap: bounds how long after the device returns we notice
  double reconnect_give_up_s = 10;
};

// An error message for invalid options, or ok.
Status check_link_options(const LinkOptions& o);

class BiclopsLink {
 public:
  explicit BiclopsLink(LinkOptions options) : o_(std::move(options)) {}

  // Opens the port and resyncs with the device (fails if it does not answer).
  Status open();
  void close();
  // Sends `op` on `axis` with `words` and returns its (status 0) reply.
  Result<Reply> request(Axis axis, Opcode op, std::span<const uint16_t> words = {});
  // Makes a running request or reconnect give up soon (any thread).
  void cancel() { cancelled_.store(true); }
  // Close and reopen the port now: at the start of the next request, or at once if a reconnect is waiting
  // out its backoff (any thread). A successful reopening counts in counters().reconnects.
  void request_reconnect() { reconnect_requested_.store(true, std::memory_order_release); }
  // Reports kDown until the next request succeeds (any thread; e.g. the adapter's USB "left" event).
  void mark_down() { health_.store(Health::kDown); }

  Health health() const { return health_.load(); }
  const DriverCounters& counters() const { return counters_; }
  int64_t last_reconnect_ns() const { return last_reconnect_ns_.load(); }

 private:
  enum class Attempt { kOk, kNoReply, kErrorStatus, kLost };
  Attempt attempt(const CommandPacket& packet, int reply_words, Reply* out);
  Attempt resync();
  bool reconnect();
  // Sleeps up to `seconds`, returning early when a reconnect is requested or the link is cancelled.
  void backoff_sleep(double seconds);
  void finish_request(bool retried, bool ok);
  int timeout_ms(double s) const;

  LinkOptions o_;
  SerialPort port_;
  ReplyParser parser_;
  std::atomic<bool> cancelled_{false};
  std::atomic<bool> reconnect_requested_{false};
  std::atomic<Health> health_{Health::kDown};
  std::atomic<int64_t> last_reconnect_ns_{0};
  uint32_t recent_retries_ = 0;  // one bit per recent request that needed a retry: degraded while any set
  DriverCounters counters_;
};

}  // namespace lineloc::drivers::biclops
