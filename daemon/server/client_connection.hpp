// One connected client of the pose server: its socket, the request lines it is sending (LineSplitter) and the
// bytes waiting for it (a bounded backlog). Writes never block: what the socket does not take now waits in
// the backlog for EPOLLOUT, and a client whose backlog would pass the bound has stopped reading and is to be
// dropped. Thread context: the server thread only.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "core/protocol/line_splitter.hpp"
#include "daemon/server/unique_fd.hpp"

namespace lineloc::daemon {

class ClientConnection {
 public:
  enum class SendResult {
    kOk,           // written, or queued within the bound
    kOverBacklog,  // the client is not reading: drop it
    kFailed,       // the socket failed (the peer went away): close it
  };

  ClientConnection(UniqueFd fd, uint64_t id, std::size_t max_backlog)
      : fd_(std::move(fd)), id_(id), max_backlog_(max_backlog) {}

  int fd() const { return fd_.get(); }
  uint64_t id() const { return id_; }

  // Writes `line` now as far as the socket takes it; the rest joins the backlog.
  SendResult send(std::string_view line);
  // A bulk line (PARTICLES, GRID), to be sent when the backlog is empty: what the socket does not take is
  // queued beyond the backlog bound (the bound then applies to what follows it), so one large line does not
  // count as "not reading" while POSE lines piling up behind it still do. With a backlog it is like send().
  SendResult send_bulk(std::string_view line);
  // Writes more of the backlog (on EPOLLOUT).
  SendResult flush();
  std::size_t backlog() const { return out_.size() - out_pos_; }

  protocol::LineSplitter& input() { return input_; }

  bool watching = false;  // streams POSE lines
  int particles = 0;      // v1.1: PARTICLES with at most this many samples (0: none)
  bool grid = false;      // v1.1: GRID after each scan
  // v1.1 lines waiting for an empty backlog (newer replaces older), shared between the clients that get the
  // same line, and when PARTICLES may go next (the per-client rate limit).
  std::shared_ptr<const std::string> pending_particles, pending_grid;
  std::chrono::steady_clock::time_point next_particles{};
  bool input_closed = false;     // the peer shut down its side: close once the backlog is written
                                 // (a watcher keeps streaming until the peer closes)
  bool closing = false;          // to be closed after the current event (never closed mid-callback)
  bool waiting_for_out = false;  // EPOLLOUT is registered for it

 private:
  SendResult write(std::string_view line, bool bulk);

  UniqueFd fd_;
  uint64_t id_;
  std::size_t max_backlog_;
  protocol::LineSplitter input_;
  std::string out_;
  std::size_t out_pos_ = 0;
  std::size_t bulk_left_ = 0;  // bytes of the last bulk line still in the backlog (at its front)
};

}  // namespace lineloc::daemon
