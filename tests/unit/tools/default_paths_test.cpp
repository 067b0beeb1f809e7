#include "tools/default_paths.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace lineloc::tools {
namespace {

namespace fs = std::filesystem;

TEST(DefaultPaths, TheOverrideWinsOverAnExistingSourceTree) {
  const DataDirs dirs{fs::path("/opt/lineloc-data"), LINELOC_CONFIG_DIR, "/usr/share/lineloc"};
  EXPECT_EQ(resolve_data_dir(dirs), fs::path("/opt/lineloc-data"));
}

TEST(DefaultPaths, AnExistingSourceTreeWinsOverTheInstalledCopy) {
  const DataDirs dirs{std::nullopt, LINELOC_CONFIG_DIR, "/usr/share/lineloc"};
  EXPECT_EQ(resolve_data_dir(dirs), fs::path(LINELOC_CONFIG_DIR));
}

TEST(DefaultPaths, WithoutTheSourceTreeTheInstalledCopyIsUsed) {
  const DataDirs dirs{std::nullopt, "/nonexistent/lineloc/config", "/usr/share/lineloc"};
  EXPECT_EQ(resolve_data_dir(dirs), fs::path("/usr/share/lineloc"));
}

TEST(DefaultPaths, TheEnvironmentOverridesAndAnEmptyValueDoesNot) {
  const char* saved = std::getenv("LINELOC_DATA_DIR");
  const std::string restore = saved ? saved : "";
  setenv("LINELOC_DATA_DIR", "/srv/lineloc", 1);
  EXPECT_EQ(default_map_path(), fs::path("/srv/lineloc/maps/campus.yaml"));
  setenv("LINELOC_DATA_DIR", "", 1);
  EXPECT_FALSE(default_data_dirs().override_dir.has_value());
  // In a build, the compiled-in source tree is this checkout's config/, which exists.
  EXPECT_EQ(default_map_path(), fs::path(LINELOC_CONFIG_DIR) / "maps/campus.yaml");
  if (saved) {
    setenv("LINELOC_DATA_DIR", restore.c_str(), 1);
  } else {
    unsetenv("LINELOC_DATA_DIR");
  }
}

TEST(DefaultPaths, TheUiFolderIsTheSourceTreesUiElseTheInstalledOne) {
  const DataDirs dirs = default_ui_dirs();
  EXPECT_EQ(dirs.source_dir.filename(), "ui");
  EXPECT_EQ(dirs.installed_dir.filename(), "ui");
  EXPECT_EQ(dirs.installed_dir.parent_path().filename(), "lineloc");  // <datadir>/lineloc/ui
  const char* saved = std::getenv("LINELOC_UI_DIR");
  if (saved == nullptr) {
    // In a build, the source tree's ui/ exists (it holds at least index.html).
    EXPECT_EQ(default_ui_dir(), dirs.source_dir);
    EXPECT_TRUE(fs::is_regular_file(default_ui_dir() / "index.html"));
  }
}

}  // namespace
}  // namespace lineloc::tools
