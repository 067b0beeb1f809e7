// The live relay of `lineloc ui`: ONE connection to linelocd, owned by one thread, that watches (with the
// v1.1 options particles 2000 and grid true, which a v1.0 daemon ignores), asks for STATUS every second and
// hands every line it reads, unchanged, to each subscribed browser's LiveQueue. While the daemon is absent
// it retries every second. Subscribers learn the connection's state from {"class":"UI",...} lines, the
// current one first.
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "tools/ui/live_queue.hpp"

namespace lineloc::tools::ui {

inline constexpr const char* kLiveWatchRequest =
    R"({"cmd":"watch","enable":true,"particles":2000,"grid":true})";
inline constexpr int kMaxLiveSubscribers = 16;

class LiveRelay {
 public:
  explicit LiveRelay(std::string socket_path);
  ~LiveRelay();  // stops the thread and closes every queue
  LiveRelay(const LiveRelay&) = delete;
  LiveRelay& operator=(const LiveRelay&) = delete;

  void start();
  void stop();

  // A new queue holding the current state line (and the daemon's VERSION when connected); nullptr when
  // kMaxLiveSubscribers are already subscribed or the relay stopped.
  std::shared_ptr<LiveQueue> subscribe();
  void unsubscribe(const std::shared_ptr<LiveQueue>& queue);

 private:
  void run();
  void broadcast(const std::string& line);
  void set_state(bool connected, const std::string& detail, const std::string& version_line);
  bool sleep_unless_stopped(int ms);

  std::string socket_path_;
  std::thread thread_;
  std::atomic<bool> stopping_{false};
  std::mutex wake_mutex_;
  std::condition_variable wake_;

  std::mutex mutex_;  // guards the fields below
  std::vector<std::shared_ptr<LiveQueue>> subscribers_;
  std::string state_line_;
  std::string version_line_;
  bool stopped_ = false;
};

}  // namespace lineloc::tools::ui
