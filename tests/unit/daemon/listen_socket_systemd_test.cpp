// Socket activation: with LISTEN_PID/LISTEN_FDS naming this process, the listening socket is systemd's fd 3
// (used, not bound, never removed); anything but a listening UNIX stream socket there is a clear error.
// The test puts its own sockets at fd 3 and restores whatever was there.
#include <fcntl.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include "daemon/server/listen_socket.hpp"
#include "tests/unit/daemon/pose_server_rig.hpp"

namespace lineloc::daemon::testing {
namespace {

// Installs `fd` as fd 3 with the systemd environment for this process; undoes both on destruction.
class FakeSocketActivation {
 public:
  explicit FakeSocketActivation(int fd) {
    if (fd != 3) {                               // fd 3 is `fd` itself when it was free
      saved_ = ::fcntl(3, F_DUPFD_CLOEXEC, 10);  // -1 when fd 3 was not open
      ::dup2(fd, 3);
      ::close(fd);
    }
    ::setenv("LISTEN_PID", std::to_string(::getpid()).c_str(), 1);
    ::setenv("LISTEN_FDS", "1", 1);
  }
  ~FakeSocketActivation() {
    ::unsetenv("LISTEN_PID");
    ::unsetenv("LISTEN_FDS");
    if (saved_ >= 0) {
      ::dup2(saved_, 3);
      ::close(saved_);
    } else {
      ::close(3);
    }
  }

 private:
  int saved_ = -1;
};

TEST(ListenSocketSystemd, UsesTheSocketSystemdPassed) {
  TempDir dir;
  const std::string path = dir.path + "/activated.sock";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, path.c_str(), sizeof addr.sun_path - 1);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  ASSERT_EQ(::listen(fd, 4), 0);
  FakeSocketActivation activation(fd);
  ServerOptions o;
  o.socket_path = dir.path + "/not-used.sock";
  {
    auto socket = open_listen_socket(o);
    ASSERT_TRUE(socket.ok()) << socket.error().message;
    EXPECT_TRUE(socket->from_systemd);
    EXPECT_TRUE(socket->bound_path.empty());
    EXPECT_FALSE(std::filesystem::exists(o.socket_path));
    TestClient client(path);
    EXPECT_TRUE(client.connected());
    remove_socket_file(*socket);
    EXPECT_TRUE(std::filesystem::exists(path)) << "systemd's socket file was removed";
    socket->fd = UniqueFd();  // closes fd 3; the activation restores it
  }
}

TEST(ListenSocketSystemd, RefusesSomethingElseAtFdThree) {
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  ::close(pipe_fds[1]);
  FakeSocketActivation activation(pipe_fds[0]);
  ServerOptions o;
  auto socket = open_listen_socket(o);
  ASSERT_FALSE(socket.ok());
  EXPECT_NE(socket.error().message.find("not a listening UNIX stream socket"), std::string::npos)
      << socket.error().message;
}

}  // namespace
}  // namespace lineloc::daemon::testing
