// LocalizerOptions from the `localization:` section of a YAML configuration (the daemon's file or the one
// `lineloc replay --config` takes). Every key is optional and defaults to LocalizerOptions{}; unknown keys
// and wrong types are errors naming the key path and the line.
#pragma once

#include <filesystem>
#include <string>

#include "core/common/result.hpp"
#include "core/mcl/localizer_options.hpp"

namespace YAML {
class Node;
}

namespace lineloc {

// `node` is the value of `localization:`; `source` names the file for messages.
Result<LocalizerOptions> localizer_options_from_yaml(const YAML::Node& node, const std::string& source);
// Reads FILE and parses its `localization:` section (absent section = defaults). Other top-level sections
// are left for their owners.
Result<LocalizerOptions> load_localizer_options(const std::filesystem::path& file);

}  // namespace lineloc
