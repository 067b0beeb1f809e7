#include "drivers/can_odometry/can_channel.hpp"

#include <poll.h>
#include <sys/uio.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "drivers/common/health.hpp"

namespace lineloc::drivers {
namespace {

constexpr char kUnixPrefix[] = "unix:";

bool is_link_loss(int err) {
  return err == ENETDOWN || err == ENODEV || err == ENXIO || err == ECONNRESET || err == ENOTCONN ||
         err == EPIPE || err == EBADF || err == ECONNREFUSED;
}

// SO_TIMESTAMP stamps with CLOCK_REALTIME; every device timestamp lives on CLOCK_MONOTONIC, so shift it by
// the current offset between the two clocks (exact up to a clock step between stamping and now).
int64_t realtime_to_monotonic(const timeval& tv) {
  timespec real{};
  clock_gettime(CLOCK_REALTIME, &real);
  const int64_t real_ns = static_cast<int64_t>(real.tv_sec) * 1'000'000'000 + real.tv_nsec;
  const int64_t stamp_ns = static_cast<int64_t>(tv.tv_sec) * 1'000'000'000 + tv.tv_usec * 1000;
  return stamp_ns - (real_ns - monotonic_ns());
}

}  // namespace

Status CanChannel::open(const std::string& name, const uint32_t* ids, std::size_t id_count) {
  close();
  Result<int> fd = name.rfind(kUnixPrefix, 0) == 0 ? connect_seqpacket(name.substr(sizeof kUnixPrefix - 1))
                                                   : open_socketcan(name, ids, id_count);
  if (!fd) return fd.error();
  adopt(*fd);
  return ok_status();
}

void CanChannel::adopt(int fd) {
  close();
  fd_ = fd;
  last_overflow_ = 0;
  enable_metadata();
}

void CanChannel::enable_metadata() {
  const int on = 1;
  // Best effort: without them frames are stamped on arrival in user space and drops go uncounted.
  setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMP, &on, sizeof on);
  setsockopt(fd_, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on);
}

void CanChannel::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

ReceiveStatus CanChannel::read_one(can_frame& frame, int64_t& t_ns) {
  iovec iov{&frame, sizeof frame};
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control_;
  msg.msg_controllen = sizeof control_;
  const ssize_t n = recvmsg(fd_, &msg, MSG_DONTWAIT);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return ReceiveStatus::kTimeout;
    last_errno_ = errno;
    return is_link_loss(errno) ? ReceiveStatus::kDown : ReceiveStatus::kBadDatagram;
  }
  if (n == 0) {  // SOCK_SEQPACKET end of file: the peer closed
    last_errno_ = 0;
    return ReceiveStatus::kDown;
  }
  if (n != static_cast<ssize_t>(sizeof frame) || (msg.msg_flags & MSG_TRUNC) != 0) {
    last_errno_ = EMSGSIZE;
    return ReceiveStatus::kBadDatagram;
  }
  bool stamped = false;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SO_TIMESTAMP) {
      timeval tv{};
      std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
      t_ns = realtime_to_monotonic(tv);
      stamped = true;
    } else if (c->cmsg_type == SO_RXQ_OVFL) {
      uint32_t overflow = 0;
      std::memcpy(&overflow, CMSG_DATA(c), sizeof overflow);
      kernel_drops_ += overflow - last_overflow_;  // unsigned: correct across the counter's wrap
      last_overflow_ = overflow;
    }
  }
  if (!stamped) t_ns = monotonic_ns();
  // The realtime->monotonic shift is sampled per frame and jitters by a few ns (and a clock step moves it):
  // never let a stamp go back in time, consumers difference them.
  if (t_ns < last_stamp_ns_) t_ns = last_stamp_ns_;
  last_stamp_ns_ = t_ns;
  return ReceiveStatus::kFrame;
}

ReceiveStatus CanChannel::receive(can_frame& frame, int64_t& t_ns, int timeout_ms) {
  if (fd_ < 0) return ReceiveStatus::kDown;
  // Try first: under load a frame is usually waiting, and this saves the poll() system call.
  const ReceiveStatus first = read_one(frame, t_ns);
  if (first != ReceiveStatus::kTimeout || timeout_ms == 0) return first;
  pollfd p{fd_, POLLIN, 0};
  const int ready = poll(&p, 1, timeout_ms);
  if (ready <= 0) return ReceiveStatus::kTimeout;  // timeout, or EINTR: the caller loops
  return read_one(frame, t_ns);
}

SendStatus CanChannel::send(const can_frame& frame, int timeout_ms) {
  if (fd_ < 0) return SendStatus::kDown;
  for (int attempt = 0; attempt < 2; ++attempt) {
    const ssize_t n = ::send(fd_, &frame, sizeof frame, MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n == static_cast<ssize_t>(sizeof frame)) return SendStatus::kSent;
    if (n >= 0 || is_link_loss(errno)) {
      last_errno_ = n >= 0 ? EMSGSIZE : errno;
      return SendStatus::kDown;
    }
    // EAGAIN (socket buffer full) or ENOBUFS (the CAN interface's tx queue is full): wait for room once.
    if (attempt == 0) {
      pollfd p{fd_, POLLOUT, 0};
      if (poll(&p, 1, timeout_ms) <= 0) return SendStatus::kTimeout;
    }
  }
  return SendStatus::kTimeout;
}

std::size_t CanChannel::send_batch(const can_frame* frames, std::size_t count, int timeout_ms,
                                   SendStatus& status) {
  constexpr std::size_t kMax = 64;
  status = SendStatus::kSent;
  if (fd_ < 0) {
    status = SendStatus::kDown;
    return 0;
  }
  if (count > kMax) count = kMax;
  iovec iov[kMax];
  mmsghdr msgs[kMax];
  for (std::size_t i = 0; i < count; ++i) {
    iov[i] = {const_cast<can_frame*>(&frames[i]), sizeof(can_frame)};
    msgs[i] = {};
    msgs[i].msg_hdr.msg_iov = &iov[i];
    msgs[i].msg_hdr.msg_iovlen = 1;
  }
  int n = sendmmsg(fd_, msgs, static_cast<unsigned>(count), MSG_DONTWAIT | MSG_NOSIGNAL);
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)) {
    pollfd p{fd_, POLLOUT, 0};
    if (poll(&p, 1, timeout_ms) <= 0) {
      status = SendStatus::kTimeout;
      return 0;
    }
    n = sendmmsg(fd_, msgs, static_cast<unsigned>(count), MSG_DONTWAIT | MSG_NOSIGNAL);
  }
  if (n < 0) {
    last_errno_ = errno;
    status = is_link_loss(errno) ? SendStatus::kDown : SendStatus::kTimeout;
    return 0;
  }
  if (static_cast<std::size_t>(n) < count) status = SendStatus::kTimeout;
  return static_cast<std::size_t>(n);
}

}  // namespace lineloc::drivers
