#include "drivers/biclops/biclops_link.hpp"

#include <algorithm>
#include <cmath>

namespace lineloc::drivers::biclops {

namespace {

const char* axis_name(Axis a) { return a == Axis::kPan ? "pan" : "tilt"; }

}  // namespace

Status check_link_options(const LinkOptions& o) {
  if (o.port.empty()) return Error{"biclops: no serial port given"};
  if (!supported_baud(o.baud)) return Error{"biclops: baud " + std::to_string(o.baud) + " is not supported"};
  if (o.address > 0x1F) return Error{"biclops: address must be 0..31"};
  if (!(o.reply_timeout_s > 0 && o.reply_timeout_s <= 10))
    return Error{"biclops: reply timeout out of range"};
  if (o.max_retries < 0 || o.max_retries > 100) return Error{"biclops: retries must be 0..100"};
  if (!(o.resync_byte_wait_s > 0) || o.resync_max_bytes < 4) return Error{"biclops: bad resync settings"};
  if (!(o.reconnect_initial_s > 0 && o.reconnect_max_s >= o.reconnect_initial_s &&
        o.reconnect_give_up_s >= 0))
    return Error{"biclops: bad reconnect backoff"};
  return ok_status();
}

int BiclopsLink::timeout_ms(double s) const { return std::max(1, static_cast<int>(std::lround(s * 1e3))); }

Status BiclopsLink::open() {
  cancelled_.store(false);
  reconnect_requested_.store(false);  // a fresh open is the reconnect any earlier event asked for
  if (Status st = port_.open(o_.port, o_.baud); !st) return st;
  if (resync() != Attempt::kOk) {
    port_.close();
    health_.store(Health::kDown);
    return Error{o_.port + ": the pan-tilt does not answer (resync failed)"};
  }
  health_.store(Health::kOk);
  return ok_status();
}

void BiclopsLink::close() {
  port_.close();
  health_.store(Health::kDown);
}

BiclopsLink::Attempt BiclopsLink::attempt(const CommandPacket& packet, int reply_words, Reply* out) {
  port_.flush_input();  // a late reply to an earlier attempt must not be taken for this one
  switch (port_.write_all(packet.view(), timeout_ms(o_.reply_timeout_s))) {
    case IoStatus::kOk:
      break;
    case IoStatus::kTimeout:
      return Attempt::kNoReply;
    case IoStatus::kLost:
      return Attempt::kLost;
  }
  if (reply_words < 0) return Attempt::kOk;  // Reset: the chip does not answer
  parser_.expect(reply_words);
  const int64_t deadline = monotonic_ns() + static_cast<int64_t>(o_.reply_timeout_s * 1e9);
  std::array<uint8_t, 32> buf;
  for (;;) {
    const int64_t left_ns = deadline - monotonic_ns();
    if (left_ns <= 0) return Attempt::kNoReply;
    std::size_t n = 0;
    const IoStatus io = port_.read_some(buf, static_cast<int>(left_ns / 1'000'000) + 1, &n);
    if (io == IoStatus::kLost) return Attempt::kLost;
    ReplyParser::Step step = ReplyParser::Step::kNeedMore;
    parser_.push(std::span<const uint8_t>(buf.data(), n), &step);
    if (step == ReplyParser::Step::kReply) {
      *out = parser_.reply();
      return out->status == status::kOk ? Attempt::kOk : Attempt::kErrorStatus;
    }
  }
}

BiclopsLink::Attempt BiclopsLink::resync() {
  // Two confirmations. The NoOp goes to the tilt axis, so its checksum byte is not 0 and a chip holding one
  // or two stray zeros (we sent more than it needed because its answer was slow) misframes it and answers
  // with an error; an all-zero NoOp would pass. Three strays can still frame our NoOp as a valid one, but
  // then GetVersion comes out misframed too and gets a 2-byte answer where 6 were due. Each round waits
  // longer after every zero, so a slow chip stops being over-fed.
  const CommandPacket noop = encode_command(o_.address, Axis::kTilt, Opcode::kNoOp);
  const CommandPacket version = encode_command(o_.address, Axis::kPan, Opcode::kGetVersion);
  const std::array<uint8_t, 1> zero{0};
  double wait_s = o_.resync_byte_wait_s;
  Attempt result = Attempt::kNoReply;
  for (int round = 0; round < 4 && !cancelled_.load();
       ++round, wait_s = std::min(2 * wait_s, o_.reply_timeout_s)) {
    port_.flush_input();
    bool answered = false;
    for (int i = 0; i < o_.resync_max_bytes && !answered && !cancelled_.load(); ++i) {
      if (port_.write_all(zero, timeout_ms(o_.reply_timeout_s)) == IoStatus::kLost) return Attempt::kLost;
      std::array<uint8_t, 8> buf;
      std::size_t n = 0;
      if (port_.read_some(buf, timeout_ms(wait_s), &n) == IoStatus::kLost) return Attempt::kLost;
      answered = n > 0;
    }
    if (!answered) continue;
    sleep_for_s(wait_s);  // let the rest of that answer arrive so the flush in attempt() takes it
    Reply reply;
    result = attempt(noop, 0, &reply);
    if (result == Attempt::kOk) result = attempt(version, 2, &reply);
    if (result == Attempt::kOk || result == Attempt::kLost) return result;
  }
  return result;
}

void BiclopsLink::backoff_sleep(double seconds) {
  constexpr double kSliceS = 0.005;  // how soon a reconnect request or cancel() is noticed
  const int64_t until = monotonic_ns() + static_cast<int64_t>(seconds * 1e9);
  for (;;) {
    if (reconnect_requested_.load(std::memory_order_acquire) || cancelled_.load()) return;
    const int64_t left_ns = until - monotonic_ns();
    if (left_ns <= 0) return;
    sleep_for_s(std::min(kSliceS, static_cast<double>(left_ns) * 1e-9));
  }
}

bool BiclopsLink::reconnect() {
  health_.store(Health::kDown);
  port_.close();
  const int64_t give_up = monotonic_ns() + static_cast<int64_t>(o_.reconnect_give_up_s * 1e9);
  double backoff = o_.reconnect_initial_s;
  // A requested reconnect (the adapter reappeared) tries at once and restarts the backoff from its start.
  bool now = reconnect_requested_.exchange(false, std::memory_order_acq_rel);
  while (!cancelled_.load() && monotonic_ns() < give_up) {
    if (!now) {
      backoff_sleep(backoff);
      now = reconnect_requested_.exchange(false, std::memory_order_acq_rel);
    }
    backoff = now ? o_.reconnect_initial_s : std::min(backoff * 2, o_.reconnect_max_s);
    now = false;
    if (!port_.open(o_.port, o_.baud)) continue;
    if (resync() == Attempt::kOk) {
      counters_.reconnects.fetch_add(1, std::memory_order_relaxed);
      last_reconnect_ns_.store(monotonic_ns());
      health_.store(Health::kDegraded);
      return true;
    }
    port_.close();
  }
  return false;
}

void BiclopsLink::finish_request(bool retried, bool ok) {
  recent_retries_ = (recent_retries_ << 1) | (retried ? 1u : 0u);
  if (!ok)
    health_.store(Health::kDown);
  else
    health_.store((recent_retries_ & 0xFFFF) != 0 ? Health::kDegraded : Health::kOk);
}

Result<Reply> BiclopsLink::request(Axis axis, Opcode op, std::span<const uint16_t> words) {
  const CommandPacket packet = encode_command(o_.address, axis, op, words);
  if (packet.size == 0) return Error{std::string("biclops: wrong data word count for ") + to_string(op)};
  const int reply_words = reply_data_words(op);
  Attempt last = Attempt::kLost;
  int tries = 0, losses = 0;
  // A hang-up is not the device's fault: reconnect and resend without using up a retry (but give up after a
  // few losses in one request, or when the device stays away longer than reconnect_give_up_s).
  auto recover_from_loss = [&] { return ++losses <= 3 && reconnect(); };
  // A requested reconnect (hotplug) reopens even a port that looks fine: the fd may be a dead adapter's.
  const bool requested = reconnect_requested_.load(std::memory_order_acquire);
  bool usable = (port_.is_open() && !requested) || recover_from_loss();
  while (usable && !cancelled_.load()) {
    Reply reply;
    last = attempt(packet, reply_words, &reply);
    if (last == Attempt::kOk) {
      counters_.note_data(monotonic_ns());
      finish_request(tries > 0 || losses > 0, true);
      return reply;
    }
    counters_.errors.fetch_add(1, std::memory_order_relaxed);
    if (last == Attempt::kNoReply) counters_.drops.fetch_add(1, std::memory_order_relaxed);  // a reply lost
    if (last == Attempt::kLost) {
      usable = recover_from_loss();
      continue;
    }
    if (tries == o_.max_retries) break;
    ++tries;
    counters_.retries.fetch_add(1, std::memory_order_relaxed);
    // Silence means the chip may hold half a packet; an error status may mean it frames our packets wrong.
    if (resync() == Attempt::kLost) usable = recover_from_loss();
  }
  finish_request(true, false);
  if (cancelled_.load()) return Error{o_.port + ": cancelled (" + to_string(op) + ")"};
  if (!usable) return Error{o_.port + ": device lost (" + to_string(op) + " on " + axis_name(axis) + ")"};
  return Error{o_.port + ": no valid reply to " + to_string(op) + " on " + axis_name(axis) + " after " +
               std::to_string(o_.max_retries + 1) + " attempts"};
}

}  // namespace lineloc::drivers::biclops
