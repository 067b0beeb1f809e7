// One read/write path for CAN frames over a file descriptor whose datagrams are 16-byte struct can_frame:
// a SocketCAN raw socket (`can0`) or a SOCK_SEQPACKET unix socket (`unix:PATH`, served by the simulated
// bus; also a socketpair in tests). Receiving waits with poll() up to a timeout (never forever), takes the
// kernel's receive timestamp (SO_TIMESTAMP, put on the monotonic clock) and the socket's drop counter
// (SO_RXQ_OVFL), and allocates nothing.
//
// Thread context: one thread uses a channel at a time; it is not shared.
#pragma once

#include <linux/can.h>
#include <sys/socket.h>
#include <sys/time.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/common/result.hpp"

namespace lineloc::drivers {

enum class ReceiveStatus { kFrame, kTimeout, kDown, kBadDatagram };
enum class SendStatus { kSent, kTimeout, kDown };

class CanChannel {
 public:
  CanChannel() = default;
  CanChannel(const CanChannel&) = delete;
  CanChannel& operator=(const CanChannel&) = delete;
  ~CanChannel() { close(); }

  // "unix:PATH" connects to a SOCK_SEQPACKET socket; any other name is a SocketCAN interface, bound with
  // kernel filters that pass only `ids` (SocketCAN convention: CAN_EFF_FLAG marks an extended id) and the
  // error classes of can_error_subscription_mask(). Errors say what failed and why (e.g. no AF_CAN support).
  Status open(const std::string& name, const uint32_t* ids, std::size_t id_count);
  // Takes ownership of an already connected datagram socket (a socketpair end).
  void adopt(int fd);
  void close();
  bool is_open() const { return fd_ >= 0; }
  int fd() const { return fd_; }

  // Waits at most `timeout_ms` for one frame. kDown: the peer or the interface went away (EOF, ENETDOWN,
  // ENODEV, ...): close and reopen. kBadDatagram: a datagram that is not one can_frame (skipped).
  ReceiveStatus receive(can_frame& frame, int64_t& t_ns, int timeout_ms);
  // Waits at most `timeout_ms` for room to send one frame.
  SendStatus send(const can_frame& frame, int timeout_ms);
  // Sends up to `count` frames in one system call (sendmmsg), waiting at most `timeout_ms` for room;
  // returns how many went out (sent < count: kTimeout or kDown in `status`).
  std::size_t send_batch(const can_frame* frames, std::size_t count, int timeout_ms, SendStatus& status);

  // Frames the kernel dropped on this channel's sockets because we read too slowly (SO_RXQ_OVFL),
  // accumulated over reopenings.
  uint64_t kernel_drops() const { return kernel_drops_; }
  // errno of the last kDown or kBadDatagram (0 for end of file).
  int last_errno() const { return last_errno_; }

 private:
  void enable_metadata();
  ReceiveStatus read_one(can_frame& frame, int64_t& t_ns);

  int fd_ = -1;
  int last_errno_ = 0;
  uint32_t last_overflow_ = 0;  // the kernel's counter on the current socket
  uint64_t kernel_drops_ = 0;
  int64_t last_stamp_ns_ = 0;
  // Room for SO_TIMESTAMP and SO_RXQ_OVFL control messages, kept here so that receiving never allocates.
  alignas(cmsghdr) unsigned char control_[CMSG_SPACE(sizeof(timeval)) + CMSG_SPACE(sizeof(uint32_t))];
};

// Opens a SocketCAN raw socket on `interface` (the SocketCAN half of CanChannel::open), returning the fd.
Result<int> open_socketcan(const std::string& interface, const uint32_t* ids, std::size_t id_count);
// Connects a SOCK_SEQPACKET unix socket to `path`, returning the fd.
Result<int> connect_seqpacket(const std::string& path);

}  // namespace lineloc::drivers
