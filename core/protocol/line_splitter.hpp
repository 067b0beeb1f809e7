// Splits a byte stream into request lines of at most `max_line` bytes (DESIGN.md §5: 4096). Pure and
// incremental: the server feeds whatever read() returned. A line that grows past the limit is reported once,
// as soon as it does (a 1 MB line is refused after 4 KB, not buffered), and the rest of it is discarded up to
// its '\n'; the next line is read normally. Bytes are not interpreted, so binary garbage is just lines.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "core/protocol/messages.hpp"

namespace lineloc::protocol {

class LineSplitter {
 public:
  explicit LineSplitter(std::size_t max_line = kMaxRequestLine) : max_line_(max_line) {}

  // Calls on_line(std::string_view) for each complete line (without its '\n') and on_overlong() once for each
  // line longer than max_line, in stream order.
  template <typename OnLine, typename OnOverlong>
  void feed(std::string_view bytes, OnLine&& on_line, OnOverlong&& on_overlong) {
    while (!bytes.empty()) {
      const std::size_t newline = bytes.find('\n');
      const std::string_view segment = bytes.substr(0, newline);
      if (!discarding_) {
        if (partial_.size() + segment.size() > max_line_) {
          partial_.clear();
          discarding_ = true;
          on_overlong();
        } else {
          partial_.append(segment);
        }
      }
      if (newline == std::string_view::npos) return;
      if (!discarding_) {
        on_line(std::string_view(partial_));
        partial_.clear();
      }
      discarding_ = false;
      bytes.remove_prefix(newline + 1);
    }
  }

  // At the end of the stream: the unterminated last line, if there is one (and it was not too long).
  std::optional<std::string> finish() {
    std::optional<std::string> rest;
    if (!discarding_ && !partial_.empty()) rest = std::move(partial_);
    partial_.clear();
    discarding_ = false;
    return rest;
  }

  std::size_t buffered() const { return partial_.size(); }

 private:
  std::size_t max_line_;
  std::string partial_;
  bool discarding_ = false;
};

}  // namespace lineloc::protocol
