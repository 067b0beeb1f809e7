#include "tools/plot/plot_axes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace lineloc::tools {
namespace {

constexpr int kAxesFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kGrid(225, 225, 225);
const cv::Scalar kInk(0, 0, 0);

// 1, 2 or 5 times a power of ten, giving about `target` intervals over `range`.
double nice_step(double range, int target) {
  const double raw = range / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * mag >= raw) return m * mag;
  }
  return 10.0 * mag;
}

std::string tick_label(double v, double step) {
  char buf[32];
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

// Ticks of [lo, hi] at multiples of a nice step.
std::vector<double> ticks(double lo, double hi, int target, double& step) {
  step = nice_step(hi - lo, target);
  std::vector<double> t;
  const double first = std::ceil(lo / step) * step;
  // Counted, not accumulated: with coordinates far from zero `v += step` could stop advancing.
  for (int i = 0; i < 100 && first + i * step <= hi + 1e-9 * step; ++i) t.push_back(first + i * step);
  return t;
}

}  // namespace

PlotAxes::PlotAxes(cv::Rect area, double x0, double x1, double y0, double y1)
    : area_(area), x0_(x0), x1_(x1), y0_(y0), y1_(y1) {
  // A degenerate range (a single point, a constant error) still needs a visible span.
  if (!(x1_ - x0_ > 1e-9)) {
    x0_ -= 0.5;
    x1_ += 0.5;
  }
  if (!(y1_ - y0_ > 1e-9)) {
    y0_ -= 0.5;
    y1_ += 0.5;
  }
}

PlotAxes PlotAxes::equal_aspect(cv::Rect area, double x0, double x1, double y0, double y1) {
  const double w = std::max(x1 - x0, 1.0), h = std::max(y1 - y0, 1.0);
  const double scale = std::min(area.width / w, area.height / h);  // pixels per metre
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  const double half_w = 0.5 * area.width / scale, half_h = 0.5 * area.height / scale;
  return PlotAxes(area, cx - half_w, cx + half_w, cy - half_h, cy + half_h);
}

cv::Point2d PlotAxes::to_pixel(double x, double y) const {
  return {area_.x + (x - x0_) / (x1_ - x0_) * area_.width, area_.y + (y1_ - y) / (y1_ - y0_) * area_.height};
}

cv::Point PlotAxes::pixel(double x, double y) const {
  const cv::Point2d p = to_pixel(x, y);
  return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
}

void PlotAxes::draw_frame(cv::Mat& img, const std::string& x_label, const std::string& y_label) const {
  double step = 1;
  for (double v : ticks(x0_, x1_, 8, step)) {
    const cv::Point p = pixel(v, y0_);
    cv::line(img, {p.x, area_.y}, {p.x, area_.y + area_.height}, kGrid, 1);
    const std::string s = tick_label(v, step);
    const cv::Size sz = cv::getTextSize(s, kAxesFont, 0.4, 1, nullptr);
    cv::putText(img, s, {p.x - sz.width / 2, area_.y + area_.height + 16}, kAxesFont, 0.4, kInk, 1,
                cv::LINE_AA);
  }
  for (double v : ticks(y0_, y1_, 6, step)) {
    const cv::Point p = pixel(x0_, v);
    cv::line(img, {area_.x, p.y}, {area_.x + area_.width, p.y}, kGrid, 1);
    const std::string s = tick_label(v, step);
    const cv::Size sz = cv::getTextSize(s, kAxesFont, 0.4, 1, nullptr);
    cv::putText(img, s, {area_.x - sz.width - 6, p.y + sz.height / 2}, kAxesFont, 0.4, kInk, 1, cv::LINE_AA);
  }
  cv::rectangle(img, area_, kInk, 1);
  const cv::Size xs = cv::getTextSize(x_label, kAxesFont, 0.5, 1, nullptr);
  cv::putText(img, x_label, {area_.x + (area_.width - xs.width) / 2, area_.y + area_.height + 36}, kAxesFont,
              0.5, kInk, 1, cv::LINE_AA);
  // Vertical text: draw horizontally on a strip, rotate it and paste it left of the axis.
  const cv::Size ys = cv::getTextSize(y_label, kAxesFont, 0.5, 1, nullptr);
  cv::Mat strip(ys.height + 8, ys.width + 4, img.type(), cv::Scalar::all(255));
  cv::putText(strip, y_label, {2, ys.height + 2}, kAxesFont, 0.5, kInk, 1, cv::LINE_AA);
  cv::rotate(strip, strip, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int left = area_.x - 50 - strip.cols;
  const int top = area_.y + (area_.height - strip.rows) / 2;
  const cv::Rect dst(left, top, strip.cols, strip.rows);
  if ((dst & cv::Rect(0, 0, img.cols, img.rows)) == dst) strip.copyTo(img(dst));
}

void PlotAxes::draw_polyline(cv::Mat& img, const std::vector<cv::Point2d>& data, const cv::Scalar& colour,
                             int thickness) const {
  if (data.empty()) return;
  std::vector<cv::Point> px;
  px.reserve(data.size());
  for (const cv::Point2d& d : data) px.push_back(pixel(d.x, d.y));
  cv::Mat roi = img(area_);
  for (cv::Point& p : px) p -= area_.tl();  // draw inside the area's view: OpenCV clips to it
  if (px.size() == 1) {
    cv::circle(roi, px[0], thickness, colour, cv::FILLED, cv::LINE_AA);
    return;
  }
  cv::polylines(roi, px, false, colour, thickness, cv::LINE_AA);
}

void draw_text(cv::Mat& img, const std::string& text, cv::Point origin, double scale,
               const cv::Scalar& colour) {
  cv::putText(img, text, origin, kAxesFont, scale, colour, 1, cv::LINE_AA);
}

void draw_dashed_line(cv::Mat& img, cv::Point a, cv::Point b, const cv::Scalar& colour, int thickness,
                      int dash) {
  const cv::Point2d d = b - a;
  const double len = std::hypot(d.x, d.y);
  if (len < 1) return;
  for (double s = 0; s < len; s += 2 * dash) {
    const double e = std::min(len, s + dash);
    const cv::Point2d p = cv::Point2d(a) + d * (s / len), q = cv::Point2d(a) + d * (e / len);
    cv::line(img, p, q, colour, thickness, cv::LINE_AA);
  }
}

void draw_legend(cv::Mat& img, cv::Point corner, const std::vector<LegendEntry>& entries) {
  int width = 0;
  for (const LegendEntry& e : entries)
    width = std::max(width, cv::getTextSize(e.label, kAxesFont, 0.45, 1, nullptr).width);
  const int row = 20;
  const cv::Rect box(corner.x, corner.y, width + 50, static_cast<int>(entries.size()) * row + 10);
  cv::rectangle(img, box, cv::Scalar::all(255), cv::FILLED);
  cv::rectangle(img, box, cv::Scalar::all(120), 1);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const int y = corner.y + 15 + static_cast<int>(i) * row;
    const cv::Point a(corner.x + 8, y - 4), b(corner.x + 32, y - 4);
    switch (e.symbol) {
      case LegendEntry::Symbol::kLine:
        cv::line(img, a, b, e.colour, 2, cv::LINE_AA);
        break;
      case LegendEntry::Symbol::kDashed:
        draw_dashed_line(img, a, b, e.colour, 1, 4);
        break;
      case LegendEntry::Symbol::kCircle:
        cv::circle(img, (a + b) / 2, 5, e.colour, cv::FILLED, cv::LINE_AA);
        break;
      case LegendEntry::Symbol::kSquare:
        cv::rectangle(img, (a + b) / 2 - cv::Point(5, 5), (a + b) / 2 + cv::Point(5, 5), e.colour,
                      cv::FILLED);
        break;
    }
    cv::putText(img, e.label, {corner.x + 40, y}, kAxesFont, 0.45, kInk, 1, cv::LINE_AA);
  }
}

}  // namespace lineloc::tools
