#include "daemon/process/realtime_options.hpp"

#include <string>

namespace lineloc::daemon {

Status validate_realtime_options(const RealtimeOptions& options, std::string_view where) {
  const std::string at(where);
  if (options.priority < 0 || options.priority > kMaxFifoPriority) {
    return Error{at + ".priority: " + std::to_string(options.priority) +
                 " is out of range (0 leaves SCHED_OTHER, 1.." + std::to_string(kMaxFifoPriority) +
                 " is SCHED_FIFO)"};
  }
  for (std::size_t i = 0; i < options.cpus.size(); ++i) {
    const int cpu = options.cpus[i];
    const std::string key = at + ".cpus[" + std::to_string(i) + "]: ";
    if (cpu < 0) return Error{key + std::to_string(cpu) + " is negative (CPUs are numbered from 0)"};
    if (cpu > kMaxCpuIndex) {
      return Error{key + std::to_string(cpu) + " is beyond the largest CPU number supported (" +
                   std::to_string(kMaxCpuIndex) + ")"};
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (options.cpus[j] == cpu) return Error{key + "CPU " + std::to_string(cpu) + " is listed twice"};
    }
  }
  return ok_status();
}

}  // namespace lineloc::daemon
