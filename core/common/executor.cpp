#include "core/common/executor.hpp"

#include <algorithm>
#include <opencv2/core/utility.hpp>

namespace lineloc {

void OpenCvExecutor::parallel_for(int n, const std::function<void(int, int)>& body) const {
  if (n <= 0) return;
  const int chunks = std::max(1, n / std::max(1, min_chunk_));
  if (chunks == 1) {
    body(0, n);
    return;
  }
  cv::parallel_for_(cv::Range(0, chunks), [&](const cv::Range& r) {
    const int begin = static_cast<int>(static_cast<long>(r.start) * n / chunks);
    const int end = static_cast<int>(static_cast<long>(r.end) * n / chunks);
    body(begin, end);
  });
}

void OpenCvExecutor::parallel_tasks(int n, const std::function<void(int, int)>& body) const {
  if (n <= 0) return;
  // One stripe per task: the pool takes them as its threads come free, so uneven tasks still balance.
  cv::parallel_for_(
      cv::Range(0, n), [&](const cv::Range& r) { body(r.start, r.end); }, n);
}

const Executor& serial_executor() {
  static const SerialExecutor kSerial;
  return kSerial;
}

}  // namespace lineloc
