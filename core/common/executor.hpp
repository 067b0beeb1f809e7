// Data-parallel loops in core/ go through an Executor the caller injects (DESIGN.md §1): core owns no
// threads. SerialExecutor runs inline (tests, determinism checks); OpenCvExecutor uses cv::parallel_for_,
// whose thread pool belongs to OpenCV and is sized by cv::setNumThreads.
#pragma once

#include <functional>

namespace lineloc {

class Executor {
 public:
  virtual ~Executor() = default;
  // Calls body(begin, end) over disjoint chunks covering [0, n). Chunks may run concurrently, so body must
  // only write to state owned by its own indices. Results must not depend on how [0, n) is chunked.
  virtual void parallel_for(int n, const std::function<void(int begin, int end)>& body) const = 0;
  // The same for a few heavy tasks (the headings of a map-wide search): each index may be its own chunk,
  // whatever the executor's smallest useful chunk for light loops is.
  virtual void parallel_tasks(int n, const std::function<void(int begin, int end)>& body) const = 0;
};

class SerialExecutor final : public Executor {
 public:
  void parallel_for(int n, const std::function<void(int, int)>& body) const override {
    if (n > 0) body(0, n);
  }
  void parallel_tasks(int n, const std::function<void(int, int)>& body) const override {
    if (n > 0) body(0, n);
  }
};

class OpenCvExecutor final : public Executor {
 public:
  // min_chunk: smallest useful chunk (avoids scheduling overhead on tiny loops).
  explicit OpenCvExecutor(int min_chunk = 256) : min_chunk_(min_chunk) {}
  void parallel_for(int n, const std::function<void(int, int)>& body) const override;
  void parallel_tasks(int n, const std::function<void(int, int)>& body) const override;

 private:
  int min_chunk_;
};

// The process-wide default used when a component is not given one: serial.
const Executor& serial_executor();

}  // namespace lineloc
