#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "core/session/session.hpp"

namespace lineloc {
namespace {
namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class TumFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "lineloc_tum_XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

TEST_F(TumFileTest, ReadsPlanarPoseAndYawFromQuaternion) {
  // 90 deg about z: q = (0, 0, sin 45, cos 45). A comment line, a trailing comment and a blank line.
  const auto path = write("a.tum",
                          "# t x y z qx qy qz qw\n"
                          "1.5 1 2 0.3 0 0 0.7071067811865476 0.7071067811865476\n"
                          "\n"
                          "2.5 -1 0 0 0 0 0 1  # identity\n");
  auto poses = read_tum(path);
  ASSERT_TRUE(poses.ok()) << poses.error().message;
  ASSERT_EQ(poses->size(), 2u);
  EXPECT_DOUBLE_EQ((*poses)[0].t, 1.5);
  EXPECT_DOUBLE_EQ((*poses)[0].pose.x, 1);
  EXPECT_DOUBLE_EQ((*poses)[0].pose.y, 2);
  EXPECT_NEAR((*poses)[0].pose.theta, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR((*poses)[1].pose.theta, 0, 1e-12);
}

TEST_F(TumFileTest, YawOfUnnormalizedQuaternion) {
  // 2x the unit quaternion of yaw = -30 deg still reads as -30 deg.
  const double h = -std::numbers::pi / 12;
  const auto path = write("b.tum", "0 0 0 0 0 0 " + std::to_string(2 * std::sin(h)) + " " +
                                       std::to_string(2 * std::cos(h)) + "\n");
  auto poses = read_tum(path);
  ASSERT_TRUE(poses.ok()) << poses.error().message;
  EXPECT_NEAR((*poses)[0].pose.theta, -std::numbers::pi / 6, 1e-5);
}

TEST_F(TumFileTest, RoundTripIsExact) {
  std::vector<StampedPose> in = {{1700000000.123456789, {1.0 / 3, -2e-7, 3.0}},
                                 {1700000000.5, {1e5, 123.456789012345, -3.1}},
                                 {1700000001.0, {0, 0, 0}}};
  const fs::path path = dir_ / "rt.tum";
  ASSERT_TRUE(write_tum(path, in).ok());
  auto out = read_tum(path);
  ASSERT_TRUE(out.ok()) << out.error().message;
  ASSERT_EQ(out->size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ((*out)[i].t, in[i].t) << i;  // bit-exact timestamps
    EXPECT_EQ((*out)[i].pose.x, in[i].pose.x) << i;
    EXPECT_EQ((*out)[i].pose.y, in[i].pose.y) << i;
    EXPECT_NEAR((*out)[i].pose.theta, in[i].pose.theta, 1e-12) << i;
  }
}

TEST_F(TumFileTest, WriteRejectsBackwardsTimeAndNaN) {
  EXPECT_FALSE(write_tum(dir_ / "x.tum", {{2, {}}, {1, {}}}).ok());
  EXPECT_FALSE(write_tum(dir_ / "x.tum", {{1, {std::nan(""), 0, 0}}}).ok());
}

struct BadTum {
  const char* name;
  const char* text;
  const char* place;   // "file:line"
  const char* reason;  // part of the message
};

class TumBadInputTest : public TumFileTest, public ::testing::WithParamInterface<BadTum> {};

TEST_P(TumBadInputTest, ErrorNamesFileLineAndReason) {
  const BadTum& bad = GetParam();
  const auto path = write("bad.tum", bad.text);
  auto poses = read_tum(path);
  ASSERT_FALSE(poses.ok()) << bad.name;
  EXPECT_NE(poses.error().message.find(std::string("bad.tum:") + bad.place), std::string::npos)
      << poses.error().message;
  EXPECT_NE(poses.error().message.find(bad.reason), std::string::npos) << poses.error().message;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, TumBadInputTest,
    ::testing::Values(BadTum{"seven_columns", "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 1\n", "2:", "expected 8 columns"},
                      BadTum{"nine_columns", "# c\n0 0 0 0 0 0 0 1 5\n", "2:", "found 9"},
                      BadTum{"non_numeric", "0 0 0 0 0 0 0 1\n\n1 abc 0 0 0 0 0 1\n",
                             "3:", "'abc' is not a number"},
                      BadTum{"trailing_garbage", "0 1.5x 0 0 0 0 0 1\n", "1:", "column x"},
                      BadTum{"nan", "0 0 nan 0 0 0 0 1\n", "1:", "not a finite number"},
                      BadTum{"inf_time", "inf 0 0 0 0 0 0 1\n", "1:", "not a finite number"},
                      BadTum{"backwards", "2 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n", "2:", "time goes backwards"},
                      BadTum{"zero_quaternion", "0 0 0 0 0 0 0 0\n", "1:", "zero length"}),
    [](const ::testing::TestParamInfo<BadTum>& p) { return std::string(p.param.name); });

TEST_F(TumFileTest, MissingFileIsAnError) {
  auto poses = read_tum(dir_ / "nope.tum");
  ASSERT_FALSE(poses.ok());
  EXPECT_NE(poses.error().message.find("nope.tum"), std::string::npos);
  EXPECT_NE(poses.error().message.find("cannot open"), std::string::npos);
}

TEST_F(TumFileTest, EqualTimestampsAreAllowed) {
  auto poses = read_tum(write("eq.tum", "1 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n"));
  ASSERT_TRUE(poses.ok()) << poses.error().message;
  EXPECT_EQ(poses->size(), 2u);
}

}  // namespace
}  // namespace lineloc
