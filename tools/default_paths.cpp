#include "tools/default_paths.hpp"

#include <cstdlib>

namespace lineloc::tools {

std::filesystem::path default_map_path() {
  if (const char* dir = std::getenv("LINELOC_DATA_DIR"))
    return std::filesystem::path(dir) / "maps/campus.yaml";
  const std::filesystem::path source(LINELOC_SOURCE_MAP);
  if (std::filesystem::exists(source)) return source;
  return "/usr/share/lineloc/maps/campus.yaml";
}

}  // namespace lineloc::tools
