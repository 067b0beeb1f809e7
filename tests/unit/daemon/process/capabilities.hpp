// Dropping a capability from the calling thread's effective set (capabilities are per thread on Linux), so a
// test run as root sees the refusals an unprivileged daemon gets. The thread can not get it back by accident
// within the test; run the body on a thread of its own so the rest of the test binary keeps its privileges.
#pragma once

#include <linux/capability.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <thread>

namespace lineloc::testing {

// False when `capability` is still effective afterwards.
inline bool drop_capability_on_this_thread(int capability) {
  __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
  __user_cap_data_struct data[2] = {};
  if (syscall(SYS_capget, &header, data) != 0) return false;
  data[capability / 32].effective &= ~(1u << (capability % 32));
  if (syscall(SYS_capset, &header, data) != 0) return false;
  if (syscall(SYS_capget, &header, data) != 0) return false;
  return (data[capability / 32].effective & (1u << (capability % 32))) == 0;
}

// Runs `body` on a fresh thread and waits for it.
template <typename Body>
void on_new_thread(Body body) {
  std::thread t(body);
  t.join();
}

}  // namespace lineloc::testing
