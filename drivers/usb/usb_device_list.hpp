// The USB devices on this machine, for `lineloc probe`. Thread context: any (a private libusb context).
#pragma once

#include <string>
#include <vector>

#include "core/common/result.hpp"
#include "drivers/usb/usb_id.hpp"

namespace lineloc::drivers {

struct UsbDeviceInfo {
  UsbId id;
  int bus = 0;
  int address = 0;
  std::string product;  // empty when the device cannot be opened (permissions) or has no product string
};

// An Error when libusb cannot start (no USB stack); an empty list when it starts and finds nothing.
Result<std::vector<UsbDeviceInfo>> list_usb_devices();

}  // namespace lineloc::drivers
