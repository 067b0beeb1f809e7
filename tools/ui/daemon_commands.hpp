// set_pose and global from the browser, forwarded to linelocd on a short connection of their own (the relay's
// connection is a stream the relay thread owns; a command needs its own reply). As `lineloc set-pose` does,
// a `status` sent right after is the barrier: an ERROR before its STATUS is the daemon's refusal.
#pragma once

#include <string>

#include "core/protocol/messages.hpp"

namespace lineloc::tools::ui {

struct CommandOutcome {
  int status = 200;     // 200 accepted, 422 the daemon refused it, 502 the daemon could not be reached
  std::string message;  // empty when accepted
};

CommandOutcome forward_to_daemon(const std::string& socket_path, const protocol::Request& request);

}  // namespace lineloc::tools::ui
