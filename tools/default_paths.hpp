// Where the shipped data lives: next to the binary's source tree in a build, under /usr/share/lineloc once
// installed. LINELOC_DATA_DIR overrides both.
#pragma once

#include <filesystem>

namespace lineloc::tools {

// A file of the shipped data by its path under config/ (e.g. "cameras/xb3_sim.yaml").
std::filesystem::path default_data_path(const std::filesystem::path& relative);

std::filesystem::path default_map_path();             // maps/campus.yaml
std::filesystem::path default_sim_camera_path();      // cameras/xb3_sim.yaml
std::filesystem::path default_classifier_path();      // classifier/camvid.yaml (real images)
std::filesystem::path default_sim_classifier_path();  // classifier/sim.yaml (rendered images)

}  // namespace lineloc::tools
