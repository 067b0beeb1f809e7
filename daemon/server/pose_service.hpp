// What the socket server asks of the rest of the daemon (implemented by the daemon's core, called on the
// server thread). The server owns the clients and the bytes; this owns the state they ask about.
#pragma once

#include <optional>

#include "core/common/result.hpp"
#include "core/protocol/messages.hpp"

namespace lineloc::daemon {

class PoseService {
 public:
  virtual ~PoseService() = default;
  // The latest published pose, for `poll`; empty before the first one. Must not block (lock-free snapshot).
  virtual std::optional<protocol::PoseMessage> latest_pose() const = 0;
  // A STATUS snapshot; `clients` is filled in by the server.
  virtual protocol::StatusMessage status() const = 0;
  // Hands the request to the localization thread; an error (e.g. its command queue is full, or the pose is
  // outside the map) goes back to the client as ERROR.
  virtual Status set_pose(const protocol::SetPoseRequest& request) = 0;
  virtual Status global() = 0;
};

}  // namespace lineloc::daemon
