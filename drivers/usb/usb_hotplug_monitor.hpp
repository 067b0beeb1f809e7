// libusb hotplug supervision of the USB-attached adapters (DESIGN.md §3 "libusb"): when a subscribed
// VID:PID arrives or leaves, its driver hears at once instead of waiting for its own timeouts. Where libusb
// has no hotplug support (LIBUSB_CAP_HAS_HOTPLUG false, or no USB at all, as in containers) start() still
// succeeds and support() says "unsupported: ..."; drivers then rely on their timeouts alone.
//
// Thread context: start/stop from the owner; callbacks on the monitor's own event thread.
#pragma once

#include <libusb.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "core/common/result.hpp"
#include "drivers/usb/usb_id.hpp"

namespace lineloc::drivers {

class UsbHotplugMonitor {
 public:
  explicit UsbHotplugMonitor(UsbHotplugRouter router) : router_(std::move(router)) {}
  ~UsbHotplugMonitor() { stop(); }
  UsbHotplugMonitor(const UsbHotplugMonitor&) = delete;
  UsbHotplugMonitor& operator=(const UsbHotplugMonitor&) = delete;

  // Registers one libusb callback per subscribed id and starts the event thread. An Error only for a
  // libusb failure after hotplug was found supported.
  Status start();
  // Idempotent: ends the event thread (within its 100 ms poll), deregisters, closes libusb.
  void stop();

  bool supported() const { return supported_; }
  const std::string& support() const { return support_; }  // "supported" or "unsupported: why"
  uint64_t events() const { return events_.load(std::memory_order_relaxed); }

 private:
  static int LIBUSB_CALL on_hotplug(libusb_context* ctx, libusb_device* device, libusb_hotplug_event event,
                                    void* self);

  UsbHotplugRouter router_;
  libusb_context* context_ = nullptr;
  std::vector<int> handles_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<uint64_t> events_{0};
  bool supported_ = false;
  std::string support_ = "unsupported: not started";
};

}  // namespace lineloc::drivers
