#include "drivers/usb/hotplug_reconnect.hpp"

#include "drivers/biclops/biclops_driver.hpp"
#include "drivers/can_odometry/can_odometry_driver.hpp"

namespace lineloc::drivers {

ReconnectHooks reconnect_hooks(biclops::BiclopsDriver& driver) {
  return {[&driver] { driver.request_reconnect(); }, [&driver] { driver.mark_down(); }};
}

ReconnectHooks reconnect_hooks(CanOdometryDriver& driver) {
  return {[&driver] { driver.request_reconnect(); }, {}};
}

Result<HotplugBinding> parse_hotplug_binding(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq + 1 == text.size()) {
    return Error{"USB binding '" + std::string(text) +
                 "': expected VVVV:PPPP=driver, e.g. 0403:6001=biclops"};
  }
  Result<UsbId> id = parse_usb_id(text.substr(0, eq));
  if (!id) return id.error();
  return HotplugBinding{*id, std::string(text.substr(eq + 1))};
}

Status route_hotplug_reconnects(const std::vector<HotplugBinding>& bindings,
                                const std::map<std::string, ReconnectHooks>& drivers,
                                UsbHotplugRouter& router) {
  std::map<std::string, std::vector<UsbId>> ids_of;
  for (const HotplugBinding& b : bindings) {
    const auto it = drivers.find(b.driver);
    if (it == drivers.end() || !it->second.request_reconnect) {
      return Error{"USB binding " + to_string(b.id) + "=" + b.driver + ": no such driver to reconnect"};
    }
    ids_of[b.driver].push_back(b.id);
  }
  for (auto& [name, ids] : ids_of) {
    const ReconnectHooks hooks = drivers.at(name);
    router.subscribe(name, std::move(ids), [hooks](const UsbHotplugEvent& e) {
      if (e.event == UsbEvent::kLeft && hooks.mark_down) hooks.mark_down();
      hooks.request_reconnect();
    });
  }
  return ok_status();
}

}  // namespace lineloc::drivers
