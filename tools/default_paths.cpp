#include "tools/default_paths.hpp"

#include <cstdlib>
#include <system_error>

namespace lineloc::tools {

std::filesystem::path resolve_data_dir(const DataDirs& dirs) {
  if (dirs.override_dir) return *dirs.override_dir;
  std::error_code ec;  // an unreadable source folder counts as absent
  if (std::filesystem::is_directory(dirs.source_dir, ec)) return dirs.source_dir;
  return dirs.installed_dir;
}

DataDirs default_data_dirs() {
  DataDirs dirs{std::nullopt, LINELOC_SOURCE_CONFIG, LINELOC_INSTALLED_DATA};
  if (const char* dir = std::getenv("LINELOC_DATA_DIR"); dir != nullptr && *dir != '\0')
    dirs.override_dir = dir;
  return dirs;
}

std::filesystem::path default_data_path(const std::filesystem::path& relative) {
  return resolve_data_dir(default_data_dirs()) / relative;
}

std::filesystem::path default_map_path() { return default_data_path("maps/campus.yaml"); }
std::filesystem::path default_sim_camera_path() { return default_data_path("cameras/xb3_sim.yaml"); }
std::filesystem::path default_classifier_path() { return default_data_path("classifier/camvid.yaml"); }
std::filesystem::path default_sim_classifier_path() { return default_data_path("classifier/sim.yaml"); }

DataDirs default_ui_dirs() {
  DataDirs dirs{std::nullopt, LINELOC_SOURCE_UI, std::filesystem::path(LINELOC_INSTALLED_DATA) / "ui"};
  if (const char* dir = std::getenv("LINELOC_UI_DIR"); dir != nullptr && *dir != '\0')
    dirs.override_dir = dir;
  return dirs;
}

std::filesystem::path default_ui_dir() { return resolve_data_dir(default_ui_dirs()); }

}  // namespace lineloc::tools
