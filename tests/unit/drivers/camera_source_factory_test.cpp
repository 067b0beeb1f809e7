#include <gtest/gtest.h>

#include "drivers/sim/camera_sources.hpp"
#include "drivers/xb3/dc1394_camera_source.hpp"

namespace lineloc::drivers {
namespace {

TEST(CameraSourceFactory, OneStringPicksTheImplementation) {
  auto sim = make_camera_source("sim");
  ASSERT_TRUE(sim.ok());
  EXPECT_STREQ((*sim)->kind(), "sim");
  auto replay = make_camera_source("replay:/tmp/somewhere");
  ASSERT_TRUE(replay.ok());
  EXPECT_STREQ((*replay)->kind(), "replay");
  auto real = make_camera_source("dc1394");
  ASSERT_TRUE(real.ok());
  EXPECT_STREQ((*real)->kind(), "dc1394");
  auto by_guid = make_camera_source("dc1394:0x00b09d01009a3c1f");
  ASSERT_TRUE(by_guid.ok());
  EXPECT_EQ(static_cast<Dc1394CameraSource&>(**by_guid).guid(), 0x00b09d01009a3c1full);
}

TEST(CameraSourceFactory, BadStringsSayWhatIsAccepted) {
  for (const char* bad : {"", "usb", "replay:", "dc1394:xyz", "dc1394:"}) {
    auto source = make_camera_source(bad);
    ASSERT_FALSE(source.ok()) << bad;
    EXPECT_NE(source.error().message.find(bad), std::string::npos);
  }
  EXPECT_NE(make_camera_source("usb").error().message.find("expected sim, replay:DIR"), std::string::npos);
}

}  // namespace
}  // namespace lineloc::drivers
