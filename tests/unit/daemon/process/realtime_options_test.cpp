#include "daemon/process/realtime_options.hpp"

#include <gtest/gtest.h>

namespace lineloc::daemon {
namespace {

std::string realtime_error(const RealtimeOptions& options) {
  const Status s = validate_realtime_options(options, "threads.camera");
  return s.ok() ? "" : s.error().message;
}

TEST(RealtimeOptions, AcceptsTheDefaultsAndTheFullRange) {
  EXPECT_EQ(realtime_error({}), "");
  EXPECT_EQ(realtime_error({1, {0}}), "");
  EXPECT_EQ(realtime_error({99, {0, 1, 1023}}), "");
}

TEST(RealtimeOptions, RejectsAPriorityOutOfRange) {
  EXPECT_EQ(realtime_error({-1, {}}),
            "threads.camera.priority: -1 is out of range (0 leaves SCHED_OTHER, 1..99 is SCHED_FIFO)");
  EXPECT_EQ(realtime_error({100, {}}),
            "threads.camera.priority: 100 is out of range (0 leaves SCHED_OTHER, 1..99 is SCHED_FIFO)");
}

TEST(RealtimeOptions, RejectsBadCpuNumbers) {
  EXPECT_EQ(realtime_error({0, {0, -2}}),
            "threads.camera.cpus[1]: -2 is negative (CPUs are numbered from 0)");
  EXPECT_EQ(realtime_error({0, {1024}}),
            "threads.camera.cpus[0]: 1024 is beyond the largest CPU number supported (1023)");
  EXPECT_EQ(realtime_error({0, {1, 2, 1}}), "threads.camera.cpus[2]: CPU 1 is listed twice");
}

}  // namespace
}  // namespace lineloc::daemon
