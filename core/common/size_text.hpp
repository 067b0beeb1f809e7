// "WIDTHxHEIGHT", the way every image-size message spells a size.
#pragma once

#include <opencv2/core/types.hpp>
#include <string>

namespace lineloc {

inline std::string size_text(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

}  // namespace lineloc
