#include "drivers/usb/usb_device_list.hpp"

#include <libusb.h>

namespace lineloc::drivers {

Result<std::vector<UsbDeviceInfo>> list_usb_devices() {
  libusb_context* context = nullptr;
  if (const int rc = libusb_init(&context); rc != 0) {
    return Error{std::string("libusb cannot start (") + libusb_error_name(rc) + ")"};
  }
  libusb_device** devices = nullptr;
  const ssize_t n = libusb_get_device_list(context, &devices);
  std::vector<UsbDeviceInfo> found;
  for (ssize_t i = 0; i < n; ++i) {
    libusb_device_descriptor d{};
    if (libusb_get_device_descriptor(devices[i], &d) != 0) continue;
    UsbDeviceInfo info{{d.idVendor, d.idProduct},
                       libusb_get_bus_number(devices[i]),
                       libusb_get_device_address(devices[i]),
                       ""};
    libusb_device_handle* handle = nullptr;
    if (d.iProduct != 0 && libusb_open(devices[i], &handle) == 0) {
      unsigned char text[256] = {};
      if (libusb_get_string_descriptor_ascii(handle, d.iProduct, text, sizeof text) > 0) {
        info.product = reinterpret_cast<const char*>(text);
      }
      libusb_close(handle);
    }
    found.push_back(std::move(info));
  }
  if (n >= 0) libusb_free_device_list(devices, 1);
  libusb_exit(context);
  if (n < 0) return Error{std::string("libusb: list devices: ") + libusb_error_name(static_cast<int>(n))};
  return found;
}

}  // namespace lineloc::drivers
