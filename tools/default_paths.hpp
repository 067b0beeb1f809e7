// Where the shipped data lives: next to the binary's source tree in a build, under /usr/share/lineloc once
// installed. LINELOC_DATA_DIR overrides both.
#pragma once

#include <filesystem>

namespace lineloc::tools {

std::filesystem::path default_map_path();

}  // namespace lineloc::tools
