// A simulated Biclops on a pty in a fresh temporary folder, and driver options fast enough for unit tests
// (fast slews, short settle, timeouts sized for a pty that answers in microseconds).
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <memory>
#include <string>

#include "drivers/biclops/biclops_driver.hpp"
#include "drivers/sim/biclops_sim.hpp"

namespace lineloc::drivers::biclops {

inline BiclopsOptions fast_test_options(const std::string& port) {
  BiclopsOptions o;
  o.link.port = port;
  o.link.reply_timeout_s = 0.02;
  o.link.resync_byte_wait_s = 0.004;
  o.link.reconnect_initial_s = 0.02;
  o.link.reconnect_max_s = 0.25;
  o.link.reconnect_give_up_s = 5;
  o.velocity_deg_s = 360;
  o.acceleration_deg_s2 = 2400;
  o.homing_velocity_deg_s = 180;
  o.settle_s = 0.01;
  o.poll_interval_s = 0.005;
  return o;
}

struct BiclopsSimRig {
  explicit BiclopsSimRig(uint64_t seed, sim::BiclopsSimFaults faults = {}) {
    char tmpl[] = "/tmp/lineloc-biclops-test-XXXXXX";
    dir = mkdtemp(tmpl) ? tmpl : "/tmp";
    sim::BiclopsSimOptions so;
    so.path = dir + "/ptu";
    so.seed = seed;
    so.faults = faults;
    device = std::make_unique<sim::BiclopsSim>(so);
    started = static_cast<bool>(device->start());
    options = fast_test_options(so.path);
  }
  ~BiclopsSimRig() {
    driver.stop();
    device->stop();
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  // configure + start the driver; false (with the reason in *why) on failure.
  bool start_driver(std::string* why) {
    Status st = driver.configure(options);
    if (st) st = driver.start();
    if (!st) *why = st.error().message;
    return static_cast<bool>(st);
  }

  std::string dir;
  std::unique_ptr<sim::BiclopsSim> device;
  bool started = false;
  BiclopsOptions options;
  BiclopsDriver driver;
};

}  // namespace lineloc::drivers::biclops
