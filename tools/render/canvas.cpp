#include "tools/render/canvas.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace lineloc::tools {
namespace {

constexpr int kShift = 4;  // OpenCV sub-pixel bits: coordinates are passed as pixel * 16
constexpr double kSub = 1 << kShift;

cv::Point subpixel(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x * kSub)), static_cast<int>(std::lround(p.y * kSub))};
}

// Liang-Barsky: clips segment a-b to `r` in place; false when nothing is left.
bool clip_segment(cv::Point2d& a, cv::Point2d& b, const cv::Rect2d& r) {
  const cv::Point2d d = b - a;
  double t0 = 0, t1 = 1;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - r.x, r.x + r.width - a.x, a.y - r.y, r.y + r.height - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const cv::Point2d a0 = a;
  a = a0 + t0 * d;
  b = a0 + t1 * d;
  return true;
}

// Sutherland-Hodgman against one half-plane, given as "inside" and "intersection" functions.
template <typename Inside, typename Cross>
std::vector<cv::Point2d> clip_half(const std::vector<cv::Point2d>& in, Inside inside, Cross cross) {
  std::vector<cv::Point2d> out;
  out.reserve(in.size() + 4);
  for (std::size_t i = 0; i < in.size(); ++i) {
    const cv::Point2d& cur = in[i];
    const cv::Point2d& prev = in[(i + in.size() - 1) % in.size()];
    const bool ci = inside(cur), pi = inside(prev);
    if (ci != pi) out.push_back(cross(prev, cur));
    if (ci) out.push_back(cur);
  }
  return out;
}

// Clips a filled ring to `r`. The edges this adds run along `r`, which lies outside the image.
std::vector<cv::Point2d> clip_ring(std::vector<cv::Point2d> ring, const cv::Rect2d& r) {
  const double x0 = r.x, x1 = r.x + r.width, y0 = r.y, y1 = r.y + r.height;
  const auto at_x = [](double x) {
    return [x](const cv::Point2d& p, const cv::Point2d& q) {
      return cv::Point2d(x, p.y + (q.y - p.y) * (x - p.x) / (q.x - p.x));
    };
  };
  const auto at_y = [](double y) {
    return [y](const cv::Point2d& p, const cv::Point2d& q) {
      return cv::Point2d(p.x + (q.x - p.x) * (y - p.y) / (q.y - p.y), y);
    };
  };
  ring = clip_half(
      ring, [&](const cv::Point2d& p) { return p.x >= x0; }, at_x(x0));
  if (!ring.empty())
    ring = clip_half(
        ring, [&](const cv::Point2d& p) { return p.x <= x1; }, at_x(x1));
  if (!ring.empty())
    ring = clip_half(
        ring, [&](const cv::Point2d& p) { return p.y >= y0; }, at_y(y0));
  if (!ring.empty())
    ring = clip_half(
        ring, [&](const cv::Point2d& p) { return p.y <= y1; }, at_y(y1));
  return ring;
}

}  // namespace

double round_scale_length(double max_length) {
  const double decade = std::pow(10.0, std::floor(std::log10(max_length)));
  for (const double step : {5.0, 2.0, 1.0})
    if (step * decade <= max_length * (1 + 1e-12)) return step * decade;
  return decade;
}

Canvas::Canvas(const Box2& world, const Options& options) : world_(world), options_(options) {
  if (world_.empty()) world_ = Box2{Vec2(-0.5, -0.5), Vec2(0.5, 0.5)};
  for (int axis = 0; axis < 2; ++axis) {
    if (world_.max[axis] - world_.min[axis] < 1e-9) {
      world_.min[axis] -= 0.5;
      world_.max[axis] += 0.5;
    }
  }
  options_.margin_px = std::max(0, options_.margin_px);
  const int inner = std::max(16, options_.max_size_px - 2 * options_.margin_px);
  const Vec2 size = world_.size();
  scale_ = inner / std::max(size.x(), size.y());
  const int w = static_cast<int>(std::ceil(size.x() * scale_)) + 2 * options_.margin_px;
  const int h = static_cast<int>(std::ceil(size.y() * scale_)) + 2 * options_.margin_px;
  image_ = cv::Mat(h, w, CV_8UC3, options_.background);
}

Box2 Canvas::visible_world() const {
  Box2 b;
  b.extend(to_world({0, 0}));
  b.extend(to_world({static_cast<double>(width()), static_cast<double>(height())}));
  return b;
}

cv::Point2d Canvas::to_pixel(const Vec2& w) const {
  return {options_.margin_px + (w.x() - world_.min.x()) * scale_,
          options_.margin_px + (world_.max.y() - w.y()) * scale_};
}

Vec2 Canvas::to_world(const cv::Point2d& p) const {
  return {world_.min.x() + (p.x - options_.margin_px) / scale_,
          world_.max.y() - (p.y - options_.margin_px) / scale_};
}

cv::Rect2d Canvas::clip_rect() const {
  constexpr double pad = 64;  // wider than any stroke, so clipped ends and added edges stay out of view
  return {-pad, -pad, width() + 2 * pad, height() + 2 * pad};
}

void Canvas::line_px(cv::Point2d a, cv::Point2d b, const Stroke& stroke) {
  if (!clip_segment(a, b, clip_rect())) return;
  cv::line(image_, subpixel(a), subpixel(b), stroke.colour, std::max(1, stroke.thickness_px), cv::LINE_AA,
           kShift);
}

void Canvas::draw_segment(const Segment& s, const Stroke& stroke) {
  line_px(to_pixel(s.a), to_pixel(s.b), stroke);
}

void Canvas::draw_segments(const std::vector<Segment>& segments, const Stroke& stroke) {
  for (const Segment& s : segments) draw_segment(s, stroke);
}

void Canvas::draw_polyline(const std::vector<Vec2>& points, const Stroke& stroke, bool closed) {
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    line_px(to_pixel(points[i]), to_pixel(points[i + 1]), stroke);
  if (closed && points.size() > 2) line_px(to_pixel(points.back()), to_pixel(points.front()), stroke);
}

void Canvas::draw_polygon(const std::vector<Vec2>& ring, const std::optional<Colour>& fill,
                          const std::optional<Stroke>& outline) {
  if (fill && ring.size() >= 3) {
    std::vector<cv::Point2d> px;
    px.reserve(ring.size());
    for (const Vec2& p : ring) px.push_back(to_pixel(p));
    px = clip_ring(std::move(px), clip_rect());
    if (px.size() >= 3) {
      std::vector<cv::Point> pts;
      pts.reserve(px.size());
      for (const cv::Point2d& p : px) pts.push_back(subpixel(p));
      const cv::Point* data = pts.data();
      const int n = static_cast<int>(pts.size());
      cv::fillPoly(image_, &data, &n, 1, *fill, cv::LINE_AA, kShift);
    }
  }
  if (outline) draw_polyline(ring, *outline, true);
}

void Canvas::draw_point(const Vec2& p, const Colour& colour, double radius_px) {
  const cv::Point2d c = to_pixel(p);
  if (!clip_rect().contains(c)) return;
  cv::circle(image_, subpixel(c), static_cast<int>(std::lround(std::max(0.5, radius_px) * kSub)), colour,
             cv::FILLED, cv::LINE_AA, kShift);
}

void Canvas::draw_points(const std::vector<Vec2>& points, const Colour& colour, double radius_px) {
  for (const Vec2& p : points) draw_point(p, colour, radius_px);
}

void Canvas::draw_pose(const Pose2& pose, const Colour& colour, double arrow_px, int thickness_px) {
  const cv::Point2d c = to_pixel(pose.translation());
  // Image y points south, so the heading's north component flips sign.
  const cv::Point2d tip = c + arrow_px * cv::Point2d(std::cos(pose.theta), -std::sin(pose.theta));
  cv::Point2d a = c, b = tip;
  if (clip_segment(a, b, clip_rect()) && a == c && b == tip)
    cv::arrowedLine(image_, subpixel(c), subpixel(tip), colour, thickness_px, cv::LINE_AA, kShift, 0.35);
  draw_point(pose.translation(), colour, thickness_px + 1.5);
}

void Canvas::draw_circle(const Vec2& centre, double radius_m, const Stroke& stroke,
                         const std::optional<Colour>& fill) {
  if (fill) {
    std::vector<Vec2> ring;
    ring.reserve(96);
    for (int i = 0; i < 96; ++i) {
      const double a = i * 2 * std::numbers::pi / 96;
      ring.push_back(centre + radius_m * Vec2(std::cos(a), std::sin(a)));
    }
    draw_polygon(ring, fill, std::nullopt);
  }
  draw_ellipse(centre, radius_m, radius_m, 0.0, stroke);
}

void Canvas::draw_ellipse(const Vec2& centre, double a_m, double b_m, double angle, const Stroke& stroke) {
  // Drawn as a polygon through our clipping: cv::ellipse takes int axes and would overflow when huge.
  const int n = 96;
  std::vector<Vec2> ring;
  ring.reserve(n);
  const double c = std::cos(angle), s = std::sin(angle);
  for (int i = 0; i < n; ++i) {
    const double t = i * 2 * std::numbers::pi / n;
    const double x = a_m * std::cos(t), y = b_m * std::sin(t);
    ring.push_back(centre + Vec2(c * x - s * y, s * x + c * y));
  }
  draw_polyline(ring, stroke, true);
}

void Canvas::draw_covariance(const Vec2& mean, const Eigen::Matrix2d& covariance, double n_sigma,
                             const Stroke& stroke) {
  // Closed form for a symmetric 2x2: eigenvalues and the angle of the major axis.
  const double a = covariance(0, 0), b = 0.5 * (covariance(0, 1) + covariance(1, 0)), d = covariance(1, 1);
  const double mid = 0.5 * (a + d), r = std::hypot(0.5 * (a - d), b);
  const double l1 = std::max(0.0, mid + r), l2 = std::max(0.0, mid - r);
  const double angle = 0.5 * std::atan2(2 * b, a - d);
  draw_ellipse(mean, n_sigma * std::sqrt(l1), n_sigma * std::sqrt(l2), angle, stroke);
}

void Canvas::draw_text(const Vec2& world, const std::string& text, const Colour& colour, double font_scale,
                       cv::Point offset_px) {
  const cv::Point2d p = to_pixel(world) + cv::Point2d(offset_px);
  if (!clip_rect().contains(p)) return;
  draw_text_px(cv::Point(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))), text,
               colour, font_scale);
}

void Canvas::draw_text_px(cv::Point baseline_px, const std::string& text, const Colour& colour,
                          double font_scale) {
  const int thickness = font_scale > 0.7 ? 2 : 1;
  cv::putText(image_, text, baseline_px, cv::FONT_HERSHEY_SIMPLEX, font_scale, options_.background,
              thickness + 2, cv::LINE_AA);
  cv::putText(image_, text, baseline_px, cv::FONT_HERSHEY_SIMPLEX, font_scale, colour, thickness,
              cv::LINE_AA);
}

}  // namespace lineloc::tools
