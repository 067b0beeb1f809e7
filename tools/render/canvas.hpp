// Canvas: a small OpenCV drawing surface in world coordinates (metres, x east, y north up) for map
// renders, replay pictures and plots. It fits a world Box2 into an image of bounded size at one scale for
// both axes, and draws geometry given in metres with anti-aliased, sub-pixel accurate OpenCV primitives.
// Geometry partly or wholly off the image is clipped before it reaches OpenCV (whose integer pixel
// coordinates would overflow far away), so callers can draw anything without checking bounds.
//
// Colours are OpenCV BGR scalars (0..255). Thicknesses, point radii, arrow lengths and font sizes are in
// pixels so figures stay readable at any scale; circles and ellipses are in metres.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.hpp"
#include "core/geometry/types.hpp"

namespace lineloc::tools {

using Colour = cv::Scalar;  // B, G, R

namespace colours {
inline const Colour kWhite{255, 255, 255};
inline const Colour kBlack{0, 0, 0};
inline const Colour kGrey{128, 128, 128};
inline const Colour kLightGrey{205, 205, 205};
inline const Colour kDarkGrey{70, 70, 70};
inline const Colour kRed{40, 40, 220};
inline const Colour kGreen{60, 160, 40};
inline const Colour kBlue{200, 110, 30};
inline const Colour kOrange{20, 140, 250};
inline const Colour kPurple{160, 60, 150};
}  // namespace colours

struct Stroke {
  Colour colour = colours::kBlack;
  int thickness_px = 1;
};

class Canvas {
 public:
  struct Options {
    int max_size_px = 1200;  // the longer image side, margins included
    int margin_px = 40;      // free border on every side (room for the scale bar and legend)
    Colour background = colours::kWhite;
  };

  enum class Corner { kTopLeft, kTopRight, kBottomLeft, kBottomRight };

  struct LegendItem {
    enum class Symbol { kLine, kPatch, kPoint };
    std::string label;
    Colour colour;
    Symbol symbol = Symbol::kLine;
  };

  // The image shows `world` as large as fits (same scale on both axes), centred, with the margin around.
  // An empty box shows 1 m around the origin; a zero-width or zero-height box is widened to 1 m.
  explicit Canvas(const Box2& world, const Options& options);
  explicit Canvas(const Box2& world) : Canvas(world, Options{}) {}

  int width() const { return image_.cols; }
  int height() const { return image_.rows; }
  double pixels_per_metre() const { return scale_; }
  const Colour& background() const { return options_.background; }
  // The world rectangle the whole image (margins included) covers.
  Box2 visible_world() const;
  cv::Point2d to_pixel(const Vec2& world) const;
  Vec2 to_world(const cv::Point2d& pixel) const;
  const cv::Mat& image() const { return image_; }  // CV_8UC3
  cv::Mat& image() { return image_; }

  void draw_segment(const Segment& segment, const Stroke& stroke);
  void draw_segments(const std::vector<Segment>& segments, const Stroke& stroke);
  void draw_polyline(const std::vector<Vec2>& points, const Stroke& stroke, bool closed = false);
  // A ring (closed implicitly): filled when `fill` is set, outlined when `outline` is set.
  void draw_polygon(const std::vector<Vec2>& ring, const std::optional<Colour>& fill,
                    const std::optional<Stroke>& outline);
  void draw_point(const Vec2& p, const Colour& colour, double radius_px = 2.0);
  void draw_points(const std::vector<Vec2>& points, const Colour& colour, double radius_px = 1.0);
  // A dot at the pose's position and an arrow along its heading.
  void draw_pose(const Pose2& pose, const Colour& colour, double arrow_px = 18.0, int thickness_px = 2);
  void draw_circle(const Vec2& centre, double radius_m, const Stroke& stroke,
                   const std::optional<Colour>& fill = std::nullopt);
  // Semi-axes in metres; `angle` rad counter-clockwise from east to the first axis.
  void draw_ellipse(const Vec2& centre, double semi_axis_a_m, double semi_axis_b_m, double angle,
                    const Stroke& stroke);
  // The n-sigma ellipse of a 2x2 position covariance (m^2).
  void draw_covariance(const Vec2& mean, const Eigen::Matrix2d& covariance, double n_sigma,
                       const Stroke& stroke);
  // Text with a thin halo in the background colour; `world` is the baseline start, offset in pixels.
  void draw_text(const Vec2& world, const std::string& text, const Colour& colour, double font_scale = 0.45,
                 cv::Point offset_px = {4, -4});
  void draw_text_px(cv::Point baseline_px, const std::string& text, const Colour& colour,
                    double font_scale = 0.45);
  // A bar of a round length (1, 2 or 5 x 10^k m, about a fifth of the visible width) with its label.
  void draw_scale_bar(Corner corner = Corner::kBottomLeft);
  void draw_legend(const std::vector<LegendItem>& items, Corner corner = Corner::kTopRight);
  // A line of small text in a corner (attribution, title, timestamp).
  void draw_caption(const std::string& text, Corner corner = Corner::kBottomRight,
                    const Colour& colour = colours::kDarkGrey, double font_scale = 0.4);

  // PNG-encodes and writes atomically (temporary file + rename): `path` is either the whole image or
  // untouched.
  Status save_png(const std::filesystem::path& path) const;

 private:
  void line_px(cv::Point2d a, cv::Point2d b, const Stroke& stroke);
  cv::Rect2d clip_rect() const;

  Box2 world_;
  Options options_;
  double scale_ = 1.0;
  cv::Mat image_;
};

// The round scale-bar length (1, 2 or 5 x 10^k) that is at most `max_length`; max_length must be > 0.
double round_scale_length(double max_length);

}  // namespace lineloc::tools
