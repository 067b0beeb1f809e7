// StereoOptions from the `stereo:` section of a YAML configuration (or of a file holding only that section,
// as `lineloc disparity --options` takes). Every key is optional and defaults to StereoOptions{}; unknown
// keys, wrong types and out-of-range values are errors naming the file, the line and the key path.
#pragma once

#include <filesystem>
#include <string>

#include "core/common/result.hpp"
#include "core/stereo/stereo_options.hpp"

namespace YAML {
class Node;
}

namespace lineloc {

// `node` is the value of `stereo:`; `source` names the file for messages.
Result<StereoOptions> stereo_options_from_yaml(const YAML::Node& node, const std::string& source);
// Reads FILE and parses its `stereo:` section (absent = defaults); other top-level sections are left alone.
Result<StereoOptions> load_stereo_options(const std::filesystem::path& file);

}  // namespace lineloc
