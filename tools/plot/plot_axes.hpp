// Minimal 2D chart axes drawn with OpenCV: a data rectangle mapped onto a pixel rectangle (y up), with
// "nice" ticks, labels, a frame and a legend. Enough for evaluation figures without a plotting library.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace lineloc::tools {

class PlotAxes {
 public:
  // `area` is the inner (data) rectangle in pixels; the data range is [x0, x1] x [y0, y1].
  PlotAxes(cv::Rect area, double x0, double x1, double y0, double y1);

  // Widens the shorter data range so one metre is as long on both axes (maps must not look squashed).
  static PlotAxes equal_aspect(cv::Rect area, double x0, double x1, double y0, double y1);

  cv::Point2d to_pixel(double x, double y) const;
  cv::Point pixel(double x, double y) const;
  const cv::Rect& area() const { return area_; }

  // Frame, grid lines, tick labels and axis labels.
  void draw_frame(cv::Mat& img, const std::string& x_label, const std::string& y_label) const;
  // Polyline of data points, clipped to the area.
  void draw_polyline(cv::Mat& img, const std::vector<cv::Point2d>& data, const cv::Scalar& colour,
                     int thickness) const;

 private:
  cv::Rect area_;
  double x0_, x1_, y0_, y1_;
};

struct LegendEntry {
  std::string label;
  cv::Scalar colour;
  enum class Symbol { kLine, kCircle, kSquare, kDashed } symbol = Symbol::kLine;
};

// Legend box with its top-left corner at `corner`.
void draw_legend(cv::Mat& img, cv::Point corner, const std::vector<LegendEntry>& entries);
void draw_text(cv::Mat& img, const std::string& text, cv::Point origin, double scale = 0.5,
               const cv::Scalar& colour = cv::Scalar(0, 0, 0));
// Dashed straight line (OpenCV has none).
void draw_dashed_line(cv::Mat& img, cv::Point a, cv::Point b, const cv::Scalar& colour, int thickness = 1,
                      int dash = 8);

}  // namespace lineloc::tools
