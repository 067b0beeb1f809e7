// Where the shipped data (config/ of the source tree: maps, cameras, classifier models, profiles) lives:
// LINELOC_DATA_DIR when set; else the source tree's config/ when it exists (a build run from its checkout);
// else the installed copy, <datadir>/lineloc (/usr/share/lineloc in the .deb).
#pragma once

#include <filesystem>
#include <optional>

namespace lineloc::tools {

// The folders the shipped data may come from, in order of precedence.
struct DataDirs {
  std::optional<std::filesystem::path> override_dir;  // LINELOC_DATA_DIR, when set and not empty
  std::filesystem::path source_dir;                   // the source tree's config/, compiled in
  std::filesystem::path installed_dir;                // CMAKE_INSTALL_FULL_DATADIR/lineloc, compiled in
};

// The override when given, else source_dir when it is a folder, else installed_dir.
std::filesystem::path resolve_data_dir(const DataDirs& dirs);

// This process's folders: the environment and the compile-time paths.
DataDirs default_data_dirs();

// A file of the shipped data by its path under config/ (e.g. "cameras/xb3_sim.yaml").
std::filesystem::path default_data_path(const std::filesystem::path& relative);

std::filesystem::path default_map_path();             // maps/campus.yaml
std::filesystem::path default_sim_camera_path();      // cameras/xb3_sim.yaml
std::filesystem::path default_classifier_path();      // classifier/camvid.yaml (real images)
std::filesystem::path default_sim_classifier_path();  // classifier/sim.yaml (rendered images)

// The browser interface's files (`lineloc ui`): LINELOC_UI_DIR when set; else the source tree's ui/ when it
// exists; else <datadir>/lineloc/ui (/usr/share/lineloc/ui in the .deb).
DataDirs default_ui_dirs();
std::filesystem::path default_ui_dir();

}  // namespace lineloc::tools
