#include "daemon/process/state_store.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "tests/unit/daemon/process/capabilities.hpp"
#include "tests/unit/support/clock.hpp"

namespace lineloc::daemon {
namespace {

namespace fs = std::filesystem;
using ::lineloc::testing::kSecond;

class StateDirectory : public ::testing::Test {
 protected:
  void SetUp() override {
    char dir[] = "/tmp/lineloc-state-XXXXXX";
    ASSERT_NE(::mkdtemp(dir), nullptr);
    dir_ = dir;
  }
  void TearDown() override {
    ::chmod(dir_.c_str(), 0700);
    fs::remove_all(dir_);
  }
  std::string read_state() const {
    std::ifstream in(state_file_path(dir_));
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path dir_;
};

SavedState pose_at(double x) {
  SavedState s;
  s.x = x;
  s.y = 2;
  s.theta = 0.5;
  s.cov = {0.1, 0, 0, 0, 0.1, 0, 0, 0, 0.01};
  s.converged = true;
  s.t_unix = 1718000000;
  s.t_mono = 100;
  s.map = {"/maps/campus.yaml", "fnv1a64:0123456789abcdef"};
  return s;
}

TEST_F(StateDirectory, AMissingFileIsNoSavedState) {
  auto loaded = load_saved_state(dir_, pose_at(0).map);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_FALSE(loaded->has_value());
}

TEST_F(StateDirectory, AWrittenStateLoadsBackForAWarmStart) {
  auto writer = StateWriter::open(dir_, {});
  ASSERT_TRUE(writer.ok()) << writer.error().message;
  ASSERT_TRUE(writer->offer(pose_at(7.5), 0).ok());
  auto loaded = load_saved_state(dir_, pose_at(0).map);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_TRUE(loaded->has_value());
  EXPECT_EQ((*loaded)->x, 7.5);
  EXPECT_EQ((*loaded)->cov, pose_at(0).cov);
}

TEST_F(StateDirectory, ACorruptFileIsAnErrorNamingTheFile) {
  std::ofstream(state_file_path(dir_)) << "{\"lineloc_state\": 1, \"pose\": {\"x\": 1";
  auto loaded = load_saved_state(dir_, pose_at(0).map);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().message,
            state_file_path(dir_).string() + ": not valid JSON (corrupt or truncated)");
}

TEST_F(StateDirectory, AStateFromAnotherMapIsRefused) {
  auto writer = StateWriter::open(dir_, {});
  ASSERT_TRUE(writer.ok());
  ASSERT_TRUE(writer->offer(pose_at(1), 0).ok());
  auto loaded = load_saved_state(dir_, {"/maps/other.yaml", "fnv1a64:ffffffffffffffff"});
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find("saved against map /maps/campus.yaml"), std::string::npos)
      << loaded.error().message;
}

TEST_F(StateDirectory, TheWriterWritesAtMostAtItsRateAndAlwaysOnFlush) {
  auto writer = StateWriter::open(dir_, {2.0});  // at most every 0.5 s
  ASSERT_TRUE(writer.ok());
  ASSERT_TRUE(writer->offer(pose_at(1), 0).ok());
  EXPECT_EQ(writer->writes(), 1u) << "the first offer writes at once";
  ASSERT_TRUE(writer->offer(pose_at(2), kSecond / 10).ok());
  ASSERT_TRUE(writer->offer(pose_at(3), kSecond / 5).ok());
  EXPECT_EQ(writer->writes(), 1u);
  EXPECT_NE(read_state().find("\"x\":1.0"), std::string::npos) << read_state();
  ASSERT_TRUE(writer->offer(pose_at(4), kSecond / 2).ok());
  EXPECT_EQ(writer->writes(), 2u);
  EXPECT_NE(read_state().find("\"x\":4.0"), std::string::npos) << read_state();
  ASSERT_TRUE(writer->offer(pose_at(5), kSecond * 6 / 10).ok());
  EXPECT_EQ(writer->writes(), 2u);
  ASSERT_TRUE(writer->flush().ok());
  EXPECT_EQ(writer->writes(), 3u) << "the final flush writes the latest state";
  EXPECT_NE(read_state().find("\"x\":5.0"), std::string::npos) << read_state();
  ASSERT_TRUE(writer->flush().ok());
  EXPECT_EQ(writer->writes(), 3u) << "nothing new to flush";
}

TEST_F(StateDirectory, ANonFiniteStateIsRefusedAndThePreviousOneKept) {
  auto writer = StateWriter::open(dir_, {});
  ASSERT_TRUE(writer.ok());
  ASSERT_TRUE(writer->offer(pose_at(1), 0).ok());
  const Status refused = writer->offer(pose_at(std::numeric_limits<double>::quiet_NaN()), 10 * kSecond);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message, state_file_path(dir_).string() + ": state not saved: pose.x is NaN");
  ASSERT_TRUE(writer->flush().ok());
  EXPECT_EQ(writer->writes(), 1u);
  auto loaded = load_saved_state(dir_, pose_at(0).map);
  ASSERT_TRUE(loaded.ok() && loaded->has_value());
  EXPECT_EQ((*loaded)->x, 1.0);
}

TEST_F(StateDirectory, BadRatesAreRejected) {
  for (const double rate : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    auto writer = StateWriter::open(dir_, {rate});
    ASSERT_FALSE(writer.ok()) << rate;
    EXPECT_EQ(writer.error().message.rfind("state.rate_hz: ", 0), 0u) << writer.error().message;
  }
}

TEST_F(StateDirectory, AMissingDirectoryOrAFileIsAnErrorAtStart) {
  auto missing = StateWriter::open(dir_ / "absent", {});
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, "state directory " + (dir_ / "absent").string() + " does not exist");
  std::ofstream(dir_ / "plain") << "x";
  auto file = StateWriter::open(dir_ / "plain", {});
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().message, "state directory " + (dir_ / "plain").string() + " is not a directory");
}

TEST_F(StateDirectory, AnUnwritableDirectoryIsAnErrorAtStart) {
  ASSERT_EQ(::chmod(dir_.c_str(), 0500), 0);
  Status checked = ok_status();
  bool dropped = false;
  testing::on_new_thread([&] {
    dropped = testing::drop_capability_on_this_thread(CAP_DAC_OVERRIDE);  // root writes anywhere otherwise
    if (dropped) checked = check_state_directory(dir_);
  });
  ASSERT_TRUE(dropped);
  ASSERT_FALSE(checked.ok());
  EXPECT_EQ(checked.error().message.rfind("state directory " + dir_.string() + " is not writable (", 0), 0u)
      << checked.error().message;
  EXPECT_NE(checked.error().message.find("Permission denied"), std::string::npos) << checked.error().message;
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace lineloc::daemon
