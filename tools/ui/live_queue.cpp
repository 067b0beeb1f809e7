#include "tools/ui/live_queue.hpp"

#include <nlohmann/json.hpp>

namespace lineloc::tools::ui {

std::string sse_event(std::string_view line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  std::string event;
  event.reserve(line.size() + 8);
  event += "data: ";
  event += line;
  event += "\n\n";
  return event;
}

std::string ui_state_line(bool connected, const std::string& detail) {
  nlohmann::ordered_json j;
  j["class"] = "UI";
  j["daemon"] = connected ? "connected" : "absent";
  j["detail"] = detail;
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string ui_dropped_line(std::uint64_t dropped) {
  nlohmann::ordered_json j;
  j["class"] = "UI";
  j["dropped"] = dropped;
  return j.dump();
}

void LiveQueue::push(std::string line) {
  {
    std::lock_guard lock(mutex_);
    if (closed_) return;
    bytes_ += line.size();
    lines_.push_back(std::move(line));
    while (lines_.size() > 1 && (lines_.size() > limits_.max_lines || bytes_ > limits_.max_bytes)) {
      bytes_ -= lines_.front().size();
      lines_.pop_front();
      ++dropped_;
    }
  }
  ready_.notify_one();
}

std::vector<std::string> LiveQueue::pop_all(std::chrono::milliseconds timeout, std::uint64_t* dropped) {
  std::unique_lock lock(mutex_);
  ready_.wait_for(lock, timeout, [this] { return closed_ || !lines_.empty(); });
  std::vector<std::string> out;
  if (dropped != nullptr) *dropped = dropped_;
  dropped_ = 0;
  if (closed_) return out;
  out.assign(std::make_move_iterator(lines_.begin()), std::make_move_iterator(lines_.end()));
  lines_.clear();
  bytes_ = 0;
  return out;
}

void LiveQueue::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
    lines_.clear();
    bytes_ = 0;
  }
  ready_.notify_all();
}

bool LiveQueue::closed() const {
  std::lock_guard lock(mutex_);
  return closed_;
}

}  // namespace lineloc::tools::ui
