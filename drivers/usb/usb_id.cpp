#include "drivers/usb/usb_id.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>

namespace lineloc::drivers {
namespace {

bool parse_hex16(std::string_view text, uint16_t& v) {
  if (text.size() != 4) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v, 16);
  return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

Result<UsbId> parse_usb_id(std::string_view text) {
  const std::size_t colon = text.find(':');
  UsbId id;
  if (colon == std::string_view::npos || !parse_hex16(text.substr(0, colon), id.vendor) ||
      !parse_hex16(text.substr(colon + 1), id.product)) {
    return Error{"USB id '" + std::string(text) + "': expected VVVV:PPPP in hexadecimal, e.g. 0403:6001"};
  }
  return id;
}

std::string to_string(UsbId id) {
  char text[10];
  std::snprintf(text, sizeof text, "%04x:%04x", id.vendor, id.product);
  return text;
}

const char* to_string(UsbEvent event) { return event == UsbEvent::kArrived ? "arrived" : "left"; }

void UsbHotplugRouter::subscribe(std::string name, std::vector<UsbId> ids, UsbHotplugCallback callback) {
  subscribers_.push_back({std::move(name), std::move(ids), std::move(callback)});
}

int UsbHotplugRouter::dispatch(const UsbHotplugEvent& event) const {
  int called = 0;
  for (const Subscriber& s : subscribers_) {
    if (std::find(s.ids.begin(), s.ids.end(), event.id) == s.ids.end()) continue;
    s.callback(event);
    ++called;
  }
  return called;
}

std::vector<UsbId> UsbHotplugRouter::ids() const {
  std::vector<UsbId> all;
  for (const Subscriber& s : subscribers_) {
    for (const UsbId& id : s.ids) {
      if (std::find(all.begin(), all.end(), id) == all.end()) all.push_back(id);
    }
  }
  return all;
}

}  // namespace lineloc::drivers
