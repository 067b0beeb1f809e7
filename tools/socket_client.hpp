// The client side of socket protocol v1 for the `lineloc` socket commands: connect to linelocd's socket,
// check its VERSION, send requests and read server lines. Uses core/protocol only (tools/ never includes
// daemon/). Blocking, one connection, the calling thread.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/common/result.hpp"
#include "core/protocol/codec.hpp"

namespace lineloc::tools {

inline constexpr const char* kDefaultSocketPath = "/run/lineloc/lineloc.sock";

// --socket when given, else $LINELOC_SOCKET when set, else the default path.
std::string resolve_socket_path(const std::string& option);

class SocketClient {
 public:
  // Connects and reads the VERSION line (a server of another major version is an error). When nothing
  // listens, the error names the path and says how to start the daemon.
  static Result<SocketClient> connect(const std::string& path);

  SocketClient(SocketClient&& other) noexcept;
  SocketClient& operator=(SocketClient&&) = delete;
  SocketClient(const SocketClient&) = delete;
  ~SocketClient();

  const protocol::VersionMessage& version() const { return version_; }
  // True once the daemon has closed the connection (a read returned end of file).
  bool closed() const { return closed_; }

  Status send(const protocol::Request& request);
  // Sends one request line as it is (a '\n' is appended): for fields this build's codec does not know yet,
  // such as the v1.1 watch options of `lineloc ui`, which a v1.0 daemon ignores.
  Status send_line(std::string_view line);
  // The VERSION line exactly as the daemon sent it (without '\n').
  const std::string& version_line() const { return version_line_; }
  // The next line (without '\n'). timeout_ms < 0 waits for ever. Errors: the daemon closed the connection,
  // the timeout passed, the socket failed.
  Result<std::string> read_line(int timeout_ms);
  // Like read_line, but a timeout is not an error: nullopt when no whole line came within timeout_ms.
  Result<std::optional<std::string>> try_read_line(int timeout_ms);
  // The next line parsed; `raw` receives the line itself.
  Result<protocol::ServerMessage> read_message(int timeout_ms, std::string* raw = nullptr);

 private:
  SocketClient(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  int fd_ = -1;
  std::string path_;
  std::string buffer_;
  bool closed_ = false;
  protocol::VersionMessage version_;
  std::string version_line_;
};

}  // namespace lineloc::tools
