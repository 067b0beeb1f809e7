// `lineloc probe`: which devices this machine has for lineloc (IIDC cameras, serial ports, CAN interfaces,
// USB adapters). Finding none of something is a normal answer, not a failure: it always exits 0.
#include <cinttypes>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "drivers/usb/usb_device_list.hpp"
#include "drivers/xb3/dc1394_xb3.hpp"
#include "tools/commands.hpp"
#include "tools/device_probe.hpp"

namespace lineloc::tools {
namespace {

std::string hex_guid(uint64_t guid) {
  char text[24];
  std::snprintf(text, sizeof text, "%016" PRIx64, guid);
  return text;
}

// libdc1394 reports its own failures on stderr; keep `probe --json` output clean by silencing them and
// reporting what failed in the result instead.
void quiet_dc1394_log(dc1394log_t, const char*, void*) {}

nlohmann::json probe_iidc() {
  dc1394_log_register_handler(DC1394_LOG_ERROR, quiet_dc1394_log, nullptr);
  dc1394_log_register_handler(DC1394_LOG_WARNING, quiet_dc1394_log, nullptr);
  nlohmann::json out = {{"cameras", nlohmann::json::array()}};
  drivers::Dc1394Context context(dc1394_new());
  if (!context) {
    out["note"] = "libdc1394 cannot start (no IEEE-1394 or USB IIDC support)";
    return out;
  }
  auto cameras = drivers::enumerate_iidc_cameras(context.get());
  if (!cameras) {
    out["note"] = cameras.error().message;
    return out;
  }
  for (const auto& c : *cameras) {
    out["cameras"].push_back(
        {{"guid", hex_guid(c.guid)}, {"unit", c.unit}, {"vendor", c.vendor}, {"model", c.model}});
  }
  return out;
}

nlohmann::json probe_usb() {
  nlohmann::json out = {{"devices", nlohmann::json::array()}};
  auto devices = drivers::list_usb_devices();
  if (!devices) {
    out["note"] = devices.error().message;
    return out;
  }
  for (const auto& d : *devices) {
    out["devices"].push_back(
        {{"id", drivers::to_string(d.id)}, {"bus", d.bus}, {"address", d.address}, {"product", d.product}});
  }
  return out;
}

void print_section(const char* title, const nlohmann::json& items, const nlohmann::json& note,
                   std::string (*line)(const nlohmann::json&)) {
  std::cout << title << ":\n";
  for (const auto& item : items) std::cout << "  " << line(item) << "\n";
  if (items.empty())
    std::cout << "  none found" << (note.is_string() ? " (" + note.get<std::string>() + ")" : "") << "\n";
}

int run_probe(bool json) {
  const nlohmann::json iidc = probe_iidc();
  const nlohmann::json usb = probe_usb();
  const nlohmann::json report = {
      {"iidc_cameras", iidc["cameras"]},     {"iidc_note", iidc.value("note", "")},
      {"serial_ports", list_serial_ports()}, {"can_interfaces", list_can_interfaces()},
      {"usb_devices", usb["devices"]},       {"usb_note", usb.value("note", "")}};
  if (json) {
    std::cout << report.dump() << "\n";
    return 0;
  }
  const nlohmann::json none;
  print_section("IIDC cameras", report["iidc_cameras"], iidc.contains("note") ? iidc["note"] : none,
                [](const nlohmann::json& c) {
                  return c["guid"].get<std::string>() + "  " + c["vendor"].get<std::string>() + "  " +
                         c["model"].get<std::string>();
                });
  print_section("serial ports", report["serial_ports"], none,
                [](const nlohmann::json& p) { return p.get<std::string>(); });
  print_section("CAN interfaces", report["can_interfaces"], none,
                [](const nlohmann::json& p) { return p.get<std::string>(); });
  print_section("USB devices", report["usb_devices"], usb.contains("note") ? usb["note"] : none,
                [](const nlohmann::json& d) {
                  return d["id"].get<std::string>() + "  bus " + std::to_string(d["bus"].get<int>()) +
                         " address " + std::to_string(d["address"].get<int>()) + "  " +
                         d["product"].get<std::string>();
                });
  return 0;
}

}  // namespace

void register_probe_command(CLI::App& app, CommandContext& ctx) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "probe", "list IIDC cameras, serial ports, CAN interfaces and USB devices found here");
  cmd->add_flag("--json", *json, "one JSON object instead of text");
  cmd->callback([json, &ctx] { ctx.exit_code = run_probe(*json); });
}

}  // namespace lineloc::tools
