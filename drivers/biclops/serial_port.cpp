#include "drivers/biclops/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace lineloc::drivers::biclops {

namespace {

speed_t baud_constant(int baud) {
  switch (baud) {
    case 1200:
      return B1200;
    case 2400:
      return B2400;
    case 4800:
      return B4800;
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    default:
      return B0;
  }
}

bool is_hang_up(int err) { return err == EIO || err == ENXIO || err == ENODEV || err == EBADF; }

}  // namespace

bool supported_baud(int baud) { return baud_constant(baud) != B0; }

Status SerialPort::open(const std::string& path, int baud) {
  close();
  const speed_t speed = baud_constant(baud);
  if (speed == B0) return Error{"baud " + std::to_string(baud) + " is not supported"};
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return Error{path + ": " + std::strerror(errno)};
  termios tio{};
  if (!isatty(fd) || tcgetattr(fd, &tio) != 0) {
    ::close(fd);
    return Error{path + ": not a serial port (tcgetattr failed)"};
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | CRTSCTS | PARENB);
  tio.c_cc[VMIN] = 0;  // reads never block: poll() bounds every wait
  tio.c_cc[VTIME] = 0;
  cfsetispeed(&tio, speed);
  cfsetospeed(&tio, speed);
  if (tcsetattr(fd, TCSANOW, &tio) != 0) {
    const int err = errno;
    ::close(fd);
    return Error{path + ": tcsetattr: " + std::strerror(err)};
  }
  ioctl(fd, TIOCEXCL);  // a second opener would interleave packets; best effort (root may still open)
  tcflush(fd, TCIOFLUSH);
  fd_ = fd;
  errno_ = 0;
  return ok_status();
}

void SerialPort::close() {
  if (fd_ >= 0) {
    ioctl(fd_, TIOCNXCL);  // the flag outlives us while anyone else holds the tty (a pty's master side)
    ::close(fd_);
  }
  fd_ = -1;
}

IoStatus SerialPort::read_some(std::span<uint8_t> buf, int timeout_ms, std::size_t* n) {
  *n = 0;
  if (fd_ < 0) return IoStatus::kLost;
  pollfd p{fd_, POLLIN, 0};
  const int r = poll(&p, 1, timeout_ms);
  if (r < 0) return errno == EINTR ? IoStatus::kTimeout : IoStatus::kLost;
  if (r == 0) return IoStatus::kTimeout;
  if (!(p.revents & POLLIN)) {  // POLLHUP / POLLERR / POLLNVAL without data: the device is gone
    errno_ = EIO;
    return IoStatus::kLost;
  }
  const ssize_t got = ::read(fd_, buf.data(), buf.size());
  if (got > 0) {
    *n = static_cast<std::size_t>(got);
    return IoStatus::kOk;
  }
  if (got == 0) {  // end of file on a tty: hung up
    errno_ = EIO;
    return IoStatus::kLost;
  }
  errno_ = errno;
  if (errno_ == EAGAIN || errno_ == EINTR) return IoStatus::kTimeout;
  return is_hang_up(errno_) ? IoStatus::kLost : IoStatus::kTimeout;
}

IoStatus SerialPort::write_all(std::span<const uint8_t> bytes, int timeout_ms) {
  if (fd_ < 0) return IoStatus::kLost;
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t put = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (put > 0) {
      done += static_cast<std::size_t>(put);
      continue;
    }
    errno_ = put < 0 ? errno : EIO;
    if (errno_ == EINTR) continue;
    if (errno_ != EAGAIN) return is_hang_up(errno_) || put == 0 ? IoStatus::kLost : IoStatus::kTimeout;
    pollfd p{fd_, POLLOUT, 0};
    const int r = poll(&p, 1, timeout_ms);
    if (r == 0) return IoStatus::kTimeout;
    if (r < 0 && errno != EINTR) return IoStatus::kLost;
    if (r > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL))) return IoStatus::kLost;
  }
  return IoStatus::kOk;
}

void SerialPort::flush_input() {
  if (fd_ >= 0) tcflush(fd_, TCIFLUSH);
}

}  // namespace lineloc::drivers::biclops
