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

}  // namespace
}  // namespace lineloc::tools
