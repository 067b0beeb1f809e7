#include "daemon/server/listen_socket.hpp"

#include <fcntl.h>
#include <grp.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <systemd/sd-daemon.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

namespace lineloc::daemon {
namespace {

std::string errno_text(int error) { return std::strerror(error); }

sockaddr_un address_of(const std::string& path) {
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);  // length checked by validate_server_options
  return addr;
}

// True when a server answers at `path`; false when the socket is stale (ECONNREFUSED); an error otherwise.
Result<bool> someone_listens(const std::string& path) {
  UniqueFd probe(::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0));
  if (!probe.valid()) return Error{"cannot create a socket: " + errno_text(errno)};
  const sockaddr_un addr = address_of(path);
  if (::connect(probe.get(), reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0) return true;
  if (errno == ECONNREFUSED) return false;
  return Error{"cannot check the existing socket " + path + ": " + errno_text(errno)};
}

Result<gid_t> group_id(const std::string& name) {
  group entry{};
  group* found = nullptr;
  std::vector<char> buffer(16384);
  const int rc = ::getgrnam_r(name.c_str(), &entry, buffer.data(), buffer.size(), &found);
  if (rc != 0) return Error{"cannot look up socket group '" + name + "': " + errno_text(rc)};
  if (found == nullptr) return Error{"socket group '" + name + "' does not exist"};
  return entry.gr_gid;
}

// Checks the parent folder and what is at the path now; removes a stale socket.
Status prepare_path(const std::string& path) {
  std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) parent = ".";
  struct stat st {};
  if (::stat(parent.c_str(), &st) != 0) {
    return Error{"cannot create socket " + path + ": its folder " + parent.string() + " " +
                 (errno == ENOENT ? std::string("does not exist") : errno_text(errno)) +
                 " (create it, e.g. with systemd's RuntimeDirectory=, or pass another --socket)"};
  }
  if (!S_ISDIR(st.st_mode))
    return Error{"cannot create socket " + path + ": " + parent.string() + " is not a folder"};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return ok_status();
    return Error{"cannot check " + path + ": " + errno_text(errno)};
  }
  if (!S_ISSOCK(st.st_mode)) return Error{path + " exists and is not a socket; refusing to replace it"};
  auto live = someone_listens(path);
  if (!live) return live.error();
  if (*live) return Error{"another server is listening on " + path + " (is linelocd already running?)"};
  if (::unlink(path.c_str()) != 0 && errno != ENOENT) {
    return Error{"cannot remove the stale socket " + path + ": " + errno_text(errno)};
  }
  return ok_status();
}

Result<ListenSocket> bind_own(const ServerOptions& o) {
  if (Status s = prepare_path(o.socket_path); !s) return s.error();
  ListenSocket out;
  out.fd.reset(::socket(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (!out.fd.valid()) return Error{"cannot create a UNIX socket: " + errno_text(errno)};
  const sockaddr_un addr = address_of(o.socket_path);
  if (::bind(out.fd.get(), reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    return Error{"cannot bind " + o.socket_path + ": " + errno_text(errno)};
  }
  // From here on the file is ours: remove it on any failure.
  auto fail = [&o](std::string message) {
    ::unlink(o.socket_path.c_str());
    return Error{std::move(message)};
  };
  if (::chmod(o.socket_path.c_str(), o.socket_mode) != 0) {
    return fail("cannot set the mode of " + o.socket_path + ": " + errno_text(errno));
  }
  if (!o.socket_group.empty()) {
    auto gid = group_id(o.socket_group);
    if (!gid) return fail(gid.error().message);
    if (::chown(o.socket_path.c_str(), static_cast<uid_t>(-1), *gid) != 0) {
      return fail("cannot set the group of " + o.socket_path + " to '" + o.socket_group +
                  "': " + errno_text(errno) + " (linelocd's user must be a member of that group)");
    }
  }
  if (::listen(out.fd.get(), SOMAXCONN) != 0)
    return fail("cannot listen on " + o.socket_path + ": " + errno_text(errno));
  struct stat st {};
  if (::stat(o.socket_path.c_str(), &st) != 0)
    return fail("cannot stat " + o.socket_path + ": " + errno_text(errno));
  out.bound_path = o.socket_path;
  out.device = st.st_dev;
  out.inode = st.st_ino;
  return out;
}

}  // namespace

Result<ListenSocket> open_listen_socket(const ServerOptions& o) {
  if (Status s = validate_server_options(o); !s) return s.error();
  if (o.systemd_activation) {
    const int n = sd_listen_fds(0);
    if (n < 0) return Error{"cannot read the sockets systemd passed (sd_listen_fds): " + errno_text(-n)};
    if (n > 1) {
      return Error{"systemd passed " + std::to_string(n) +
                   " sockets; linelocd.socket must have exactly one ListenStream="};
    }
    if (n == 1) {
      const int fd = SD_LISTEN_FDS_START;
      if (sd_is_socket_unix(fd, SOCK_STREAM, 1, nullptr, 0) <= 0) {
        return Error{"the socket systemd passed (fd " + std::to_string(fd) +
                     ") is not a listening UNIX stream socket (check ListenStream= in linelocd.socket)"};
      }
      const int flags = ::fcntl(fd, F_GETFL);
      if (flags < 0 || ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) != 0 ||
          ::fcntl(fd, F_SETFD, FD_CLOEXEC) != 0) {
        return Error{"cannot make systemd's socket non-blocking: " + errno_text(errno)};
      }
      ListenSocket out;
      out.fd.reset(fd);
      out.from_systemd = true;
      return out;
    }
  }
  return bind_own(o);
}

void remove_socket_file(const ListenSocket& socket) {
  if (socket.bound_path.empty()) return;
  struct stat st {};
  if (::lstat(socket.bound_path.c_str(), &st) != 0) return;
  if (st.st_dev == socket.device && st.st_ino == socket.inode) ::unlink(socket.bound_path.c_str());
}

}  // namespace lineloc::daemon
