// What `lineloc probe` looks for besides libdc1394 and libusb: serial ports and CAN interfaces, found from
// the file system so tests can point them at a fake /dev or /sys.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace lineloc::tools {

// /dev/ttyUSB*, /dev/ttyACM* (full paths) and the stable names under /dev/serial/by-id ("by-id/NAME ->
// ../../ttyUSB0"), sorted. Missing folders are simply empty.
std::vector<std::string> list_serial_ports(const std::filesystem::path& dev = "/dev");

// Network interfaces whose ARPHRD type is 280 (ARPHRD_CAN): can0, vcan0, slcan0..., sorted.
std::vector<std::string> list_can_interfaces(const std::filesystem::path& sys_class_net = "/sys/class/net");

}  // namespace lineloc::tools
