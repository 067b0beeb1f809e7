#include "tools/ui/static_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace lineloc::tools::ui {
namespace {

namespace fs = std::filesystem;

class UiStaticFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("ui_static_test." + std::to_string(::getpid()));
    fs::create_directories(root_ / "ui" / "js");
    std::ofstream(root_ / "ui" / "index.html") << "index";
    std::ofstream(root_ / "ui" / "js" / "app.js") << "app";
    std::ofstream(root_ / "ui" / ".secret") << "hidden";
    std::ofstream(root_ / "outside.txt") << "outside";
    fs::create_symlink(root_ / "outside.txt", root_ / "ui" / "escape.txt");
    fs::create_symlink(root_ / "ui" / "js" / "app.js", root_ / "ui" / "alias.js");
    ui_ = fs::canonical(root_ / "ui");
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_, ui_;
};

TEST_F(UiStaticFiles, ServesFilesUnderUi) {
  EXPECT_EQ(resolve_static_file(ui_, "/"), ui_ / "index.html");
  EXPECT_EQ(resolve_static_file(ui_, "/index.html"), ui_ / "index.html");
  EXPECT_EQ(resolve_static_file(ui_, "/js/app.js"), ui_ / "js" / "app.js");
  EXPECT_EQ(resolve_static_file(ui_, "/alias.js"), ui_ / "js" / "app.js");  // a symlink that stays inside
}

TEST_F(UiStaticFiles, RefusesEverythingThatCouldLeaveUi) {
  for (const char* path : {"/../outside.txt", "/js/../../outside.txt", "/js/../index.html", "/./index.html",
                           "//etc/passwd", "/etc/passwd", "", "index.html", "/js/", "/js", "/.secret",
                           "/escape.txt", "/js\\..\\..\\outside.txt", "/missing.html"}) {
    EXPECT_FALSE(resolve_static_file(ui_, path).has_value()) << path;
  }
  EXPECT_FALSE(resolve_static_file(ui_, std::string_view("/index.html\0x", 13)).has_value());
}

TEST(UiContentTypes, ByExtension) {
  EXPECT_EQ(content_type_for("a/index.html"), "text/html; charset=utf-8");
  EXPECT_EQ(content_type_for("app.js"), "text/javascript; charset=utf-8");
  EXPECT_EQ(content_type_for("m.mjs"), "text/javascript; charset=utf-8");
  EXPECT_EQ(content_type_for("s.css"), "text/css; charset=utf-8");
  EXPECT_EQ(content_type_for("x.bin"), "application/octet-stream");
}

}  // namespace
}  // namespace lineloc::tools::ui
