// Which file under ui/ a GET names, and its content type. The request path (already percent-decoded by the
// HTTP library) is refused unless every segment is a plain name: no "..", ".", empty segments, hidden
// names, backslashes or NULs; the file found must then resolve, symlinks followed, inside ui/.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace lineloc::tools::ui {

// `ui_dir` must be canonical. "/" is index.html. nullopt: refused or no such regular file (both 404).
std::optional<std::filesystem::path> resolve_static_file(const std::filesystem::path& ui_dir,
                                                         std::string_view request_path);

// By extension: text/html, text/javascript (.js, .mjs), text/css, application/json, image/svg+xml, ...;
// application/octet-stream for anything else.
std::string content_type_for(const std::filesystem::path& file);

}  // namespace lineloc::tools::ui
