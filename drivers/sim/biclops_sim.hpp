// A simulated Biclops on a pseudo-terminal: the driver opens `path()` like /dev/ttyUSB0 and talks to a
// BiclopsSimDevice through the pty master, in real time, from the simulator's own thread. Faults are drawn
// from a seeded RNG per byte in either direction (drop, corrupt), replies can be delayed or withheld, and
// hang_up_for() closes the master (the driver sees a hang-up, like a USB adapter pulled out), removes the
// path, and after the given time opens a new pty and points the same path (a symlink) at it. Thread context:
// start/stop/set_faults/hang_up_for from any one controlling thread; stats() from
// any thread (it takes the simulator's lock: the rendered camera reads the true angles on the camera thread).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>

#include "core/common/result.hpp"
#include "drivers/sim/biclops_sim_device.hpp"

namespace lineloc::drivers::sim {

struct BiclopsSimFaults {
  double drop_rate = 0;     // probability per byte (both directions) that it vanishes
  double corrupt_rate = 0;  // probability per byte that it is replaced by a different value
  double reply_delay_s = 0;
  bool answering = true;  // false: read and ignore everything (a hung controller)
};

struct BiclopsSimOptions {
  std::string path;          // where the symlink to the current pty goes (its folder must exist)
  uint64_t seed = 1;         // the head's power-on pose and every fault decision
  bool random_start = true;  // power-on pose uniform in pan +-170, tilt +-50 deg; else head.*.start_true_deg
  SimHeadSpec head;
  BiclopsSimFaults faults;
};

struct BiclopsSimStats {
  double pan_true_deg = 0, tilt_true_deg = 0;  // relative to the home edges
  uint64_t commands = 0, checksum_errors = 0, bytes_dropped = 0, bytes_corrupted = 0, hang_ups = 0;
  int64_t last_return_ns = 0;  // monotonic time the path came back after the last hang-up; 0 = never
  bool connected = false;      // a pty is up at path()
};

class BiclopsSim {
 public:
  explicit BiclopsSim(BiclopsSimOptions options);
  BiclopsSim(const BiclopsSim&) = delete;
  BiclopsSim& operator=(const BiclopsSim&) = delete;
  ~BiclopsSim() { stop(); }

  Status start();
  void stop();
  const std::string& path() const { return o_.path; }
  void set_faults(const BiclopsSimFaults& faults);
  void hang_up_for(double seconds);
  BiclopsSimStats stats() const;

 private:
  struct PendingByte {
    int64_t due_ns;
    uint8_t byte;
  };
  Status open_pty();
  void close_pty();
  void run();
  void serve_input(int64_t now);
  void send_due(int64_t now);
  // Applies the byte faults; false when the byte is dropped.
  bool pass(uint8_t* byte);

  BiclopsSimOptions o_;
  mutable std::mutex mutex_;  // guards everything below except the thread and stop flag
  BiclopsSimDevice device_;
  BiclopsSimFaults faults_;
  std::mt19937_64 rng_;
  BiclopsSimStats stats_;
  int master_ = -1, slave_ = -1;
  double hang_up_request_s_ = -1;
  int64_t back_at_ns_ = 0;
  std::array<PendingByte, 512> out_{};  // ring of reply bytes waiting for their due time
  std::size_t out_head_ = 0, out_size_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace lineloc::drivers::sim
