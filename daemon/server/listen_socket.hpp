// The server's listening UNIX stream socket: the one systemd passed (socket activation, linelocd.socket) or
// one it binds itself at ServerOptions::socket_path. Called on the thread that creates the server (the main
// thread, before READY=1), so every failure is reported before the daemon says it is up.
#pragma once

#include <sys/types.h>

#include <string>

#include "core/common/result.hpp"
#include "daemon/server/server_options.hpp"
#include "daemon/server/unique_fd.hpp"

namespace lineloc::daemon {

struct ListenSocket {
  UniqueFd fd;             // non-blocking, close-on-exec, listening
  std::string bound_path;  // the file we created; empty when systemd owns it
  dev_t device = 0;        // identity of that file, so shutdown removes only our own socket,
  ino_t inode = 0;         // never one a newer daemon bound at the same path
  bool from_systemd = false;
};

// systemd's socket when options.systemd_activation and LISTEN_FDS passes one (it must be a listening UNIX
// stream socket, exactly one); otherwise our own bind: a live socket at the path is never stolen (we connect
// to it first; an answer is an error), a stale one is replaced, anything else at the path is an error; then
// chmod to socket_mode and, when socket_group is set, chgrp to it, before listen().
Result<ListenSocket> open_listen_socket(const ServerOptions& options);

// Removes the socket file we bound, if the path still names it. Nothing for a systemd socket.
void remove_socket_file(const ListenSocket& socket);

}  // namespace lineloc::daemon
