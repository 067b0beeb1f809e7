#include "tools/ui/static_files.hpp"

#include <map>
#include <system_error>

namespace lineloc::tools::ui {

namespace fs = std::filesystem;

namespace {

bool is_plain_segment(std::string_view s) {
  if (s.empty() || s.front() == '.') return false;  // "", ".", "..", hidden files
  for (const char c : s)
    if (c == '\\' || c == '\0' || static_cast<unsigned char>(c) < 0x20) return false;
  return true;
}

bool is_inside(const fs::path& dir, const fs::path& file) {
  auto d = dir.begin(), f = file.begin();
  for (; d != dir.end(); ++d, ++f)
    if (f == file.end() || *d != *f) return false;
  return f != file.end();
}

}  // namespace

std::optional<fs::path> resolve_static_file(const fs::path& ui_dir, std::string_view request_path) {
  if (request_path.empty() || request_path.front() != '/') return std::nullopt;
  std::string_view rest = request_path.substr(1);
  if (rest.empty()) rest = "index.html";
  fs::path relative;
  while (true) {
    const auto slash = rest.find('/');
    const std::string_view segment = rest.substr(0, slash);
    if (!is_plain_segment(segment)) return std::nullopt;
    relative /= std::string(segment);
    if (slash == std::string_view::npos) break;
    rest = rest.substr(slash + 1);
  }
  std::error_code ec;
  const fs::path file = fs::canonical(ui_dir / relative, ec);  // follows symlinks: checked below
  if (ec || !is_inside(ui_dir, file) || !fs::is_regular_file(file, ec)) return std::nullopt;
  return file;
}

std::string content_type_for(const fs::path& file) {
  static const std::map<std::string, std::string> kTypes = {
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".map", "application/json"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".jpg", "image/jpeg"},
      {".ico", "image/x-icon"},
      {".txt", "text/plain; charset=utf-8"},
      {".md", "text/plain; charset=utf-8"},
      {".woff2", "font/woff2"},
      {".wasm", "application/wasm"},
  };
  const auto it = kTypes.find(file.extension().string());
  return it == kTypes.end() ? "application/octet-stream" : it->second;
}

}  // namespace lineloc::tools::ui
