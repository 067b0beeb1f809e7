// Whole-or-nothing file output: a temporary file in the same directory, flushed, then renamed over `path`.
// On failure `path` is left as it was and the temporary file is removed. Used for maps, models and pictures.
#pragma once

#include <filesystem>
#include <string_view>

#include "core/common/result.hpp"

namespace lineloc {

Status write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace lineloc
