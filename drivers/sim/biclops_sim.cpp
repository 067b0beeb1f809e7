#include "drivers/sim/biclops_sim.hpp"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "drivers/common/health.hpp"

namespace lineloc::drivers::sim {

namespace {

SimHeadSpec head_at_power_on(const BiclopsSimOptions& o) {
  SimHeadSpec head = o.head;
  if (o.random_start) {
    std::mt19937_64 rng(o.seed);
    head.pan.start_true_deg = std::uniform_real_distribution<double>(-170, 170)(rng);
    head.tilt.start_true_deg = std::uniform_real_distribution<double>(-50, 50)(rng);
  }
  return head;
}

}  // namespace

BiclopsSim::BiclopsSim(BiclopsSimOptions options)
    : o_(std::move(options)),
      device_(head_at_power_on(o_)),
      faults_(o_.faults),
      rng_(o_.seed ^ 0x9E3779B97F4A7C15ull) {}

Status BiclopsSim::open_pty() {
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0) return Error{std::string("posix_openpt: ") + std::strerror(errno)};
  char name[128];
  if (grantpt(master) != 0 || unlockpt(master) != 0 || ptsname_r(master, name, sizeof name) != 0) {
    ::close(master);
    return Error{std::string("pty setup: ") + std::strerror(errno)};
  }
  // Hold the slave open ourselves: the line is raw before the driver arrives, and reading the master never
  // fails with EIO while the driver is between connections.
  const int slave = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
  termios tio{};
  if (slave < 0 || tcgetattr(slave, &tio) != 0) {
    if (slave >= 0) ::close(slave);
    ::close(master);
    return Error{std::string(name) + ": " + std::strerror(errno)};
  }
  cfmakeraw(&tio);
  tcsetattr(slave, TCSANOW, &tio);
  fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
  fcntl(master, F_SETFD, FD_CLOEXEC);
  // Point the stable path at the new pty atomically (a driver polling the path never sees a half state).
  const std::string tmp = o_.path + ".new";
  ::unlink(tmp.c_str());
  if (::symlink(name, tmp.c_str()) != 0 || ::rename(tmp.c_str(), o_.path.c_str()) != 0) {
    const int err = errno;
    ::close(slave);
    ::close(master);
    return Error{o_.path + ": cannot create the symlink: " + std::strerror(err)};
  }
  master_ = master;
  slave_ = slave;
  stats_.connected = true;
  return ok_status();
}

void BiclopsSim::close_pty() {
  ::unlink(o_.path.c_str());
  if (master_ >= 0) ::close(master_);
  if (slave_ >= 0) ::close(slave_);
  master_ = slave_ = -1;
  out_size_ = 0;
  stats_.connected = false;
}

Status BiclopsSim::start() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (thread_.joinable()) return Error{"biclops sim: already running"};
  if (Status st = open_pty(); !st) return st;
  stop_.store(false);
  thread_ = std::thread([this] { run(); });
  return ok_status();
}

void BiclopsSim::stop() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  close_pty();
}

void BiclopsSim::set_faults(const BiclopsSimFaults& faults) {
  std::lock_guard<std::mutex> lock(mutex_);
  faults_ = faults;
}

void BiclopsSim::hang_up_for(double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  hang_up_request_s_ = seconds < 0 ? 0 : seconds;
}

BiclopsSimStats BiclopsSim::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  BiclopsSimStats s = stats_;
  s.pan_true_deg = device_.axis(biclops::Axis::kPan).true_deg();
  s.tilt_true_deg = device_.axis(biclops::Axis::kTilt).true_deg();
  s.commands = device_.commands();
  s.checksum_errors = device_.checksum_errors();
  return s;
}

bool BiclopsSim::pass(uint8_t* byte) {
  std::uniform_real_distribution<double> u(0, 1);
  if (faults_.drop_rate > 0 && u(rng_) < faults_.drop_rate) {
    ++stats_.bytes_dropped;
    return false;
  }
  if (faults_.corrupt_rate > 0 && u(rng_) < faults_.corrupt_rate) {
    *byte ^= static_cast<uint8_t>(std::uniform_int_distribution<int>(1, 255)(rng_));
    ++stats_.bytes_corrupted;
  }
  return true;
}

void BiclopsSim::serve_input(int64_t now) {
  std::array<uint8_t, 64> buf;
  const ssize_t n = ::read(master_, buf.data(), buf.size());
  for (ssize_t i = 0; i < n; ++i) {
    uint8_t b = buf[static_cast<std::size_t>(i)];
    if (!pass(&b) || !faults_.answering) continue;
    biclops::ReplyPacket reply;
    if (!device_.receive(b, &reply)) continue;
    const int64_t due = now + static_cast<int64_t>(faults_.reply_delay_s * 1e9);
    for (uint8_t r : reply.view()) {
      if (out_size_ == out_.size()) break;  // the host is not reading: the line drops what does not fit
      out_[(out_head_ + out_size_++) % out_.size()] = {due, r};
    }
  }
}

void BiclopsSim::send_due(int64_t now) {
  std::array<uint8_t, 64> buf;
  std::size_t n = 0;
  while (out_size_ > 0 && n < buf.size() && out_[out_head_].due_ns <= now) {
    uint8_t b = out_[out_head_].byte;
    out_head_ = (out_head_ + 1) % out_.size();
    --out_size_;
    if (pass(&b)) buf[n++] = b;
  }
  if (n > 0 && ::write(master_, buf.data(), n) < 0) {
    // EAGAIN: the host's input queue is full; like a real line, the bytes are gone.
  }
}

void BiclopsSim::run() {
  int64_t last = monotonic_ns();
  while (!stop_.load()) {
    int fd;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      fd = master_;
    }
    if (fd >= 0) {
      pollfd p{fd, POLLIN, 0};
      poll(&p, 1, 1);
    } else {
      sleep_for_s(0.001);
    }
    std::lock_guard<std::mutex> lock(mutex_);
    const int64_t now = monotonic_ns();
    device_.step(static_cast<double>(now - last) * 1e-9);  // the head keeps moving while the line is down
    last = now;
    if (hang_up_request_s_ >= 0) {
      close_pty();
      ++stats_.hang_ups;
      back_at_ns_ = now + static_cast<int64_t>(hang_up_request_s_ * 1e9);
      hang_up_request_s_ = -1;
    }
    if (master_ < 0) {
      if (now >= back_at_ns_ && open_pty()) stats_.last_return_ns = monotonic_ns();
      continue;
    }
    serve_input(now);
    send_due(now);
  }
}

}  // namespace lineloc::drivers::sim
