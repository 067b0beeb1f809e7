#include "tools/socket_client.hpp"

#include <poll.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <utility>

namespace lineloc::tools {
namespace {

constexpr int kVersionTimeoutMs = 5000;
// A STATUS with many drivers is a few KB and a v1.1 PARTICLES line with 10000 samples ~0.5 MB; past this it
// is a runaway.
constexpr std::size_t kMaxServerLine = 4 << 20;

std::string how_to_start(const std::string& path) {
  return "is linelocd running? Start it with `sudo systemctl start linelocd`, or run it yourself with "
         "`linelocd --config config/sim.yaml --socket " +
         path + "`; point lineloc at another socket with --socket PATH or LINELOC_SOCKET";
}

}  // namespace

std::string resolve_socket_path(const std::string& option) {
  if (!option.empty()) return option;
  if (const char* env = ::getenv("LINELOC_SOCKET"); env != nullptr && *env != '\0') return env;
  return kDefaultSocketPath;
}

Result<SocketClient> SocketClient::connect(const std::string& path) {
  sockaddr_un addr{};
  if (path.empty() || path.size() >= sizeof addr.sun_path) {
    return Error{"socket path '" + path + "' must be 1.." + std::to_string(sizeof addr.sun_path - 1) +
                 " bytes"};
  }
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return Error{std::string("cannot create a socket: ") + std::strerror(errno)};
  SocketClient client(fd, path);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    const int e = errno;
    if (e == ENOENT || e == ECONNREFUSED) {
      return Error{"cannot connect to linelocd at " + path + ": " + std::strerror(e) + "; " +
                   how_to_start(path)};
    }
    if (e == EACCES) {
      return Error{"cannot connect to linelocd at " + path +
                   ": permission denied (the socket is for its group: add your user to it, e.g. "
                   "`sudo usermod -aG lineloc $USER`, and log in again)"};
    }
    return Error{"cannot connect to linelocd at " + path + ": " + std::strerror(e)};
  }
  std::string raw;
  auto first = client.read_message(kVersionTimeoutMs, &raw);
  if (!first) return Error{"no VERSION from " + path + ": " + first.error().message};
  if (const auto* error = std::get_if<protocol::ErrorMessage>(&*first)) {
    return Error{"linelocd at " + path + " refused the connection: " + error->message};
  }
  const auto* version = std::get_if<protocol::VersionMessage>(&*first);
  if (version == nullptr) return Error{path + " did not start with VERSION: " + raw};
  if (version->proto_major != protocol::kProtoMajor) {
    return Error{"linelocd at " + path + " speaks protocol " + std::to_string(version->proto_major) + "." +
                 std::to_string(version->proto_minor) + "; this lineloc speaks " +
                 std::to_string(protocol::kProtoMajor) + ".x"};
  }
  client.version_ = *version;
  client.version_line_ = raw;
  return client;
}

SocketClient::SocketClient(SocketClient&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      path_(std::move(other.path_)),
      buffer_(std::move(other.buffer_)),
      version_(std::move(other.version_)),
      version_line_(std::move(other.version_line_)) {}

SocketClient::~SocketClient() {
  if (fd_ >= 0) ::close(fd_);
}

Status SocketClient::send(const protocol::Request& request) {
  return send_line(protocol::encode_request(request));
}

Status SocketClient::send_line(std::string_view text) {
  std::string line(text);
  if (line.empty() || line.back() != '\n') line += '\n';
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::send(fd_, line.data() + done, line.size() - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return Error{"cannot send to linelocd at " + path_ + ": " + std::strerror(errno)};
    done += static_cast<std::size_t>(n);
  }
  return ok_status();
}

Result<std::string> SocketClient::read_line(int timeout_ms) {
  auto line = try_read_line(timeout_ms);
  if (!line) return line.error();
  if (!*line)
    return Error{"linelocd at " + path_ + " did not answer within " + std::to_string(timeout_ms) + " ms"};
  return std::move(**line);
}

Result<std::optional<std::string>> SocketClient::try_read_line(int timeout_ms) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms < 0 ? 0 : timeout_ms);
  for (;;) {
    if (const auto nl = buffer_.find('\n'); nl != std::string::npos) {
      std::string line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      return std::optional<std::string>(std::move(line));
    }
    if (buffer_.size() > kMaxServerLine) return Error{"a line from " + path_ + " is longer than 4 MB"};
    int wait = -1;
    if (timeout_ms >= 0) {
      wait = static_cast<int>(
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count());
      if (wait <= 0) return std::optional<std::string>();
    }
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, wait);
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) return Error{std::string("poll: ") + std::strerror(errno)};
    if (ready == 0) continue;  // the deadline check above reports it
    char chunk[16384];
    const ssize_t n = ::read(fd_, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return Error{"cannot read from linelocd at " + path_ + ": " + std::strerror(errno)};
    if (n == 0) {
      closed_ = true;
      return Error{"linelocd at " + path_ + " closed the connection"};
    }
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

Result<protocol::ServerMessage> SocketClient::read_message(int timeout_ms, std::string* raw) {
  auto line = read_line(timeout_ms);
  if (!line) return line.error();
  if (raw != nullptr) *raw = *line;
  auto message = protocol::parse_server_line(*line);
  if (!message)
    return Error{"linelocd at " + path_ + " sent a line lineloc cannot read (" + message.error().message +
                 ")"};
  return message;
}

}  // namespace lineloc::tools
