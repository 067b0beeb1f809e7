#include "core/stereo/disparity_options.hpp"

#include <cmath>
#include <string>

namespace lineloc {

const char* to_string(SgbmMode mode) {
  switch (mode) {
    case SgbmMode::kSgbm:
      return "sgbm";
    case SgbmMode::kSgbm3Way:
      return "sgbm_3way";
    case SgbmMode::kHH:
      return "hh";
    case SgbmMode::kHH4:
      return "hh4";
  }
  return "?";
}

std::optional<SgbmMode> parse_sgbm_mode(std::string_view text) {
  for (SgbmMode m : {SgbmMode::kSgbm, SgbmMode::kSgbm3Way, SgbmMode::kHH, SgbmMode::kHH4}) {
    if (text == to_string(m)) return m;
  }
  return std::nullopt;
}

Status validate(const DisparityOptions& o) {
  auto bad = [](const std::string& field, const std::string& why) { return Error{field + ": " + why}; };
  if (o.num_disparities < 16 || o.num_disparities % 16 != 0 || o.num_disparities > 1024) {
    return bad("num_disparities",
               std::to_string(o.num_disparities) + " must be a multiple of 16 in 16..1024");
  }
  if (o.min_disparity < -1024 || o.min_disparity > 1024) {
    return bad("min_disparity", std::to_string(o.min_disparity) + " is outside -1024..1024");
  }
  if (o.block_size < 1 || o.block_size > 21 || o.block_size % 2 == 0) {
    return bad("block_size", std::to_string(o.block_size) + " must be odd in 1..21");
  }
  if (o.p1_factor < 0 || o.p2_factor <= o.p1_factor) {
    return bad("p2_factor", "P1 and P2 factors must satisfy 0 <= p1_factor < p2_factor");
  }
  if (o.uniqueness_ratio < 0 || o.uniqueness_ratio > 100) return bad("uniqueness_ratio", "must be in 0..100");
  if (o.speckle_window < 0) return bad("speckle_window", "must be >= 0");
  if (o.speckle_range < 0) return bad("speckle_range", "must be >= 0");
  if (o.pre_filter_cap < 1 || o.pre_filter_cap > 63) return bad("pre_filter_cap", "must be in 1..63");
  if (!(o.texture_threshold >= 0) || !std::isfinite(o.texture_threshold)) {
    return bad("texture_threshold", "must be a finite number >= 0");
  }
  if (!(o.wls_lambda > 0)) return bad("wls_lambda", "must be > 0");
  if (!(o.wls_sigma > 0)) return bad("wls_sigma", "must be > 0");
  if (!(o.wls_min_confidence >= 0 && o.wls_min_confidence <= 255)) {
    return bad("wls_min_confidence", "must be in 0..255");
  }
  if (o.fill_median != 0 && o.fill_median != 3 && o.fill_median != 5) {
    return bad("fill_median",
               std::to_string(o.fill_median) + " must be 0, 3 or 5 (cv::medianBlur on floats)");
  }
  return ok_status();
}

}  // namespace lineloc
