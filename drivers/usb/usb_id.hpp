// USB vendor:product pairs as configuration writes them ("0403:6001") and the routing of hotplug events to
// the drivers that asked for them. Pure, so the routing is tested without a USB stack.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.hpp"

namespace lineloc::drivers {

struct UsbId {
  uint16_t vendor = 0;
  uint16_t product = 0;
  bool operator==(const UsbId&) const = default;
};

// "VVVV:PPPP", four hex digits each.
Result<UsbId> parse_usb_id(std::string_view text);
std::string to_string(UsbId id);

enum class UsbEvent { kArrived, kLeft };
const char* to_string(UsbEvent event);

struct UsbHotplugEvent {
  UsbEvent event = UsbEvent::kArrived;
  UsbId id;
  int bus = 0;
  int address = 0;
};

// Thread context: called on the monitor's event thread; keep it short (e.g. set a flag, write an eventfd).
using UsbHotplugCallback = std::function<void(const UsbHotplugEvent&)>;

// Who wants which devices: each subscriber (e.g. "biclops" for its USB-serial adapter) names its ids.
class UsbHotplugRouter {
 public:
  void subscribe(std::string name, std::vector<UsbId> ids, UsbHotplugCallback callback);
  // Calls every subscriber that listed event.id; returns how many were called.
  int dispatch(const UsbHotplugEvent& event) const;
  // Every id some subscriber listed, each once.
  std::vector<UsbId> ids() const;

 private:
  struct Subscriber {
    std::string name;
    std::vector<UsbId> ids;
    UsbHotplugCallback callback;
  };
  std::vector<Subscriber> subscribers_;
};

}  // namespace lineloc::drivers
