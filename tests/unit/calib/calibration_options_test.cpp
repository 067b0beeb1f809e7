#include "core/calib/calibration_options.hpp"

#include <gtest/gtest.h>

namespace lineloc::calib {
namespace {

TEST(CalibrationOptions, ParsesBoardSizes) {
  auto b = parse_board_size("9x6");
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(*b, cv::Size(9, 6));
  EXPECT_EQ(*parse_board_size("7X5"), cv::Size(7, 5));
  for (const char* bad : {"", "9", "9x", "x6", "9x6x2", "9by6", "-9x6", "9x1", "1x6", " 9x6", "9.5x6"}) {
    EXPECT_FALSE(parse_board_size(bad).ok()) << "'" << bad << "'";
  }
  EXPECT_EQ(parse_board_size("9x1").error().message, "board '9x1': each side needs at least 2 inner corners");
}

TEST(CalibrationOptions, ChecksEveryField) {
  EXPECT_TRUE(check_calibration_options({}).ok());
  CalibrationOptions o;
  o.square_size = 0;
  EXPECT_NE(check_calibration_options(o).error().message.find("square_size"), std::string::npos);
  o = {};
  o.outlier_factor = 1.0;
  EXPECT_NE(check_calibration_options(o).error().message.find("outlier_factor"), std::string::npos);
  o = {};
  o.min_views = 2;
  EXPECT_NE(check_calibration_options(o).error().message.find("min_views"), std::string::npos);
  o = {};
  o.camera_flags = cv::CALIB_USE_INTRINSIC_GUESS;
  EXPECT_NE(check_calibration_options(o).error().message.find("camera_flags"), std::string::npos);
}

TEST(CalibrationOptions, ObjectPointsRunRowByRowInMetres) {
  CalibrationOptions o;
  o.board_size = {4, 3};
  o.square_size = 0.5;
  const std::vector<cv::Point3f> p = chessboard_object_points(o);
  ASSERT_EQ(p.size(), 12u);
  EXPECT_EQ(p[1], cv::Point3f(0.5f, 0, 0));
  EXPECT_EQ(p[4], cv::Point3f(0, 0.5f, 0));
  EXPECT_EQ(p[11], cv::Point3f(1.5f, 1.0f, 0));
}

}  // namespace
}  // namespace lineloc::calib
