#include "daemon/server/client_connection.hpp"

#include <sys/socket.h>

#include <algorithm>
#include <cerrno>

namespace lineloc::daemon {

ClientConnection::SendResult ClientConnection::flush() {
  while (out_pos_ < out_.size()) {
    const ssize_t n =
        ::send(fd_.get(), out_.data() + out_pos_, out_.size() - out_pos_, MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n > 0) {
      out_pos_ += static_cast<std::size_t>(n);
      bulk_left_ -= std::min(bulk_left_, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    return SendResult::kFailed;
  }
  if (out_pos_ == out_.size()) {
    out_.clear();
    out_pos_ = 0;
  } else if (out_pos_ > out_.size() / 2) {  // keep the buffer from growing by what was already written
    out_.erase(0, out_pos_);
    out_pos_ = 0;
  }
  return SendResult::kOk;
}

ClientConnection::SendResult ClientConnection::send(std::string_view line) { return write(line, false); }

ClientConnection::SendResult ClientConnection::send_bulk(std::string_view line) { return write(line, true); }

ClientConnection::SendResult ClientConnection::write(std::string_view line, bool bulk) {
  if (backlog() > 0) {
    // Earlier bytes wait for EPOLLOUT; the socket may have room again by now. Order is kept: new bytes only
    // go after them.
    if (flush() == SendResult::kFailed) return SendResult::kFailed;
  }
  const bool at_front = backlog() == 0;
  if (at_front) {
    while (!line.empty()) {
      const ssize_t n = ::send(fd_.get(), line.data(), line.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
      if (n > 0) {
        line.remove_prefix(static_cast<std::size_t>(n));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
      return SendResult::kFailed;
    }
    if (line.empty()) return SendResult::kOk;
  }
  if (bulk && at_front) {
    bulk_left_ = line.size();  // exempt from the bound: it is the front of the backlog
  } else if (backlog() + line.size() > max_backlog_ + bulk_left_) {
    return SendResult::kOverBacklog;
  }
  out_.append(line);
  return SendResult::kOk;
}

}  // namespace lineloc::daemon
