#include "tools/ui/live_relay.hpp"

#include <algorithm>
#include <chrono>

#include "tools/socket_client.hpp"

namespace lineloc::tools::ui {
namespace {

constexpr int kRetryMs = 1000;
constexpr int kStatusPeriodMs = 1000;
constexpr const char* kStatusRequest = R"({"cmd":"status"})";

}  // namespace

LiveRelay::LiveRelay(std::string socket_path) : socket_path_(std::move(socket_path)) {}

LiveRelay::~LiveRelay() { stop(); }

void LiveRelay::start() {
  thread_ = std::thread([this] { run(); });
}

void LiveRelay::stop() {
  stopping_ = true;
  { std::lock_guard lock(wake_mutex_); }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(mutex_);
  stopped_ = true;
  for (const auto& q : subscribers_) q->close();
  subscribers_.clear();
}

std::shared_ptr<LiveQueue> LiveRelay::subscribe() {
  std::lock_guard lock(mutex_);
  if (stopped_ || subscribers_.size() >= static_cast<std::size_t>(kMaxLiveSubscribers)) return nullptr;
  auto queue = std::make_shared<LiveQueue>();
  if (!state_line_.empty()) queue->push(state_line_);
  if (!version_line_.empty()) queue->push(version_line_);
  subscribers_.push_back(queue);
  return queue;
}

void LiveRelay::unsubscribe(const std::shared_ptr<LiveQueue>& queue) {
  std::lock_guard lock(mutex_);
  subscribers_.erase(std::remove(subscribers_.begin(), subscribers_.end(), queue), subscribers_.end());
}

void LiveRelay::broadcast(const std::string& line) {
  std::lock_guard lock(mutex_);
  for (const auto& q : subscribers_) q->push(line);  // never blocks: a slow client loses its oldest lines
}

void LiveRelay::set_state(bool connected, const std::string& detail, const std::string& version_line) {
  const std::string line = ui_state_line(connected, detail);
  std::lock_guard lock(mutex_);
  version_line_ = version_line;
  if (line == state_line_) return;  // announce changes only: a retry that fails the same way is no news
  state_line_ = line;
  for (const auto& q : subscribers_) {
    q->push(line);
    if (!version_line.empty()) q->push(version_line);  // under the lock: new subscribers get it once too
  }
}

bool LiveRelay::sleep_unless_stopped(int ms) {
  std::unique_lock lock(wake_mutex_);
  return !wake_.wait_for(lock, std::chrono::milliseconds(ms), [this] { return stopping_.load(); });
}

void LiveRelay::run() {
  using Clock = std::chrono::steady_clock;
  while (!stopping_) {
    auto client = SocketClient::connect(socket_path_);
    if (!client) {
      set_state(false, client.error().message, "");
      sleep_unless_stopped(kRetryMs);
      continue;
    }
    const auto& v = client->version();
    set_state(true,
              "linelocd " + v.release + " at " + socket_path_ + " (protocol " +
                  std::to_string(v.proto_major) + "." + std::to_string(v.proto_minor) + ")",
              client->version_line());
    std::string failure;
    if (Status s = client->send_line(kLiveWatchRequest); !s) failure = s.error().message;
    auto next_status = Clock::now();
    // The read waits at most 100 ms so that stop() is seen quickly.
    while (failure.empty() && !stopping_) {
      if (Clock::now() >= next_status) {
        if (Status s = client->send_line(kStatusRequest); !s) {
          failure = s.error().message;
          break;
        }
        next_status += std::chrono::milliseconds(kStatusPeriodMs);
        if (next_status < Clock::now())
          next_status = Clock::now() + std::chrono::milliseconds(kStatusPeriodMs);
      }
      auto line = client->try_read_line(100);
      if (!line) {
        failure = line.error().message;
        break;
      }
      if (*line) broadcast(**line);
    }
    if (stopping_) break;
    set_state(false, failure, "");
    sleep_unless_stopped(kRetryMs);
  }
}

}  // namespace lineloc::tools::ui
