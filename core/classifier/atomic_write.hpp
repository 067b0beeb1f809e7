// Whole-or-nothing file output: a temporary file in the same directory, flushed, then renamed over `path`.
// On failure `path` is left as it was and the temporary file is removed. (core/map/map_yaml.cpp and
// tools/render keep their own private copies of the same idea.)
#pragma once

#include <filesystem>
#include <string_view>

#include "core/common/result.hpp"

namespace lineloc {

Status write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace lineloc
