#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "drivers/sim/sim_camera_source.hpp"
#include "drivers/xb3/frame_recorder.hpp"
#include "drivers/xb3/replay_camera_source.hpp"

namespace lineloc::drivers {
namespace {

using std::chrono::milliseconds;

SimCameraOptions unpaced_sim_camera() {
  SimCameraOptions options;
  options.paced = false;
  return options;
}

class Xb3ReplayCamera : public ::testing::TestWithParam<ColourCoding> {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("xb3_replay_test_" + std::string(to_string(GetParam())) + "_" + std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
    config_.layout = {GetParam(), 64, 48, default_sensor_map(GetParam())};
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
  CameraConfig config_;
};

TEST_P(Xb3ReplayCamera, RecordedFramesReplayByteForByte) {
  // Record 5 simulated frames, each made distinct so a mix-up of files would show.
  SimCameraSource sim(unpaced_sim_camera());
  ASSERT_TRUE(sim.configure(config_).ok());
  ASSERT_TRUE(sim.start().ok());
  FrameRecorder recorder(dir_);
  std::vector<std::vector<uint8_t>> recorded;
  std::vector<int64_t> stamps;
  for (int i = 0; i < 5; ++i) {
    FrameLease lease;
    ASSERT_EQ(sim.next_frame(milliseconds(10), lease), FrameStatus::kOk);
    std::vector<uint8_t> bytes(lease.frame().bytes.begin(), lease.frame().bytes.end());
    bytes[static_cast<std::size_t>(i) * 7] ^= 0x5A;
    RawFrame frame = lease.frame();
    frame.bytes = bytes;
    ASSERT_TRUE(recorder.record(frame, 0, i, 60.0 * i, 20.0).ok());
    recorded.push_back(std::move(bytes));
    stamps.push_back(frame.timestamp_ns);
  }
  ASSERT_TRUE(recorder.finish().ok());

  ReplayCameraSource replay(dir_);
  ASSERT_TRUE(replay.configure(config_).ok()) << replay.last_error();
  ASSERT_TRUE(replay.start().ok());
  for (int i = 0; i < 5; ++i) {
    FrameLease lease;
    ASSERT_EQ(replay.next_frame(milliseconds(10), lease), FrameStatus::kOk) << replay.last_error();
    const auto bytes = lease.frame().bytes;
    EXPECT_TRUE(std::equal(bytes.begin(), bytes.end(), recorded[i].begin(), recorded[i].end()))
        << "frame " << i;
    EXPECT_NEAR(static_cast<double>(lease.frame().timestamp_ns), static_cast<double>(stamps[i]), 1000.0);
    ASSERT_NE(replay.last_entry(), nullptr);
    EXPECT_DOUBLE_EQ(replay.last_entry()->pan_deg, 60.0 * i);
  }
  FrameLease end;
  EXPECT_EQ(replay.next_frame(milliseconds(10), end), FrameStatus::kEnded);
  EXPECT_EQ(replay.stats().driver.frames.load(), 5u);
  EXPECT_EQ(replay.stats().driver.drops.load(), 0u);
}

TEST_P(Xb3ReplayCamera, AFolderOfAnotherShapeIsRefusedAtConfigure) {
  FrameRecorder recorder(dir_);
  std::vector<uint8_t> bytes(expected_frame_bytes(config_.layout));
  ASSERT_TRUE(recorder.record(RawFrame{0, 1'000'000, config_.layout, bytes}).ok());
  ASSERT_TRUE(recorder.finish().ok());
  CameraConfig other = config_;
  other.layout.width = 32;
  ReplayCameraSource replay(dir_);
  const Status s = replay.configure(other);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("64x48"), std::string::npos) << s.error().message;
  ReplayCameraSource missing(dir_ / "nope");
  EXPECT_FALSE(missing.configure(config_).ok());
}

INSTANTIATE_TEST_SUITE_P(Codings, Xb3ReplayCamera,
                         ::testing::Values(ColourCoding::kRgb8, ColourCoding::kRaw16),
                         [](const ::testing::TestParamInfo<ColourCoding>& p) {
                           return std::string(to_string(p.param));
                         });

}  // namespace
}  // namespace lineloc::drivers
