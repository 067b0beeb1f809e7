#include "daemon/process/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace lineloc::daemon {
namespace {

std::string soft_limit(int resource, bool bytes) {
  rlimit limit{};
  if (getrlimit(resource, &limit) != 0) return "unknown";
  if (limit.rlim_cur == RLIM_INFINITY) return "unlimited";
  if (!bytes) return std::to_string(limit.rlim_cur);
  if (limit.rlim_cur >= (1u << 20) && limit.rlim_cur % (1u << 20) == 0) {
    return std::to_string(limit.rlim_cur >> 20) + " MiB";
  }
  if (limit.rlim_cur >= 1024 && limit.rlim_cur % 1024 == 0)
    return std::to_string(limit.rlim_cur >> 10) + " KiB";
  return std::to_string(limit.rlim_cur) + " bytes";
}

std::vector<int> cpus_in(const cpu_set_t& set) {
  std::vector<int> out;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (CPU_ISSET(cpu, &set)) out.push_back(cpu);
  }
  return out;
}

std::vector<int> current_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (pthread_getaffinity_np(pthread_self(), sizeof set, &set) != 0) return {};
  return cpus_in(set);
}

// Sets the affinity; the kernel silently drops CPUs outside the cpuset, so the result is read back and every
// requested CPU that did not make it is named.
void apply_affinity(const std::string& name, const std::vector<int>& requested,
                    std::vector<std::string>& notes) {
  cpu_set_t set;
  CPU_ZERO(&set);
  for (const int cpu : requested) CPU_SET(cpu, &set);
  std::vector<int> wanted = requested;
  std::sort(wanted.begin(), wanted.end());
  if (const int e = pthread_setaffinity_np(pthread_self(), sizeof set, &set); e != 0) {
    notes.push_back("CPU affinity " + describe_cpus(wanted) + " refused for " + name + ": " +
                    std::strerror(e) + " (it keeps CPUs " + describe_cpus(current_cpus()) + ")");
    return;
  }
  const std::vector<int> got = current_cpus();
  std::vector<int> missing;
  std::set_difference(wanted.begin(), wanted.end(), got.begin(), got.end(), std::back_inserter(missing));
  if (!missing.empty()) {
    notes.push_back("CPU " + describe_cpus(missing) + " not available for " + name + " (it runs on CPUs " +
                    describe_cpus(got) + ")");
  }
}

void apply_priority(const std::string& name, int priority, std::vector<std::string>& notes) {
  sched_param param{};
  param.sched_priority = priority;
  if (const int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param); e != 0) {
    notes.push_back("SCHED_FIFO " + std::to_string(priority) + " refused for " + name + ": " +
                    std::strerror(e) + " (RLIMIT_RTPRIO " + soft_limit(RLIMIT_RTPRIO, false) + ")");
  }
}

}  // namespace

std::vector<std::string> apply_thread_options(std::string_view thread_name, const RealtimeOptions& options) {
  std::vector<std::string> notes;
  const std::string name(thread_name);
  const std::string kernel_name = name.substr(0, 15);  // TASK_COMM_LEN - 1; longer names fail with ERANGE
  if (const int e = pthread_setname_np(pthread_self(), kernel_name.c_str()); e != 0) {
    notes.push_back("thread name " + kernel_name + " refused: " + std::strerror(e));
  }
  if (!options.cpus.empty()) apply_affinity(name, options.cpus, notes);
  if (options.priority > 0) apply_priority(name, options.priority, notes);
  return notes;
}

std::optional<std::string> lock_all_memory() {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) return std::nullopt;
  const int e = errno;
  return "mlockall refused: " + std::string(std::strerror(e)) + " (RLIMIT_MEMLOCK " +
         soft_limit(RLIMIT_MEMLOCK, true) + ")";
}

void RealtimeReport::add(const std::vector<std::string>& notes) {
  std::lock_guard lock(mutex_);
  for (const std::string& note : notes) {
    if (std::find(notes_.begin(), notes_.end(), note) == notes_.end()) notes_.push_back(note);
  }
}

void RealtimeReport::add(const std::optional<std::string>& note) {
  if (note) add(std::vector<std::string>{*note});
}

std::vector<std::string> RealtimeReport::take_unlogged() {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out(notes_.begin() + static_cast<std::ptrdiff_t>(logged_), notes_.end());
  logged_ = notes_.size();
  return out;
}

std::string RealtimeReport::summary() const {
  std::lock_guard lock(mutex_);
  std::string out;
  for (const std::string& note : notes_) {
    if (!out.empty()) out += "; ";
    out += note;
  }
  return out;
}

std::string describe_cpus(const std::vector<int>& cpus) {
  std::string out;
  for (std::size_t i = 0; i < cpus.size();) {
    std::size_t j = i;
    while (j + 1 < cpus.size() && cpus[j + 1] == cpus[j] + 1) ++j;
    if (!out.empty()) out += ",";
    out += std::to_string(cpus[i]);
    if (j > i) out += "-" + std::to_string(cpus[j]);
    i = j + 1;
  }
  return out.empty() ? "none" : out;
}

}  // namespace lineloc::daemon
