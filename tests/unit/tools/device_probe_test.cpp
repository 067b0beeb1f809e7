#include "tools/device_probe.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace lineloc::tools {
namespace {

namespace fs = std::filesystem;

TEST(CameraProbeDevices, FindsSerialPortsAndCanInterfacesInAFakeTree) {
  const fs::path root = fs::temp_directory_path() / ("probe_test_" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "dev/serial/by-id");
  for (const char* name : {"ttyUSB0", "ttyACM1", "ttyS0", "null"}) std::ofstream(root / "dev" / name);
  fs::create_symlink("../../ttyUSB0", root / "dev/serial/by-id/usb-FTDI_FT232R-if00-port0");
  for (auto [name, type] : {std::pair{"can0", 280}, {"vcan1", 280}, {"eth0", 1}, {"lo", 772}}) {
    fs::create_directories(root / "net" / name);
    std::ofstream(root / "net" / name / "type") << type << "\n";
  }
  const auto ports = list_serial_ports(root / "dev");
  ASSERT_EQ(ports.size(), 3u);
  EXPECT_EQ(ports[0], (root / "dev/ttyACM1").string());
  EXPECT_EQ(ports[1], (root / "dev/ttyUSB0").string());
  EXPECT_EQ(ports[2], "by-id/usb-FTDI_FT232R-if00-port0 -> ../../ttyUSB0");
  EXPECT_EQ(list_can_interfaces(root / "net"), (std::vector<std::string>{"can0", "vcan1"}));
  fs::remove_all(root);
}

TEST(CameraProbeDevices, MissingFoldersAreEmptyNotErrors) {
  EXPECT_TRUE(list_serial_ports("/nonexistent/dev").empty());
  EXPECT_TRUE(list_can_interfaces("/nonexistent/sys/class/net").empty());
}

}  // namespace
}  // namespace lineloc::tools
