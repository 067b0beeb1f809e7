#include "core/map/map_yaml.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

namespace lineloc {
namespace {

// A fresh directory per test, removed afterwards.
class MapYamlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("lineloc_map_yaml_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

// The message of parsing `text` as "bad.yaml"; fails the test if it parsed.
std::string map_yaml_error(const std::string& text) {
  Result<LineMap> map = parse_map_yaml(text, "bad.yaml");
  EXPECT_FALSE(map.ok()) << "parsed:\n" << text;
  return map.ok() ? std::string() : map.error().message;
}

LineMap sample_map() {
  LineMap map;
  map.origin = GeoOrigin{-12.0570123456, -77.0850987654};
  map.segments.push_back({{1.2345678, -2.5}, {3.0004, 4.0}});
  map.polygons.push_back({{{0, 0}, {10.0001, 0}, {10, 5.5555}, {0, 5}}, 12.0, "way/123"});
  map.polygons.push_back({{{-3, -3}, {-1, -3}, {-2, -1}}, std::nullopt, "relation/9/inner/0"});
  map.polygons.push_back({{{20, 20}, {21, 20}, {21, 21}}, 0.0, "odd \"id\" with \\ and : {x}"});
  return map;
}

void expect_near(const LineMap& a, const LineMap& b, double tol) {
  ASSERT_EQ(a.origin.has_value(), b.origin.has_value());
  if (a.origin) {
    EXPECT_NEAR(a.origin->lat, b.origin->lat, 1e-8);
    EXPECT_NEAR(a.origin->lon, b.origin->lon, 1e-8);
  }
  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    EXPECT_LE((a.segments[i].a - b.segments[i].a).norm(), tol);
    EXPECT_LE((a.segments[i].b - b.segments[i].b).norm(), tol);
  }
  ASSERT_EQ(a.polygons.size(), b.polygons.size());
  for (std::size_t i = 0; i < a.polygons.size(); ++i) {
    ASSERT_EQ(a.polygons[i].points.size(), b.polygons[i].points.size()) << i;
    for (std::size_t j = 0; j < a.polygons[i].points.size(); ++j)
      EXPECT_LE((a.polygons[i].points[j] - b.polygons[i].points[j]).norm(), tol);
    EXPECT_EQ(a.polygons[i].id, b.polygons[i].id);
    ASSERT_EQ(a.polygons[i].height.has_value(), b.polygons[i].height.has_value());
    if (a.polygons[i].height) {
      EXPECT_NEAR(*a.polygons[i].height, *b.polygons[i].height, tol);
    }
  }
}

TEST_F(MapYamlTest, SaveThenLoadRoundTripsWithinAMillimetre) {
  const LineMap map = sample_map();
  const auto path = dir_ / "m.yaml";
  ASSERT_TRUE(save_map(path, map));
  MapLoadReport report;
  Result<LineMap> loaded = load_map(path, &report);
  ASSERT_TRUE(loaded) << loaded.error().message;
  EXPECT_FALSE(report.anything_dropped());
  expect_near(map, *loaded, 1e-3);
  // No temporary files left beside it.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), std::filesystem::directory_iterator()),
            1);
}

TEST_F(MapYamlTest, RandomMapsRoundTrip) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-5000, 5000);
  LineMap map;
  for (int i = 0; i < 200; ++i) map.segments.push_back({{coord(rng), coord(rng)}, {coord(rng), coord(rng)}});
  for (int i = 0; i < 100; ++i) {
    MapPolygon p;
    for (int j = 0; j < 3 + i % 7; ++j) p.points.emplace_back(coord(rng), coord(rng));
    if (i % 2) p.height = std::abs(coord(rng)) / 100;
    p.id = "way/" + std::to_string(i);
    map.polygons.push_back(p);
  }
  Result<std::string> text = format_map_yaml(map);
  ASSERT_TRUE(text);
  Result<LineMap> loaded = parse_map_yaml(*text, "random.yaml");
  ASSERT_TRUE(loaded) << loaded.error().message;
  expect_near(map, *loaded, 1e-3);
}

TEST_F(MapYamlTest, ReadsTheDesignDocumentExample) {
  Result<LineMap> map = parse_map_yaml(
      "lineloc_map: 1\n"
      "origin: {lat: -12.0570, lon: -77.0850}   # optional\n"
      "segments: [[0, 0, 5, 0], [5, 0, 5, 5]]\n"
      "polygons:\n"
      "  - {points: [[0, 0], [4, 0], [4, 3]], height: 12.0, id: \"way/123\"}\n"
      "  - points: [[10, 10], [11, 10], [11, 11]]\n",
      "doc.yaml");
  ASSERT_TRUE(map) << map.error().message;
  EXPECT_DOUBLE_EQ(map->origin->lat, -12.057);
  EXPECT_EQ(map->segments.size(), 2u);
  ASSERT_EQ(map->polygons.size(), 2u);
  EXPECT_EQ(*map->polygons[0].height, 12.0);
  EXPECT_EQ(map->polygons[0].id, "way/123");
  EXPECT_FALSE(map->polygons[1].height);
  EXPECT_EQ(map->walls().size(), 8u);
}

TEST_F(MapYamlTest, OnlyTheVersionIsRequired) {
  Result<LineMap> map = parse_map_yaml("lineloc_map: 1\n", "min.yaml");
  ASSERT_TRUE(map);
  EXPECT_FALSE(map->origin);
  EXPECT_TRUE(map->segments.empty());
  EXPECT_TRUE(map->polygons.empty());
}

TEST_F(MapYamlTest, DropsAndCountsDegenerateSegmentsAndRepeatedPoints) {
  MapLoadReport report;
  Result<LineMap> map = parse_map_yaml(
      "lineloc_map: 1\n"
      "segments: [[1, 1, 1, 1], [0, 0, 1, 0], [2, 2, 2, 2]]\n"
      "polygons:\n"
      "  - {points: [[0, 0], [0, 0], [4, 0], [4, 3], [0, 0]]}\n",
      "d.yaml", &report);
  ASSERT_TRUE(map) << map.error().message;
  EXPECT_EQ(map->segments.size(), 1u);
  ASSERT_EQ(map->polygons.size(), 1u);
  EXPECT_EQ(map->polygons[0].points.size(), 3u);
  EXPECT_EQ(report.dropped_degenerate_segments, 2);
  EXPECT_EQ(report.dropped_repeated_points, 2);
  EXPECT_EQ(describe_drops(report), "dropped 2 zero-length segments and 2 repeated polygon points");
}

TEST_F(MapYamlTest, MalformedYamlNamesFileAndLine) {
  const std::string msg = map_yaml_error("lineloc_map: 1\nsegments: [[0, 0, 1, 1]\npolygons: []\n");
  EXPECT_EQ(msg.rfind("bad.yaml:", 0), 0u) << msg;
  EXPECT_NE(msg.find("malformed YAML"), std::string::npos) << msg;
}

TEST_F(MapYamlTest, MissingOrUnknownVersion) {
  std::string msg = map_yaml_error("segments: []\n");
  EXPECT_NE(msg.find("bad.yaml:1:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing 'lineloc_map: 1'"), std::string::npos) << msg;
  msg = map_yaml_error("# comment\nlineloc_map: 2\n");
  EXPECT_NE(msg.find("bad.yaml:2: lineloc_map: unsupported version 2"), std::string::npos) << msg;
  msg = map_yaml_error("lineloc_map: one\n");
  EXPECT_NE(msg.find("bad.yaml:1: lineloc_map: version must be an integer"), std::string::npos) << msg;
  msg = map_yaml_error("- 1\n- 2\n");
  EXPECT_NE(msg.find("expected a mapping"), std::string::npos) << msg;
}

TEST_F(MapYamlTest, UnknownKeysAreErrors) {
  std::string msg = map_yaml_error("lineloc_map: 1\nsegmnts: []\n");
  EXPECT_NE(msg.find("bad.yaml:2: unknown top-level key 'segmnts'"), std::string::npos) << msg;
  msg = map_yaml_error("lineloc_map: 1\npolygons:\n  - {points: [[0,0],[1,0],[1,1]], hieght: 3}\n");
  EXPECT_NE(msg.find("bad.yaml:3: polygons[0]: unknown key 'hieght'"), std::string::npos) << msg;
  msg = map_yaml_error("lineloc_map: 1\norigin: {lat: 1, lon: 2, alt: 3}\n");
  EXPECT_NE(msg.find("origin: unknown key 'alt'"), std::string::npos) << msg;
}

TEST_F(MapYamlTest, NonFiniteAndNonNumericCoordinates) {
  std::string msg = map_yaml_error("lineloc_map: 1\nsegments:\n  - [0, 0, 1, 1]\n  - [0, .nan, 1, 1]\n");
  EXPECT_NE(msg.find("bad.yaml:4: segments[1]: '.nan' is not a finite number"), std::string::npos) << msg;
  msg = map_yaml_error("lineloc_map: 1\nsegments: [[0, 0, .inf, 1]]\n");
  EXPECT_NE(msg.find("bad.yaml:2: segments[0]: '.inf' is not a finite number"), std::string::npos) << msg;
  msg = map_yaml_error(
      "lineloc_map: 1\npolygons:\n  - points:\n      - [0, 0]\n      - [abc, 0]\n      - [1, 1]\n");
  EXPECT_NE(msg.find("bad.yaml:5: polygons[0].points[1]: 'abc' is not a number"), std::string::npos) << msg;
  msg = map_yaml_error("lineloc_map: 1\norigin: {lat: north, lon: 2}\n");
  EXPECT_NE(msg.find("origin.lat: 'north' is not a number"), std::string::npos) << msg;
}

TEST_F(MapYamlTest, WrongArityAndShape) {
  std::string msg = map_yaml_error("lineloc_map: 1\nsegments: [[0, 0, 1]]\n");
  EXPECT_NE(msg.find("bad.yaml:2: segments[0]: expected [x1, y1, x2, y2], got 3 values"), std::string::npos)
      << msg;
  msg = map_yaml_error("lineloc_map: 1\npolygons:\n  - {points: [[0, 0], [1, 0, 2], [1, 1]]}\n");
  EXPECT_NE(msg.find("bad.yaml:3: polygons[0].points[1]: expected [x, y], got 3 values"), std::string::npos)
      << msg;
  msg = map_yaml_error("lineloc_map: 1\npolygons: {points: []}\n");
  EXPECT_NE(msg.find("bad.yaml:2: polygons: expected a sequence"), std::string::npos) << msg;
  msg = map_yaml_error("lineloc_map: 1\npolygons:\n  - {height: 3}\n");
  EXPECT_NE(msg.find("bad.yaml:3: polygons[0]: missing 'points'"), std::string::npos) << msg;
}

TEST_F(MapYamlTest, ShortRingAndNegativeHeight) {
  std::string msg = map_yaml_error(
      "lineloc_map: 1\npolygons:\n  - {points: [[0, 0], [1, 0]]}\n  - {points: [[0, 0], [1, 0], [1, 1]]}\n");
  EXPECT_NE(msg.find("bad.yaml:3: polygons[0].points: 2 distinct points (a ring needs at least 3)"),
            std::string::npos)
      << msg;
  msg = map_yaml_error("lineloc_map: 1\npolygons:\n  - {points: [[0, 0], [1, 0], [0, 0]]}\n");
  EXPECT_NE(msg.find("polygons[0].points: 2 distinct points"), std::string::npos) << msg;
  msg = map_yaml_error("lineloc_map: 1\npolygons:\n  - {points: [[0, 0], [1, 0], [1, 1]], height: -4}\n");
  EXPECT_NE(msg.find("bad.yaml:3: polygons[0].height: negative height -4"), std::string::npos) << msg;
  msg = map_yaml_error("lineloc_map: 1\norigin: {lat: 95, lon: 0}\n");
  EXPECT_NE(msg.find("origin.lat: outside [-90, 90]"), std::string::npos) << msg;
}

TEST_F(MapYamlTest, LoadNamesTheFile) {
  const auto path = dir_ / "broken.yaml";
  std::ofstream(path) << "lineloc_map: 1\nsegments: [[0, 0, x, 1]]\n";
  Result<LineMap> map = load_map(path);
  ASSERT_FALSE(map);
  EXPECT_EQ(map.error().message.rfind(path.string() + ":2: segments[0]: 'x' is not a number", 0), 0u)
      << map.error().message;
  Result<LineMap> missing = load_map(dir_ / "nope.yaml");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("nope.yaml: cannot open"), std::string::npos);
  Result<LineMap> directory = load_map(dir_);
  ASSERT_FALSE(directory);
  EXPECT_NE(directory.error().message.find("is a directory"), std::string::npos);
}

TEST_F(MapYamlTest, SaveRefusesUnloadableMapsAndKeepsTheOldFile) {
  const auto path = dir_ / "keep.yaml";
  std::ofstream(path) << "old";
  LineMap bad;
  bad.polygons.push_back({{{0, 0}, {1, 1}}, std::nullopt, ""});
  Status st = save_map(path, bad);
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message.find("polygons[0] has 2 points"), std::string::npos) << st.error().message;
  LineMap nan;
  nan.segments.push_back({{0, std::nan("")}, {1, 1}});
  EXPECT_FALSE(save_map(path, nan));
  std::ifstream in(path);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, "old");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), std::filesystem::directory_iterator()),
            1);
}

TEST_F(MapYamlTest, SaveIntoMissingDirectoryFails) {
  Status st = save_map(dir_ / "no" / "such" / "m.yaml", sample_map());
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message.find("m.yaml"), std::string::npos);
}

}  // namespace
}  // namespace lineloc
