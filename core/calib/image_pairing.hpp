// Which left image goes with which right image. Calibration sets are usually named left01.jpg / right01.jpg
// (OpenCV's sample) or frame_0001_L.png / frame_0001_R.png: when every name carries a number, unique on its
// side, the pairs are matched by it, so a missing or extra image is named instead of shifting every later
// pair; otherwise they are matched in sorted order. Pure: works on names, touches no file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.hpp"

namespace lineloc::calib {

enum class PairingMethod { kByNumber, kBySortedOrder };
const char* to_string(PairingMethod method);  // "by the number in the file name", "by sorted order"

struct ImagePair {
  std::filesystem::path left, right;
};

struct ImagePairing {
  PairingMethod method = PairingMethod::kBySortedOrder;
  std::vector<ImagePair> pairs;  // sorted by number, or in sorted order
};

// The last run of digits in the file name's stem ("left07.jpg" -> 7, "cam1_0042.png" -> 42); nullopt if none.
std::optional<long long> file_number(const std::filesystem::path& path);

// Pairs the two lists. Errors (counts differ; a number on one side only) name the files involved.
Result<ImagePairing> pair_images(std::vector<std::filesystem::path> left,
                                 std::vector<std::filesystem::path> right);

}  // namespace lineloc::calib
