#include "core/stereo/disparity_matcher.hpp"
#include "core/common/size_text.hpp"

#include <cmath>
#include <limits>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

namespace lineloc {

namespace {

constexpr float kInvalid = std::numeric_limits<float>::infinity();

int opencv_mode(SgbmMode mode) {
  switch (mode) {
    case SgbmMode::kSgbm:
      return cv::StereoSGBM::MODE_SGBM;
    case SgbmMode::kSgbm3Way:
      return cv::StereoSGBM::MODE_SGBM_3WAY;
    case SgbmMode::kHH:
      return cv::StereoSGBM::MODE_HH;
    case SgbmMode::kHH4:
      return cv::StereoSGBM::MODE_HH4;
  }
  return cv::StereoSGBM::MODE_SGBM_3WAY;
}

}  // namespace

Result<DisparityMatcher> DisparityMatcher::create(const DisparityOptions& options) {
  if (Status s = validate(options); !s.ok()) return Error{"disparity options: " + s.error().message};
  DisparityMatcher m;
  m.options_ = options;
  const DisparityOptions& o = options;
  m.left_matcher_ = cv::StereoSGBM::create(o.min_disparity, o.num_disparities, o.block_size, 0, 0,
                                           o.disp12_max_diff, o.pre_filter_cap, o.uniqueness_ratio,
                                           o.speckle_window, o.speckle_range, opencv_mode(o.mode));
  if (o.wls) {
    m.wls_ = cv::ximgproc::createDisparityWLSFilter(m.left_matcher_);
    m.wls_->setLambda(o.wls_lambda);
    m.wls_->setSigmaColor(o.wls_sigma);
    m.right_matcher_ = cv::ximgproc::createRightMatcher(m.left_matcher_);
  }
  return m;
}

Status DisparityMatcher::compute(const cv::Mat& left, const cv::Mat& right, cv::Mat& measured,
                                 cv::Mat* filled) {
  if (left.empty() || left.size() != right.size() || left.type() != right.type()) {
    return Error{"disparity: left " + size_text(left.size()) + " and right " + size_text(right.size()) +
                 " views must be non-empty and of the same size and type"};
  }
  if (left.type() != CV_8UC1 && left.type() != CV_8UC3) {
    return Error{"disparity: views must be 8-bit grey or BGR"};
  }
  const DisparityOptions& o = options_;
  if (left.cols <= o.min_disparity + o.num_disparities + o.block_size) {
    return Error{"disparity: views " + std::to_string(left.cols) + " px wide leave no room for " +
                 std::to_string(o.num_disparities) + " disparities"};
  }
  // OpenCV's cost sums over channels, so the smoothness penalties scale with them (as in its samples).
  const int area = left.channels() * o.block_size * o.block_size;
  left_matcher_->setP1(o.p1_factor * area);
  left_matcher_->setP2(o.p2_factor * area);
  try {
    left_matcher_->compute(left, right, raw_left_);
    if (!o.wls) {
      fixed_point_to_disparity(raw_left_, o.min_disparity, measured);
      if (o.texture_threshold > 0)
        invalidate_untextured(left, o.block_size, o.texture_threshold, measured, texture_);
      if (filled) fill_holes(measured, o.fill_median, *filled, fill_scratch_);
      return ok_status();
    }
    right_matcher_->compute(right, left, raw_right_);
    wls_->filter(raw_left_, left, wls_out_, raw_right_);
  } catch (const cv::Exception& e) {
    return Error{std::string("disparity: OpenCV failed: ") + e.what()};
  }
  // The filter fills everything it can reach; its confidence says which of those pixels rest on a match
  // that survived the left-right check, so only those count as measured.
  const cv::Mat confidence = wls_->getConfidenceMap();
  fixed_point_to_disparity(wls_out_, o.min_disparity, measured);
  if (filled) measured.copyTo(*filled);
  const cv::Rect roi = wls_->getROI();
  const float min_conf = static_cast<float>(o.wls_min_confidence);
  cv::parallel_for_(cv::Range(0, measured.rows), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      float* d = measured.ptr<float>(y);
      const float* c = confidence.ptr<float>(y);
      const bool row_in = y >= roi.y && y < roi.y + roi.height;
      for (int x = 0; x < measured.cols; ++x) {
        if (!row_in || x < roi.x || x >= roi.x + roi.width || c[x] < min_conf) d[x] = kInvalid;
      }
    }
  });
  if (o.texture_threshold > 0)
    invalidate_untextured(left, o.block_size, o.texture_threshold, measured, texture_);
  return ok_status();
}

void invalidate_untextured(const cv::Mat& left, int block_size, double threshold, cv::Mat& disparity,
                           cv::Mat& scratch) {
  cv::Mat grey;
  if (left.channels() == 3) {
    cv::cvtColor(left, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = left;
  }
  // |d/dx| of the 3x3 Sobel is 8 times the grey-level step per pixel; the box filter's mean over the
  // matching window is what the match cost can see along the row.
  cv::Sobel(grey, scratch, CV_32F, 1, 0, 3, 1.0 / 8.0);
  scratch = cv::abs(scratch);
  cv::boxFilter(scratch, scratch, CV_32F, cv::Size(block_size, block_size));
  const float limit = static_cast<float>(threshold);
  cv::parallel_for_(cv::Range(0, disparity.rows), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      float* d = disparity.ptr<float>(y);
      const float* t = scratch.ptr<float>(y);
      for (int x = 0; x < disparity.cols; ++x) {
        if (t[x] < limit) d[x] = kInvalid;
      }
    }
  });
}

void fixed_point_to_disparity(const cv::Mat& fixed16, int min_disparity, cv::Mat& disparity) {
  disparity.create(fixed16.size(), CV_32FC1);
  const int lowest = min_disparity * 16;
  cv::parallel_for_(cv::Range(0, fixed16.rows), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      const int16_t* in = fixed16.ptr<int16_t>(y);
      float* out = disparity.ptr<float>(y);
      for (int x = 0; x < fixed16.cols; ++x) out[x] = in[x] < lowest ? kInvalid : in[x] * (1.0f / 16.0f);
    }
  });
}

void fill_holes(const cv::Mat& measured, int median_size, cv::Mat& filled, cv::Mat& scratch) {
  // Without a median the scanline fill writes straight into `filled`; with one it goes to `scratch` first.
  cv::Mat& lines = median_size >= 3 ? scratch : filled;
  measured.copyTo(lines);
  cv::parallel_for_(cv::Range(0, lines.rows), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      float* d = lines.ptr<float>(y);
      const int w = lines.cols;
      int x = 0;
      while (x < w) {
        if (std::isfinite(d[x])) {
          ++x;
          continue;
        }
        int end = x;
        while (end < w && !std::isfinite(d[end])) ++end;
        const float before = x > 0 ? d[x - 1] : kInvalid;
        const float after = end < w ? d[end] : kInvalid;
        const float value = std::min(before, after);  // inf only when the whole row is a hole
        for (int i = x; i < end; ++i) d[i] = value;
        x = end;
      }
    }
  });
  if (median_size >= 3) cv::medianBlur(lines, filled, median_size);
}

double disparity_density(const cv::Mat& disparity) {
  if (disparity.empty()) return 0;
  size_t finite = 0;
  for (int y = 0; y < disparity.rows; ++y) {
    const float* d = disparity.ptr<float>(y);
    for (int x = 0; x < disparity.cols; ++x) finite += std::isfinite(d[x]) ? 1 : 0;
  }
  return static_cast<double>(finite) / static_cast<double>(disparity.total());
}

}  // namespace lineloc
