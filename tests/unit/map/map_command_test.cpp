// `lineloc map ...` driven through CLI11 in-process (the lineloc binary needs every command to link).
#include <gtest/gtest.h>

#include <fstream>

#include "core/map/map_yaml.hpp"
#include "tools/commands.hpp"

namespace lineloc::tools {
namespace {

class MapCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("lineloc_mapcmd_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Runs `lineloc map ARGS...`, returns the exit code; stderr is captured into err_.
  int run(std::vector<std::string> args) {
    CLI::App app{"lineloc"};
    CommandContext ctx;
    register_map_command(app, ctx);
    args.insert(args.begin(), "map");
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    ::testing::internal::CaptureStderr();
    ::testing::internal::CaptureStdout();
    int code = 0;
    try {
      app.parse(reversed);
      code = ctx.exit_code;
    } catch (const CLI::ParseError& e) {
      code = 100 + e.get_exit_code();
    }
    out_ = ::testing::internal::GetCapturedStdout();
    err_ = ::testing::internal::GetCapturedStderr();
    return code;
  }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream((dir_ / name).string(), std::ios::binary) << text;
    return (dir_ / name).string();
  }
  std::filesystem::path dir_;
  std::string out_, err_;
};

TEST_F(MapCommandTest, ImportInfoRenderHappyPath) {
  const std::string osm = write("a.osm", R"(<?xml version="1.0"?><osm version="0.6">
  <node id="1" lat="-12.0500" lon="-77.0800"/><node id="2" lat="-12.0500" lon="-77.0799"/>
  <node id="3" lat="-12.0499" lon="-77.0799"/><node id="4" lat="-12.0499" lon="-77.0800"/>
  <way id="1"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="4"/><nd ref="1"/><tag k="building" v="yes"/></way>
</osm>)");
  const std::string yaml = (dir_ / "m.yaml").string();
  ASSERT_EQ(run({"import", osm, "--out", yaml, "--origin=-12.05,-77.08"}), 0) << err_;
  EXPECT_NE(out_.find("buildings: 1 (1 rings)"), std::string::npos) << out_;
  EXPECT_NE(out_.find("(c) OpenStreetMap contributors, ODbL 1.0"), std::string::npos) << out_;
  Result<LineMap> map = load_map(yaml);
  ASSERT_TRUE(map) << map.error().message;
  EXPECT_EQ(map->polygons.size(), 1u);
  EXPECT_NEAR(map->origin->lat, -12.05, 1e-9);

  ASSERT_EQ(run({"info", yaml}), 0) << err_;
  EXPECT_NE(out_.find("polygons: 1"), std::string::npos) << out_;
  EXPECT_NE(out_.find("walls: 4, total length 43.9 m"), std::string::npos) << out_;

  const std::string png = (dir_ / "m.png").string();
  ASSERT_EQ(run({"render", yaml, "--out", png, "--size", "300"}), 0) << err_;
  EXPECT_TRUE(std::filesystem::exists(png));
}

TEST_F(MapCommandTest, BadInputsExitTwoAndWriteNothing) {
  const std::string out = (dir_ / "out.yaml").string();
  const std::string garbage = write("g.osm", "not osm");
  EXPECT_EQ(run({"import", garbage, "--out", out}), 2);
  EXPECT_NE(err_.find("lineloc: " + garbage + ": cannot read OSM XML"), std::string::npos) << err_;
  EXPECT_EQ(run({"import", garbage, "--out", out, "--origin", "12"}), 2);
  EXPECT_NE(err_.find("--origin '12': expected LAT,LON"), std::string::npos) << err_;
  EXPECT_EQ(run({"import", garbage, "--out", out, "--bbox=1,2,0,3"}), 2);
  EXPECT_NE(err_.find("--bbox: bbox south must be less than north"), std::string::npos) << err_;
  const std::string empty = write("e.geojson", R"({"type": "FeatureCollection", "features": []})");
  EXPECT_EQ(run({"import", empty, "--out", out}), 2);
  EXPECT_NE(err_.find("no buildings or lines"), std::string::npos) << err_;
  const std::string bad_map = write("bad.yaml", "lineloc_map: 3\n");
  EXPECT_EQ(run({"info", bad_map}), 2);
  EXPECT_NE(err_.find("bad.yaml:1: lineloc_map: unsupported version 3"), std::string::npos) << err_;
  const std::string png = (dir_ / "x.png").string();
  EXPECT_EQ(run({"render", bad_map, "--out", png}), 2);
  EXPECT_EQ(run({"render", write("ok.yaml", "lineloc_map: 1\n"), "--out", png, "--size", "10"}), 2);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(png));
}

TEST_F(MapCommandTest, InfoWarnsAboutDroppedPieces) {
  const std::string map = write("d.yaml", "lineloc_map: 1\nsegments: [[0, 0, 0, 0], [0, 0, 3, 4]]\n");
  ASSERT_EQ(run({"info", map}), 0);
  EXPECT_NE(err_.find("warning: " + map + ": dropped 1 zero-length segment"), std::string::npos) << err_;
  EXPECT_NE(out_.find("total length 5.0 m"), std::string::npos) << out_;
}

}  // namespace
}  // namespace lineloc::tools
