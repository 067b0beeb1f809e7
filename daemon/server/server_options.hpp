// What the socket server is configured with (the daemon builds it from its config and command line), checked
// in one place, validate_server_options, before anything is opened.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>

#include "core/common/result.hpp"
#include "core/protocol/messages.hpp"

namespace lineloc::daemon {

struct ServerOptions {
  // Own bind (when systemd passed no socket): the path, its mode and, when not empty, its group.
  std::string socket_path = "/run/lineloc/lineloc.sock";
  mode_t socket_mode = 0660;
  std::string socket_group;
  // Take the listening socket from systemd (LISTEN_FDS, linelocd.socket) when there is one.
  bool systemd_activation = true;

  std::string release;  // VERSION's "release"

  int max_clients = protocol::kMaxClients;
  // Bytes a client may have waiting for it (beyond what the kernel holds) before it counts as not reading and
  // is dropped. 64 KiB is ~200 POSE lines: ~2 s at 100 Hz, ~10 s at the 20 Hz odometry rate.
  std::size_t max_client_backlog = 64 * 1024;
  // SO_SNDBUF of each client socket: small, so that a client that stops reading fills it soon and its
  // backlog (above) decides; the kernel doubles the value.
  int client_send_buffer = 16 * 1024;
  // POSE messages publish() can hand over before the server thread takes them (a power of two).
  std::size_t publish_queue_capacity = 256;

  // v1.1: snapshots publish_live() can hand over before the server thread takes them, and the least time
  // between two PARTICLES lines to one client (the contract: at most 2 per second).
  std::size_t live_queue_capacity = 4;
  std::chrono::milliseconds particles_interval{500};

  // Called on the server thread at least every `tick_interval` (<= 250 ms), e.g. to feed the watchdog
  // heartbeat. Must not block.
  std::function<void()> on_tick;
  std::chrono::milliseconds tick_interval{100};
};

// Every bad field, named, in one error; ok when the options can be used.
Status validate_server_options(const ServerOptions& options);

}  // namespace lineloc::daemon
