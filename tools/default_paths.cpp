#include "tools/default_paths.hpp"

#include <cstdlib>

namespace lineloc::tools {

std::filesystem::path default_data_path(const std::filesystem::path& relative) {
  if (const char* dir = std::getenv("LINELOC_DATA_DIR")) return std::filesystem::path(dir) / relative;
  const std::filesystem::path source = std::filesystem::path(LINELOC_SOURCE_CONFIG) / relative;
  if (std::filesystem::exists(source)) return source;
  return std::filesystem::path("/usr/share/lineloc") / relative;
}

std::filesystem::path default_map_path() { return default_data_path("maps/campus.yaml"); }
std::filesystem::path default_sim_camera_path() { return default_data_path("cameras/xb3_sim.yaml"); }
std::filesystem::path default_classifier_path() { return default_data_path("classifier/camvid.yaml"); }
std::filesystem::path default_sim_classifier_path() { return default_data_path("classifier/sim.yaml"); }

}  // namespace lineloc::tools
