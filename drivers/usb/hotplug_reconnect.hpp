// USB hotplug -> driver reconnect wiring (issue 4 "USB supervision", DESIGN.md §3 "libusb"). Configuration
// binds adapters to drivers ("0403:6001=biclops", "1d50:606f=can_odometry"); each binding subscribes that
// driver to the UsbHotplugRouter the monitor dispatches from. "arrived" asks the driver to reconnect at once
// instead of waiting for its timeouts; "left" first marks it down where the driver offers that, then asks for
// a reconnect too (which then fails and backs off until the adapter returns, and "arrived" cuts that short).
//
// Thread context: build the bindings and subscribe on the owner's thread before UsbHotplugMonitor::start();
// the hooks run on the monitor's event thread and only set atomic flags.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.hpp"
#include "drivers/usb/usb_id.hpp"

namespace lineloc::drivers {

namespace biclops {
class BiclopsDriver;
}
class CanOdometryDriver;

// What a driver offers the hotplug monitor; both must be safe to call from any thread.
struct ReconnectHooks {
  std::function<void()> request_reconnect;  // required
  std::function<void()> mark_down;          // optional: report kDown now
};

// The hooks of the drivers that have them. The driver must outlive the router (and the monitor).
ReconnectHooks reconnect_hooks(biclops::BiclopsDriver& driver);
ReconnectHooks reconnect_hooks(CanOdometryDriver& driver);

struct HotplugBinding {
  UsbId id;
  std::string driver;  // a key of the `drivers` map given to route_hotplug_reconnects
};

// "VVVV:PPPP=driver", e.g. "0403:6001=biclops".
Result<HotplugBinding> parse_hotplug_binding(std::string_view text);

// Subscribes, per driver named in `bindings`, that driver's hooks for its ids. An Error (and no
// subscription at all) when a binding names a driver missing from `drivers`, or one without
// request_reconnect.
Status route_hotplug_reconnects(const std::vector<HotplugBinding>& bindings,
                                const std::map<std::string, ReconnectHooks>& drivers,
                                UsbHotplugRouter& router);

}  // namespace lineloc::drivers
