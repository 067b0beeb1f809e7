// Tests of tools/render/canvas (kept beside the map tests: the map render is its first user).
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "tools/render/canvas.hpp"
#include "tools/render/map_render.hpp"

namespace lineloc::tools {
namespace {

Box2 box(double x0, double y0, double x1, double y1) { return Box2{Vec2(x0, y0), Vec2(x1, y1)}; }

cv::Vec3b pixel(const Canvas& c, const Vec2& world) {
  const cv::Point2d p = c.to_pixel(world);
  return c.image().at<cv::Vec3b>(static_cast<int>(p.y), static_cast<int>(p.x));
}

bool is(const cv::Vec3b& px, const Colour& c) { return px == cv::Vec3b(c[0], c[1], c[2]); }

TEST(CanvasTest, FitsTheWorldWithMarginAndNorthUp) {
  Canvas::Options options;
  options.max_size_px = 520;
  options.margin_px = 10;
  const Canvas c(box(100, 200, 300, 300), options);  // 200 m x 100 m
  EXPECT_EQ(c.width(), 520);
  EXPECT_EQ(c.height(), 270);
  EXPECT_DOUBLE_EQ(c.pixels_per_metre(), 2.5);
  const cv::Point2d top_left = c.to_pixel({100, 300});
  EXPECT_DOUBLE_EQ(top_left.x, 10);
  EXPECT_DOUBLE_EQ(top_left.y, 10);
  const cv::Point2d bottom_right = c.to_pixel({300, 200});
  EXPECT_DOUBLE_EQ(bottom_right.x, 510);
  EXPECT_DOUBLE_EQ(bottom_right.y, 260);
  EXPECT_LT(c.to_pixel({150, 290}).y, c.to_pixel({150, 210}).y);  // north is up
  const Vec2 back = c.to_world(c.to_pixel({123.4, 256.7}));
  EXPECT_NEAR(back.x(), 123.4, 1e-9);
  EXPECT_NEAR(back.y(), 256.7, 1e-9);
  EXPECT_TRUE(c.visible_world().contains({96, 296}));
}

TEST(CanvasTest, DegenerateWorldBoxesStillGiveAnImage) {
  const Canvas empty{Box2{}};
  EXPECT_GT(empty.width(), 100);
  const Canvas line(box(0, 5, 10, 5));
  EXPECT_GT(line.height(), 80);
}

TEST(CanvasTest, FilledPolygonAndOutline) {
  Canvas c(box(0, 0, 100, 100));
  c.draw_polygon({{20, 20}, {80, 20}, {80, 80}, {20, 80}}, colours::kLightGrey, Stroke{colours::kRed, 3});
  EXPECT_TRUE(is(pixel(c, {50, 50}), colours::kLightGrey));
  EXPECT_TRUE(is(pixel(c, {50, 20}), colours::kRed));
  EXPECT_TRUE(is(pixel(c, {10, 10}), colours::kWhite));
}

TEST(CanvasTest, GeometryFarOffTheImageIsClippedNotWrapped) {
  Canvas c(box(0, 0, 100, 100));
  // A huge square covering the view: the whole inner area must be filled, nothing may crash or wrap.
  c.draw_polygon({{-1e9, -1e9}, {1e9, -1e9}, {1e9, 1e9}, {-1e9, 1e9}}, colours::kBlue, std::nullopt);
  EXPECT_TRUE(is(pixel(c, {50, 50}), colours::kBlue));
  EXPECT_TRUE(is(pixel(c, {1, 99}), colours::kBlue));
  // A line from far away draws exactly like the same line starting just off the image.
  Canvas far(box(0, 0, 100, 100)), near(box(0, 0, 100, 100));
  far.draw_segment({{-1e12, 50.3}, {1e12, 50.3}}, Stroke{colours::kBlack, 2});
  near.draw_segment({{-20, 50.3}, {120, 50.3}}, Stroke{colours::kBlack, 2});
  EXPECT_EQ(cv::norm(far.image(), near.image(), cv::NORM_INF), 0.0);
  EXPECT_FALSE(is(pixel(far, {30, 50.3}), colours::kWhite));
  const cv::Mat before = far.image().clone();
  far.draw_segment({{1e6, 1e6}, {2e6, 2e6}}, Stroke{colours::kRed, 1});  // entirely outside: no-op
  far.draw_circle({50, 50}, 1e9, Stroke{colours::kRed, 1});              // passes far outside the image
  EXPECT_EQ(cv::norm(before, far.image(), cv::NORM_INF), 0.0);
}

TEST(CanvasTest, PointsPoseCircleEllipseText) {
  Canvas c(box(0, 0, 100, 100));
  c.draw_point({10, 10}, colours::kGreen, 3);
  EXPECT_TRUE(is(pixel(c, {10, 10}), colours::kGreen));
  c.draw_circle({50, 50}, 10, Stroke{colours::kBlack, 1}, colours::kOrange);
  EXPECT_TRUE(is(pixel(c, {50, 50}), colours::kOrange));
  EXPECT_TRUE(is(pixel(c, {50, 62}), colours::kWhite));
  Eigen::Matrix2d cov;
  cov << 4, 0, 0, 1;
  c.draw_covariance({20, 80}, cov, 2.0, Stroke{colours::kPurple, 2});  // semi-axes 4 m (east), 2 m (north)
  EXPECT_FALSE(is(pixel(c, {24, 80}), colours::kWhite));
  EXPECT_FALSE(is(pixel(c, {20, 82}), colours::kWhite));
  EXPECT_TRUE(is(pixel(c, {20, 84}), colours::kWhite));
  c.draw_pose(Pose2{70, 20, 0.0}, colours::kRed, 30, 2);
  // The arrow points east: red pixels east of the pose, none west of it.
  const double px_per_m = c.pixels_per_metre();
  EXPECT_FALSE(is(pixel(c, {70 + 20 / px_per_m, 20}), colours::kWhite));
  EXPECT_TRUE(is(pixel(c, {70 - 20 / px_per_m, 20}), colours::kWhite));
  const cv::Mat before = c.image().clone();
  c.draw_text({5, 95}, "label", colours::kBlack);
  c.draw_scale_bar();
  c.draw_legend({{"a", colours::kRed, Canvas::LegendItem::Symbol::kLine},
                 {"b", colours::kGreen, Canvas::LegendItem::Symbol::kPatch},
                 {"c", colours::kBlue, Canvas::LegendItem::Symbol::kPoint}});
  c.draw_caption("caption");
  EXPECT_GT(cv::norm(before, c.image(), cv::NORM_L1), 0.0);
}

TEST(CanvasTest, RoundScaleLengths) {
  EXPECT_DOUBLE_EQ(round_scale_length(7.3), 5.0);
  EXPECT_DOUBLE_EQ(round_scale_length(2.0), 2.0);
  EXPECT_DOUBLE_EQ(round_scale_length(380), 200.0);
  EXPECT_DOUBLE_EQ(round_scale_length(0.12), 0.1);
  EXPECT_DOUBLE_EQ(round_scale_length(1000), 1000.0);
}

TEST(CanvasTest, SavePngWritesADecodableImageOrNothing) {
  Canvas c(box(0, 0, 10, 5));
  c.draw_segment({{0, 0}, {10, 5}}, Stroke{});
  const auto dir = std::filesystem::temp_directory_path() / ("lineloc_canvas_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "c.png";
  ASSERT_TRUE(c.save_png(path));
  const cv::Mat read = cv::imread(path.string(), cv::IMREAD_COLOR);
  EXPECT_EQ(read.cols, c.width());
  EXPECT_EQ(read.rows, c.height());
  EXPECT_EQ(cv::norm(read, c.image(), cv::NORM_INF), 0.0);
  const Status bad = c.save_png(dir / "missing" / "c.png");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("c.png"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "missing"));
  std::filesystem::remove_all(dir);
}

TEST(MapRenderTest, CourtyardsAreLeftOpenAndOutlinesDrawn) {
  LineMap map;
  map.polygons.push_back({{{0, 0}, {60, 0}, {60, 60}, {0, 60}}, 10.0, "relation/1"});
  map.polygons.push_back({{{20, 20}, {40, 20}, {40, 40}, {20, 40}}, 10.0, "relation/1/inner/0"});
  map.segments.push_back({{70, 0}, {70, 60}});
  Canvas c(map.extent());
  draw_line_map(c, map);
  EXPECT_TRUE(is(pixel(c, {10, 10}), colours::kLightGrey));
  EXPECT_TRUE(is(pixel(c, {30, 30}), colours::kWhite));
  EXPECT_TRUE(is(pixel(c, {70, 30}), colours::kBlack));
  EXPECT_TRUE(map_from_openstreetmap(map));
  map.polygons[0].id = "x";
  map.polygons[1].id = "";
  EXPECT_FALSE(map_from_openstreetmap(map));
}

}  // namespace
}  // namespace lineloc::tools
