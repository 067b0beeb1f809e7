#include "drivers/sim/sim_can_bus.hpp"

#include <linux/can/error.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <random>

#include "drivers/can_odometry/can_channel.hpp"
#include "drivers/can_odometry/can_error_frame.hpp"
#include "drivers/common/health.hpp"

namespace lineloc::drivers::sim {
namespace {

constexpr int kPollMs = 20;  // how often the thread looks at stop_ and the fault requests when idle

int64_t seconds_to_ns(double s) { return static_cast<int64_t>(s * 1e9); }

void sleep_ns(int64_t ns) {
  if (ns <= 0) return;
  timespec ts{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
  nanosleep(&ts, nullptr);
}

Result<int> listen_seqpacket(const std::string& path) {
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (path.empty() || path.size() >= sizeof addr.sun_path) {
    return Error{"simulated CAN bus: socket path '" + path + "' is empty or too long"};
  }
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  const int fd = socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
  if (fd < 0) return Error{"simulated CAN bus: socket: " + std::string(std::strerror(errno))};
  ::unlink(path.c_str());  // a stale socket from a crashed run
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0 || listen(fd, 2) < 0) {
    const int err = errno;
    ::close(fd);
    return Error{"simulated CAN bus: " + path + ": " + std::strerror(err)};
  }
  return fd;
}

}  // namespace

Result<std::unique_ptr<SimCanBus>> SimCanBus::start(const SimCanBusOptions& options,
                                                    std::unique_ptr<CanFrameSource> source) {
  if (!source) return Error{"simulated CAN bus: no frame source"};
  if (!(options.rate_hz >= 0)) return Error{"simulated CAN bus: the rate must be >= 0"};
  if (options.epoch_ns != 0 && !(options.rate_hz > 0)) {
    return Error{"simulated CAN bus: a clocked bus (epoch_ns set) needs a rate > 0"};
  }
  if (!(options.drop_probability >= 0 && options.drop_probability <= 1)) {
    return Error{"simulated CAN bus: the drop probability must be in [0, 1]"};
  }
  Result<int> fd = listen_seqpacket(options.socket_path);
  if (!fd) return fd.error();
  std::unique_ptr<SimCanBus> bus(new SimCanBus(options, std::move(source), *fd));
  bus->thread_ = std::thread([b = bus.get()] { b->run(); });
  return bus;
}

SimCanBus::SimCanBus(const SimCanBusOptions& options, std::unique_ptr<CanFrameSource> source, int listen_fd)
    : options_(options), source_(std::move(source)), listen_fd_(listen_fd) {}

void SimCanBus::stop() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  if (listen_fd_ >= 0) {
    ::close(listen_fd_);
    ::unlink(options_.socket_path.c_str());
    listen_fd_ = -1;
  }
}

void SimCanBus::inject_error_frame(uint32_t error_class, uint8_t controller_detail) {
  pending_error_.store((uint64_t{error_class} << 8) | controller_detail);
}
void SimCanBus::bus_off(double seconds) {
  bus_off_request_ns_.store(std::max<int64_t>(1, seconds_to_ns(seconds)));
}
void SimCanBus::silence(double seconds) { silence_until_ns_.store(monotonic_ns() + seconds_to_ns(seconds)); }
void SimCanBus::hang_up() { hang_up_.store(true); }

void SimCanBus::run() {
  CanChannel client;
  std::mt19937_64 rng(options_.seed);
  std::bernoulli_distribution drop(options_.drop_probability);
  const int64_t period_ns = options_.rate_hz > 0 ? static_cast<int64_t>(1e9 / options_.rate_hz) : 0;
  int64_t next_emit_ns = 0;
  int64_t bus_off_until_ns = 0;  // 0: the bus is on
  // Frames taken from the source but not yet sent (a send timed out, or a batch went out in part). At a
  // configured rate one frame at a time; unpaced, batches go out in one system call each.
  constexpr std::size_t kBatch = 32;
  can_frame batch[kBatch];
  std::size_t batch_size = 0, batch_sent = 0;
  const std::size_t refill = period_ns > 0 ? 1 : kBatch;
  const bool clocked = options_.epoch_ns != 0;
  uint64_t taken = 0;  // source frames taken: the next one is due at epoch_ns + taken * period_ns
  auto due_ns = [&](uint64_t k) { return options_.epoch_ns + static_cast<int64_t>(k) * period_ns; };
  auto take = [&](can_frame& frame) {
    if (!source_->next(frame)) {
      exhausted_.store(true, std::memory_order_relaxed);
      return false;
    }
    taken_.store(++taken, std::memory_order_relaxed);
    return true;
  };
  // A clocked bus with nobody listening: the wheels turn on, and what they sent is gone.
  auto lose_due_frames = [&] {
    const int64_t now = monotonic_ns();
    can_frame lost;
    while (!exhausted_.load(std::memory_order_relaxed) && due_ns(taken) <= now && take(lost)) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
    }
  };

  auto send_control = [&](const can_frame& f) {
    if (client.send(f, kPollMs) == SendStatus::kSent) error_frames_.fetch_add(1, std::memory_order_relaxed);
  };
  while (!stop_.load(std::memory_order_relaxed)) {
    if (!client.is_open()) {
      if (clocked) lose_due_frames();
      pollfd p{listen_fd_, POLLIN, 0};
      const int wait_ms = clocked ? static_cast<int>(std::clamp<int64_t>(
                                        (due_ns(taken) - monotonic_ns()) / 1'000'000, 0, kPollMs))
                                  : kPollMs;
      if (poll(&p, 1, wait_ms) <= 0) continue;
      const int fd = accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
      if (fd < 0) continue;
      client.adopt(fd);
      connections_.fetch_add(1, std::memory_order_relaxed);
      next_emit_ns = monotonic_ns();
      continue;
    }
    if (hang_up_.exchange(false)) {
      client.close();
      continue;
    }
    if (const uint64_t e = pending_error_.exchange(0); e != 0) {
      send_control(make_error_frame(static_cast<uint32_t>(e >> 8), static_cast<uint8_t>(e & 0xFF)));
    }
    int64_t now = monotonic_ns();
    if (const int64_t d = bus_off_request_ns_.exchange(0); d != 0) {
      send_control(make_error_frame(CAN_ERR_BUSOFF));
      bus_off_until_ns = now + d;
    }
    if (bus_off_until_ns != 0 && now >= bus_off_until_ns) {
      send_control(make_error_frame(CAN_ERR_RESTARTED));
      bus_off_until_ns = 0;
    }
    if (clocked) {
      // Only a frame still to be taken waits for its time; one taken but not yet sent goes out at once.
      if (batch_sent == batch_size && now < due_ns(taken)) {
        sleep_ns(std::min<int64_t>(due_ns(taken) - now, kPollMs * 1'000'000LL));
        continue;
      }
    } else if (period_ns > 0) {
      if (now < next_emit_ns) {
        sleep_ns(std::min<int64_t>(next_emit_ns - now, kPollMs * 1'000'000LL));
        continue;
      }
      // Keep the rate on average, but do not burst to catch up after a long stall.
      next_emit_ns = std::max(next_emit_ns + period_ns, now - 10 * period_ns);
    }
    if (batch_sent == batch_size) {
      batch_size = batch_sent = 0;
      const int64_t silent_until = silence_until_ns_.load(std::memory_order_relaxed);
      // At most `refill` source frames per pass, sent or lost, so pacing and fault requests stay live.
      for (std::size_t pulled = 0; pulled < refill; ++pulled) {
        can_frame& frame = batch[batch_size];
        if (!take(frame)) break;
        // The wheels turn on whether or not the frame makes it: a lost frame just is not sent. A clocked
        // bus catching up judges each frame at its own time.
        const int64_t frame_ns = clocked ? due_ns(taken - 1) : now;
        if (bus_off_until_ns != 0 || frame_ns < silent_until ||
            (options_.drop_probability > 0 && drop(rng))) {
          dropped_.fetch_add(1, std::memory_order_relaxed);
          continue;
        }
        ++batch_size;
      }
      if (batch_size == 0) {
        if (exhausted_.load(std::memory_order_relaxed)) sleep_ns(kPollMs * 1'000'000LL);
        continue;
      }
    }
    SendStatus status = SendStatus::kSent;
    const std::size_t n = client.send_batch(batch + batch_sent, batch_size - batch_sent, kPollMs, status);
    batch_sent += n;
    sent_.fetch_add(n, std::memory_order_relaxed);
    if (status == SendStatus::kDown) {  // the client is gone: what it did not get is lost with it
      batch_size = batch_sent = 0;
      client.close();
    }
  }
}

}  // namespace lineloc::drivers::sim
