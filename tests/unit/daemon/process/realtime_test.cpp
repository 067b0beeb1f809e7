#include "daemon/process/realtime.hpp"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <thread>

#include "tests/unit/daemon/process/capabilities.hpp"

namespace lineloc::daemon {
namespace {

using ::lineloc::testing::drop_capability_on_this_thread;
using ::lineloc::testing::on_new_thread;

std::string current_thread_name() {
  char name[16] = {};
  pthread_getname_np(pthread_self(), name, sizeof name);
  return name;
}

std::vector<int> thread_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  pthread_getaffinity_np(pthread_self(), sizeof set, &set);
  std::vector<int> out;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (CPU_ISSET(cpu, &set)) out.push_back(cpu);
  }
  return out;
}

// Lowers a soft limit for the test's duration (the process-wide limit; each test runs in its own process).
class SoftLimit {
 public:
  SoftLimit(int resource, rlim_t value) : resource_(resource) {
    getrlimit(resource_, &saved_);
    rlimit lowered = saved_;
    lowered.rlim_cur = value;
    ok_ = setrlimit(resource_, &lowered) == 0;
  }
  ~SoftLimit() { setrlimit(resource_, &saved_); }
  bool ok() const { return ok_; }

 private:
  int resource_;
  rlimit saved_{};
  bool ok_ = false;
};

TEST(ApplyThreadOptions, NamesTheThreadCutToTheKernelLimit) {
  std::vector<std::string> notes;
  std::string name, long_name;
  on_new_thread([&] {
    notes = apply_thread_options("camera", {});
    name = current_thread_name();
  });
  on_new_thread([&] {
    auto more = apply_thread_options("localization-worker", {});
    notes.insert(notes.end(), more.begin(), more.end());
    long_name = current_thread_name();
  });
  EXPECT_TRUE(notes.empty()) << notes.front();
  EXPECT_EQ(name, "camera");
  EXPECT_EQ(long_name, "localization-wo");
}

TEST(ApplyThreadOptions, PinsTheThreadToTheGivenCpus) {
  const int allowed = thread_cpus().front();  // a CI runner's cpuset need not hold CPU 0
  std::vector<std::string> notes;
  std::vector<int> cpus;
  on_new_thread([&] {
    notes = apply_thread_options("camera", {0, {allowed}});
    cpus = thread_cpus();
  });
  EXPECT_TRUE(notes.empty()) << notes.front();
  EXPECT_EQ(cpus, std::vector<int>{allowed});
}

TEST(ApplyThreadOptions, NamesACpuThisMachineDoesNotHave) {
  const int allowed = thread_cpus().front();
  std::vector<std::string> partly, none;
  std::vector<int> cpus;
  on_new_thread([&] {
    partly = apply_thread_options("camera", {0, {1000, allowed}});
    cpus = thread_cpus();
  });
  on_new_thread([&] { none = apply_thread_options("pantilt", {0, {1000}}); });
  ASSERT_EQ(partly.size(), 1u);
  EXPECT_EQ(partly[0], "CPU 1000 not available for camera (it runs on CPUs " + std::to_string(allowed) + ")");
  EXPECT_EQ(cpus, std::vector<int>{allowed});
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(none[0].rfind("CPU affinity 1000 refused for pantilt: Invalid argument (it keeps CPUs ", 0), 0u)
      << none[0];
}

TEST(ApplyThreadOptions, ARefusedPriorityIsANoteAndTheThreadStaysOrdinary) {
  SoftLimit rtprio(RLIMIT_RTPRIO, 0);
  ASSERT_TRUE(rtprio.ok());
  std::vector<std::string> notes;
  int policy = -1;
  bool dropped = false;
  on_new_thread([&] {
    dropped = drop_capability_on_this_thread(CAP_SYS_NICE);
    if (!dropped) return;
    notes = apply_thread_options("camera", {40, {}});
    sched_param param{};
    pthread_getschedparam(pthread_self(), &policy, &param);
  });
  ASSERT_TRUE(dropped);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], "SCHED_FIFO 40 refused for camera: Operation not permitted (RLIMIT_RTPRIO 0)");
  EXPECT_EQ(policy, SCHED_OTHER);
}

TEST(ApplyThreadOptions, AGrantedPriorityMakesTheThreadFifo) {
  std::vector<std::string> notes;
  int policy = -1;
  sched_param param{};
  on_new_thread([&] {
    notes = apply_thread_options("camera", {10, {}});
    pthread_getschedparam(pthread_self(), &policy, &param);
  });
  if (!notes.empty()) {  // an unprivileged run: the refusal must say so, and nothing changed
    EXPECT_EQ(notes[0].rfind("SCHED_FIFO 10 refused for camera: ", 0), 0u) << notes[0];
    EXPECT_EQ(policy, SCHED_OTHER);
    GTEST_SKIP() << notes[0];
  }
  EXPECT_EQ(policy, SCHED_FIFO);
  EXPECT_EQ(param.sched_priority, 10);
}

TEST(LockAllMemory, ARefusalIsANoteWithTheLimit) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "the sanitizers replace mlockall with a no-op that succeeds";
#endif
  SoftLimit memlock(RLIMIT_MEMLOCK, 0);
  ASSERT_TRUE(memlock.ok());
  std::optional<std::string> note;
  bool dropped = false;
  on_new_thread([&] {
    // Without CAP_IPC_LOCK and with a zero limit mlockall fails at once (EPERM) and locks nothing; the
    // granted case is not run here (it would lock the sanitizers' shadow memory).
    dropped = drop_capability_on_this_thread(CAP_IPC_LOCK);
    if (dropped) note = lock_all_memory();
  });
  ASSERT_TRUE(dropped);
  ASSERT_TRUE(note.has_value());
  EXPECT_EQ(*note, "mlockall refused: Operation not permitted (RLIMIT_MEMLOCK 0 bytes)");
}

TEST(RealtimeReport, KeepsEachNoteOnceAndHandsOutNewOnesOnce) {
  RealtimeReport report;
  EXPECT_EQ(report.summary(), "");
  report.add(
      std::vector<std::string>{"SCHED_FIFO 40 refused for camera: x", "CPU 7 not available for camera"});
  report.add(std::optional<std::string>{"mlockall refused: y"});
  report.add(std::optional<std::string>{});
  EXPECT_EQ(report.take_unlogged().size(), 3u);
  EXPECT_TRUE(report.take_unlogged().empty());
  report.add(
      std::vector<std::string>{"SCHED_FIFO 40 refused for camera: x", "SCHED_FIFO 30 refused for can: x"});
  EXPECT_EQ(report.take_unlogged(), std::vector<std::string>{"SCHED_FIFO 30 refused for can: x"});
  EXPECT_EQ(report.summary(),
            "SCHED_FIFO 40 refused for camera: x; CPU 7 not available for camera; mlockall refused: y; "
            "SCHED_FIFO 30 refused for can: x");
}

TEST(RealtimeReport, ThreadsAddWhileTheMainLoopReads) {
  RealtimeReport report;
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&report, i] {
      for (int k = 0; k < 50; ++k)
        report.add(std::vector<std::string>{"note " + std::to_string(i * 100 + k)});
    });
  }
  std::size_t taken = 0;
  for (int k = 0; k < 100; ++k) taken += report.take_unlogged().size();
  for (std::thread& t : threads) t.join();
  taken += report.take_unlogged().size();
  EXPECT_EQ(taken, 200u);
}

TEST(DescribeCpus, CompressesRuns) {
  EXPECT_EQ(describe_cpus({0, 1, 2, 3, 6, 8, 9}), "0-3,6,8-9");
  EXPECT_EQ(describe_cpus({5}), "5");
  EXPECT_EQ(describe_cpus({}), "none");
}

}  // namespace
}  // namespace lineloc::daemon
