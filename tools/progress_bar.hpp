// A one-line progress bar on stderr, drawn only when stderr is a terminal (logs stay clean).
#pragma once

#include <string>

namespace lineloc::tools {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  void update(int done, int total, const std::string& detail = "");
  void finish();

 private:
  std::string label_;
  bool enabled_ = false;
  bool finished_ = false;
};

}  // namespace lineloc::tools
