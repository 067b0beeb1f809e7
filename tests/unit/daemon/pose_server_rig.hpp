// Test rig for the pose server: a fake PoseService, a temporary socket folder, the server on its own thread,
// and blocking test clients that read lines with generous deadlines (content is asserted, never timing).
#pragma once

#include <gtest/gtest.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/protocol/codec.hpp"
#include "daemon/server/pose_server.hpp"

namespace lineloc::daemon::testing {

constexpr auto kDeadline = std::chrono::seconds(20);

class FakePoseService : public PoseService {
 public:
  std::optional<protocol::PoseMessage> latest_pose() const override {
    std::lock_guard lock(mutex_);
    return pose_;
  }
  protocol::StatusMessage status() const override {
    protocol::StatusMessage s;
    s.profile = "sim";
    s.state = "ok";
    s.drivers.push_back({"odometry", "unix", "ok", 100, 5, 0, 0, 0, 0, 0.01, ""});
    return s;
  }
  Status set_pose(const protocol::SetPoseRequest& request) override {
    std::lock_guard lock(mutex_);
    if (!refusal_.empty()) return Error{refusal_};
    set_poses_.push_back(request);
    return ok_status();
  }
  Status global() override {
    std::lock_guard lock(mutex_);
    if (!refusal_.empty()) return Error{refusal_};
    ++globals_;
    return ok_status();
  }

  void set_latest(const protocol::PoseMessage& pose) {
    std::lock_guard lock(mutex_);
    pose_ = pose;
  }
  void refuse_with(std::string message) {
    std::lock_guard lock(mutex_);
    refusal_ = std::move(message);
  }
  std::vector<protocol::SetPoseRequest> set_poses() const {
    std::lock_guard lock(mutex_);
    return set_poses_;
  }
  int globals() const {
    std::lock_guard lock(mutex_);
    return globals_;
  }

 private:
  mutable std::mutex mutex_;
  std::optional<protocol::PoseMessage> pose_;
  std::string refusal_;
  std::vector<protocol::SetPoseRequest> set_poses_;
  int globals_ = 0;
};

struct TempDir {
  std::string path;
  TempDir() {
    char pattern[] = "/tmp/lineloc-srv-XXXXXX";
    path = ::mkdtemp(pattern) ? pattern : "";
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

inline protocol::PoseMessage pose_with_seq(uint64_t seq) {
  protocol::PoseMessage p;
  p.seq = seq;
  p.t = 1.7e9 + static_cast<double>(seq);
  p.t_mono = static_cast<double>(seq);
  p.x = static_cast<double>(seq) * 0.1;
  p.cov = {0.01, 0, 0, 0, 0.01, 0, 0, 0, 0.001};
  p.particles = 1000;
  return p;
}

// Polls `condition` until it holds or the deadline passes.
inline bool eventually(const std::function<bool()>& condition) {
  const auto end = std::chrono::steady_clock::now() + kDeadline;
  while (std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return condition();
}

class TestClient {
 public:
  explicit TestClient(const std::string& path) {
    fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, path.c_str(), sizeof addr.sun_path - 1);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  }
  ~TestClient() {
    if (fd_ >= 0) ::close(fd_);
  }
  TestClient(const TestClient&) = delete;
  TestClient& operator=(const TestClient&) = delete;

  bool connected() const { return connected_; }
  int fd() const { return fd_; }

  bool send(std::string_view bytes) {
    while (!bytes.empty()) {
      const ssize_t n = ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
      if (n <= 0) return false;
      bytes.remove_prefix(static_cast<std::size_t>(n));
    }
    return true;
  }

  // The next line without its '\n'; nullopt on EOF, error or the deadline.
  std::optional<std::string> read_line() {
    const auto end = std::chrono::steady_clock::now() + kDeadline;
    for (;;) {
      if (const auto nl = buffer_.find('\n'); nl != std::string::npos) {
        std::string line = buffer_.substr(0, nl);
        buffer_.erase(0, nl + 1);
        return line;
      }
      if (eof_) return std::nullopt;
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
      char chunk[8192];
      const ssize_t n = ::read(fd_, chunk, sizeof chunk);
      if (n <= 0) {
        eof_ = true;
      } else {
        buffer_.append(chunk, static_cast<std::size_t>(n));
      }
    }
  }

  // The next line parsed as a server message (a failed test when there is none or it does not parse).
  std::optional<protocol::ServerMessage> read_message() {
    auto line = read_line();
    if (!line) return std::nullopt;
    auto parsed = protocol::parse_server_line(*line);
    EXPECT_TRUE(parsed.ok()) << (parsed.ok() ? "" : parsed.error().message) << ": " << *line;
    if (!parsed) return std::nullopt;
    return *parsed;
  }

  // The ERROR message of the next line; empty when the next line is something else.
  std::string read_error() {
    auto m = read_message();
    if (!m || !std::holds_alternative<protocol::ErrorMessage>(*m)) return "";
    return std::get<protocol::ErrorMessage>(*m).message;
  }

  // True when the server closes the connection after whatever lines are still pending.
  bool reaches_eof() {
    while (read_line()) {
    }
    return eof_;
  }

 private:
  int fd_ = -1;
  bool connected_ = false;
  bool eof_ = false;
  std::string buffer_;
};

// The server running on its own thread; stopped and joined on destruction.
class RunningServer {
 public:
  explicit RunningServer(ServerOptions options = {}) {
    options.socket_path = dir.path + "/lineloc.sock";
    options.release = "test-1.0";
    options.systemd_activation = false;
    auto created = PoseServer::create(std::move(options), service);
    if (!created) {
      error = created.error().message;
      return;
    }
    server = std::move(*created);
    thread = std::thread([this] { run_status = server->run(); });
  }
  ~RunningServer() {
    if (server) {
      server->stop();
      thread.join();
    }
  }
  std::string path() const { return dir.path + "/lineloc.sock"; }

  // A client that has read its VERSION line.
  std::unique_ptr<TestClient> connect() {
    auto client = std::make_unique<TestClient>(path());
    EXPECT_TRUE(client->connected());
    auto version = client->read_message();
    EXPECT_TRUE(version && std::holds_alternative<protocol::VersionMessage>(*version));
    return client;
  }

  TempDir dir;
  FakePoseService service;
  std::unique_ptr<PoseServer> server;
  std::string error;
  std::thread thread;
  Status run_status = ok_status();
};

}  // namespace lineloc::daemon::testing
