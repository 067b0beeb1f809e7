// Canvas parts that are not world geometry: scale bar, legend and PNG output.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/atomic_write.hpp"
#include "tools/render/canvas.hpp"

namespace lineloc::tools {
namespace {

constexpr int kFurnitureFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kFontScale = 0.45;

std::string metres_label(double m) {
  char buf[32];
  if (m >= 1000)
    std::snprintf(buf, sizeof buf, "%g km", m / 1000);
  else if (m >= 1)
    std::snprintf(buf, sizeof buf, "%g m", m);
  else
    std::snprintf(buf, sizeof buf, "%g cm", m * 100);
  return buf;
}

// Top-left corner of a w x h box placed in `corner`, `inset` pixels from the image edges.
cv::Point place(Canvas::Corner corner, cv::Size box, cv::Size image, int inset) {
  const bool right = corner == Canvas::Corner::kTopRight || corner == Canvas::Corner::kBottomRight;
  const bool bottom = corner == Canvas::Corner::kBottomLeft || corner == Canvas::Corner::kBottomRight;
  return {right ? image.width - inset - box.width : inset,
          bottom ? image.height - inset - box.height : inset};
}

}  // namespace

void Canvas::draw_scale_bar(Corner corner) {
  const double visible_m = width() / scale_;
  const double length_m = round_scale_length(std::max(1e-6, visible_m / 5));
  const int bar_px = std::max(1, static_cast<int>(std::lround(length_m * scale_)));
  const std::string label = metres_label(length_m);
  int baseline = 0;
  const cv::Size text = cv::getTextSize(label, kFurnitureFont, kFontScale, 1, &baseline);
  const cv::Size box(std::max(bar_px, text.width), text.height + 12);
  const cv::Point tl = place(corner, box, image_.size(), std::max(8, options_.margin_px / 4));
  const int y = tl.y + box.height - 2;
  const cv::Scalar ink = colours::kBlack;
  cv::line(image_, {tl.x, y}, {tl.x + bar_px, y}, ink, 2, cv::LINE_8);
  cv::line(image_, {tl.x, y - 5}, {tl.x, y + 1}, ink, 1, cv::LINE_8);
  cv::line(image_, {tl.x + bar_px, y - 5}, {tl.x + bar_px, y + 1}, ink, 1, cv::LINE_8);
  draw_text_px({tl.x, tl.y + text.height}, label, ink, kFontScale);
}

void Canvas::draw_legend(const std::vector<LegendItem>& items, Corner corner) {
  if (items.empty()) return;
  constexpr int kRow = 20, kSwatch = 24, kPad = 8;
  int text_w = 0;
  for (const LegendItem& item : items) {
    int baseline = 0;
    text_w = std::max(text_w, cv::getTextSize(item.label, kFurnitureFont, kFontScale, 1, &baseline).width);
  }
  const cv::Size box(kPad * 3 + kSwatch + text_w, kPad * 2 + kRow * static_cast<int>(items.size()));
  const cv::Point tl = place(corner, box, image_.size(), std::max(8, options_.margin_px / 4));
  const cv::Rect rect = cv::Rect(tl, box) & cv::Rect(0, 0, width(), height());
  if (rect.empty()) return;
  // A translucent panel so the legend stays readable over geometry without hiding it completely.
  cv::Mat roi = image_(rect);
  cv::addWeighted(roi, 0.25, cv::Mat(roi.size(), roi.type(), options_.background), 0.75, 0, roi);
  cv::rectangle(image_, rect, colours::kGrey, 1);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const LegendItem& item = items[i];
    const int cy = tl.y + kPad + kRow * static_cast<int>(i) + kRow / 2;
    const int x0 = tl.x + kPad;
    switch (item.symbol) {
      case LegendItem::Symbol::kLine:
        cv::line(image_, {x0, cy}, {x0 + kSwatch, cy}, item.colour, 2, cv::LINE_AA);
        break;
      case LegendItem::Symbol::kPatch:
        cv::rectangle(image_, cv::Rect(x0, cy - 6, kSwatch, 12), item.colour, cv::FILLED);
        cv::rectangle(image_, cv::Rect(x0, cy - 6, kSwatch, 12), colours::kDarkGrey, 1);
        break;
      case LegendItem::Symbol::kPoint:
        cv::circle(image_, {x0 + kSwatch / 2, cy}, 4, item.colour, cv::FILLED, cv::LINE_AA);
        break;
    }
    draw_text_px({x0 + kSwatch + kPad, cy + 5}, item.label, colours::kBlack, kFontScale);
  }
}

void Canvas::draw_caption(const std::string& text, Corner corner, const Colour& colour, double font_scale) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFurnitureFont, font_scale, 1, &baseline);
  const cv::Point tl = place(corner, {size.width, size.height + baseline}, image_.size(), 6);
  draw_text_px({tl.x, tl.y + size.height}, text, colour, font_scale);
}

Status Canvas::save_png(const std::filesystem::path& path) const {
  std::vector<unsigned char> png;
  try {
    if (!cv::imencode(".png", image_, png)) return Error{path.string() + ": PNG encoding failed"};
  } catch (const cv::Exception& e) {
    return Error{path.string() + ": PNG encoding failed: " + e.what()};
  }
  return write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace lineloc::tools
