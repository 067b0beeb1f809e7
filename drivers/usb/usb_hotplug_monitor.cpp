#include "drivers/usb/usb_hotplug_monitor.hpp"

namespace lineloc::drivers {

int LIBUSB_CALL UsbHotplugMonitor::on_hotplug(libusb_context*, libusb_device* device,
                                              libusb_hotplug_event event, void* self) {
  auto* monitor = static_cast<UsbHotplugMonitor*>(self);
  libusb_device_descriptor d{};
  if (libusb_get_device_descriptor(device, &d) != 0) return 0;
  const UsbHotplugEvent e{event == LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED ? UsbEvent::kArrived : UsbEvent::kLeft,
                          UsbId{d.idVendor, d.idProduct}, libusb_get_bus_number(device),
                          libusb_get_device_address(device)};
  monitor->events_.fetch_add(1, std::memory_order_relaxed);
  monitor->router_.dispatch(e);
  return 0;  // stay registered
}

Status UsbHotplugMonitor::start() {
  if (running_) return ok_status();
  if (const int rc = libusb_init(&context_); rc != 0) {
    context_ = nullptr;
    support_ = std::string("unsupported: libusb cannot start (") + libusb_error_name(rc) + ")";
    return ok_status();
  }
  if (!libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG)) {
    support_ = "unsupported: this libusb has no hotplug capability";
    libusb_exit(context_);
    context_ = nullptr;
    return ok_status();
  }
  supported_ = true;
  support_ = "supported";
  for (const UsbId& id : router_.ids()) {
    libusb_hotplug_callback_handle handle = 0;
    const int rc = libusb_hotplug_register_callback(
        context_,
        static_cast<libusb_hotplug_event>(LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED |
                                          LIBUSB_HOTPLUG_EVENT_DEVICE_LEFT),
        LIBUSB_HOTPLUG_NO_FLAGS, id.vendor, id.product, LIBUSB_HOTPLUG_MATCH_ANY,
        &UsbHotplugMonitor::on_hotplug, this, &handle);
    if (rc != LIBUSB_SUCCESS) {
      const std::string why = std::string("libusb: register hotplug callback for ") + to_string(id) + ": " +
                              libusb_error_name(rc);
      stop();
      return Error{why};
    }
    handles_.push_back(handle);
  }
  running_ = true;
  thread_ = std::thread([this] {
    while (running_.load(std::memory_order_acquire)) {
      timeval tv{0, 100'000};  // bounds how long stop() waits for this thread
      libusb_handle_events_timeout_completed(context_, &tv, nullptr);
    }
  });
  return ok_status();
}

void UsbHotplugMonitor::stop() {
  running_.store(false, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
  for (int handle : handles_) libusb_hotplug_deregister_callback(context_, handle);
  handles_.clear();
  if (context_ != nullptr) libusb_exit(context_);
  context_ = nullptr;
}

}  // namespace lineloc::drivers
