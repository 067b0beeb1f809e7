// The thin I/O shell under the Biclops driver: a serial device in termios raw mode (8N1, no flow control,
// configured baud), every read bounded by poll(). A hang-up (POLLHUP, EIO, or read() returning 0, which is
// how a vanished USB adapter or a closed pty master shows) is reported as kLost so the caller can reconnect.
// Thread context: one thread owns a SerialPort; nothing here allocates after open().
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "core/common/result.hpp"

namespace lineloc::drivers::biclops {

enum class IoStatus { kOk, kTimeout, kLost };

// True for the baud rates open() accepts (1200 .. 230400, the standard ones).
bool supported_baud(int baud);

class SerialPort {
 public:
  SerialPort() = default;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;
  ~SerialPort() { close(); }

  // Opens `path` (a tty; symlinks followed) raw at `baud`, discarding anything already buffered.
  Status open(const std::string& path, int baud);
  void close();
  bool is_open() const { return fd_ >= 0; }

  // Waits up to `timeout_ms` for input, then reads what is there (at most buf.size()) into *n.
  IoStatus read_some(std::span<uint8_t> buf, int timeout_ms, std::size_t* n);
  // Writes every byte, waiting up to `timeout_ms` for room each time the kernel buffer is full.
  IoStatus write_all(std::span<const uint8_t> bytes, int timeout_ms);
  // Throws away unread input (the kernel's and the device adapter's buffers).
  void flush_input();
  // errno of the last failure, for messages.
  int last_errno() const { return errno_; }

 private:
  int fd_ = -1;
  int errno_ = 0;
};

}  // namespace lineloc::drivers::biclops
