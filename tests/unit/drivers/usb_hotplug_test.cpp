#include <gtest/gtest.h>

#include <vector>

#include "drivers/usb/usb_device_list.hpp"
#include "drivers/usb/usb_hotplug_monitor.hpp"

namespace lineloc::drivers {
namespace {

TEST(UsbId, ParsesAndPrintsVendorProduct) {
  auto id = parse_usb_id("0403:6001");
  ASSERT_TRUE(id.ok());
  EXPECT_EQ(id->vendor, 0x0403);
  EXPECT_EQ(id->product, 0x6001);
  EXPECT_EQ(to_string(*id), "0403:6001");
  EXPECT_EQ(to_string(*parse_usb_id("1D50:606F")), "1d50:606f");
  for (const char* bad : {"", "0403", "0403:", "403:6001", "0403:60011", "zzzz:6001", "0403-6001"}) {
    EXPECT_FALSE(parse_usb_id(bad).ok()) << bad;
  }
}

TEST(UsbHotplugRouter, EventsReachOnlyTheDriversThatAskedForTheDevice) {
  UsbHotplugRouter router;
  std::vector<UsbHotplugEvent> biclops, can;
  const UsbId ftdi{0x0403, 0x6001}, candle{0x1d50, 0x606f};
  router.subscribe("biclops", {ftdi}, [&](const UsbHotplugEvent& e) { biclops.push_back(e); });
  router.subscribe("can", {candle, ftdi}, [&](const UsbHotplugEvent& e) { can.push_back(e); });
  EXPECT_EQ(router.dispatch({UsbEvent::kLeft, ftdi, 1, 4}), 2);
  EXPECT_EQ(router.dispatch({UsbEvent::kArrived, candle, 1, 5}), 1);
  EXPECT_EQ(router.dispatch({UsbEvent::kArrived, UsbId{0x046d, 0xc52b}, 1, 6}), 0);
  ASSERT_EQ(biclops.size(), 1u);
  EXPECT_EQ(biclops[0].event, UsbEvent::kLeft);
  EXPECT_EQ(biclops[0].address, 4);
  ASSERT_EQ(can.size(), 2u);
  EXPECT_EQ(can[1].id, candle);
  EXPECT_EQ(router.ids().size(), 2u);  // ftdi listed twice, registered once
}

TEST(UsbHotplugMonitor, StartsAndStopsAndSaysWhetherHotplugWorksHere) {
  UsbHotplugRouter router;
  router.subscribe("biclops", {UsbId{0x0403, 0x6001}}, [](const UsbHotplugEvent&) {});
  UsbHotplugMonitor monitor(std::move(router));
  EXPECT_FALSE(monitor.supported());
  const Status s = monitor.start();
  ASSERT_TRUE(s.ok()) << s.error().message;
  if (monitor.supported()) {
    EXPECT_EQ(monitor.support(), "supported");
  } else {
    EXPECT_EQ(monitor.support().rfind("unsupported: ", 0), 0u) << monitor.support();
  }
  RecordProperty("hotplug", monitor.support());
  monitor.stop();
  monitor.stop();  // idempotent
  EXPECT_EQ(monitor.events(), 0u);
}

TEST(UsbDeviceList, ListsOrExplainsWithoutCrashing) {
  auto devices = list_usb_devices();
  if (!devices) {
    EXPECT_NE(devices.error().message.find("libusb"), std::string::npos);
    return;
  }
  for (const auto& d : *devices) EXPECT_GT(d.bus, 0);
}

}  // namespace
}  // namespace lineloc::drivers
