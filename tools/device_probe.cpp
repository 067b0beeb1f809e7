#include "tools/device_probe.hpp"

#include <algorithm>
#include <fstream>

namespace lineloc::tools {

namespace fs = std::filesystem;

std::vector<std::string> list_serial_ports(const fs::path& dev) {
  std::vector<std::string> ports;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dev, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("ttyUSB") || name.starts_with("ttyACM")) ports.push_back(entry.path().string());
  }
  for (const auto& entry : fs::directory_iterator(dev / "serial" / "by-id", ec)) {
    std::error_code link_ec;
    const fs::path target = fs::read_symlink(entry.path(), link_ec);
    ports.push_back("by-id/" + entry.path().filename().string() + (link_ec ? "" : " -> " + target.string()));
  }
  std::sort(ports.begin(), ports.end());
  return ports;
}

std::vector<std::string> list_can_interfaces(const fs::path& sys_class_net) {
  std::vector<std::string> interfaces;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(sys_class_net, ec)) {
    std::ifstream type_file(entry.path() / "type");
    int type = 0;
    if (type_file >> type && type == 280) interfaces.push_back(entry.path().filename().string());
  }
  std::sort(interfaces.begin(), interfaces.end());
  return interfaces;
}

}  // namespace lineloc::tools
