#include "core/map/map_import.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace lineloc {
namespace {

TEST(MapImportTest, BuildingHeightFromTags) {
  EXPECT_DOUBLE_EQ(*building_height("12", nullptr), 12.0);
  EXPECT_DOUBLE_EQ(*building_height("12 m", nullptr), 12.0);
  EXPECT_DOUBLE_EQ(*building_height("12.5m", "9"), 12.5);
  EXPECT_NEAR(*building_height("30 ft", nullptr), 9.144, 1e-9);
  EXPECT_DOUBLE_EQ(*building_height(nullptr, "4"), 12.0);
  EXPECT_DOUBLE_EQ(*building_height("tall", "2"), 6.0);  // unparseable height falls back to levels
  EXPECT_FALSE(building_height("", ""));
  EXPECT_FALSE(building_height("12 storeys", nullptr));
  EXPECT_FALSE(building_height(nullptr, "3;4"));
  EXPECT_FALSE(building_height("-3", "0"));
}

TEST(MapImportTest, GeoBoxValidation) {
  EXPECT_TRUE(check_geo_box({-12.1, -77.1, -12.0, -77.0}));
  EXPECT_FALSE(check_geo_box({-12.0, -77.1, -12.1, -77.0}));
  EXPECT_FALSE(check_geo_box({-12.1, -77.0, -12.0, -77.1}));
  EXPECT_FALSE(check_geo_box({-95, 0, 0, 1}));
}

TEST(MapImportTest, ProjectRejectsBadOptions) {
  ImportOptions options;
  options.origin = GeoOrigin{100, 0};
  EXPECT_FALSE(project_features({}, options));
  options.origin.reset();
  options.bbox = GeoBox{1, 1, 0, 2};
  EXPECT_FALSE(project_features({}, options));
}

TEST(MapImportTest, ProjectDropsRingsThatCollapse) {
  GeoFeatures features;
  // Three distinct positions, but two are 0.1 mm apart: after projection the ring has 2 points.
  features.buildings.push_back({"way/1", {{{0, 0}, {0, 1e-9}, {1e-4, 0}}}, {}, std::nullopt});
  features.buildings.push_back({"way/2", {{{0, 0}, {0, 1e-4}, {1e-4, 0}}}, {}, 3.0});
  Result<ImportedMap> imported = project_features(features, {});
  ASSERT_TRUE(imported);
  EXPECT_EQ(imported->counts.buildings, 1);
  EXPECT_EQ(imported->counts.skipped_invalid, 1);
  ASSERT_EQ(imported->map.polygons.size(), 1u);
  EXPECT_EQ(imported->map.polygons[0].id, "way/2");
  EXPECT_EQ(*imported->map.polygons[0].height, 3.0);
}

class MapFormatTest : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& name, const std::string& bytes) {
    const auto path =
        std::filesystem::temp_directory_path() / ("lineloc_fmt_" + std::to_string(::getpid()) + name);
    std::ofstream(path, std::ios::binary) << bytes;
    paths_.push_back(path);
    return path;
  }
  void TearDown() override {
    for (const auto& p : paths_) std::filesystem::remove(p);
  }
  std::vector<std::filesystem::path> paths_;
};

TEST_F(MapFormatTest, ByExtensionThenByContent) {
  EXPECT_EQ(*detect_map_format("a.osm"), MapSourceFormat::kOsmXml);
  EXPECT_EQ(*detect_map_format("a.OSM.bz2"), MapSourceFormat::kOsmXml);
  EXPECT_EQ(*detect_map_format("a.xml.gz"), MapSourceFormat::kOsmXml);
  EXPECT_EQ(*detect_map_format("a.osm.pbf"), MapSourceFormat::kOsmPbf);
  EXPECT_EQ(*detect_map_format("a.geojson"), MapSourceFormat::kGeoJson);
  EXPECT_EQ(*detect_map_format("a.json"), MapSourceFormat::kGeoJson);
  EXPECT_EQ(*detect_map_format(write("x1", "\xEF\xBB\xBF  <?xml version='1.0'?><osm/>")),
            MapSourceFormat::kOsmXml);
  EXPECT_EQ(*detect_map_format(write("x2", "\n {\"type\": \"Point\"}")), MapSourceFormat::kGeoJson);
  EXPECT_EQ(*detect_map_format(write("x3", std::string("\x00\x00\x00\x0e\x0a\x09OSMHeader\x18", 16))),
            MapSourceFormat::kOsmPbf);
  Result<MapSourceFormat> unknown = detect_map_format(write("x4", "hello"));
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("cannot tell the format"), std::string::npos);
}

TEST_F(MapFormatTest, MissingFileAndDirectory) {
  Result<ImportedMap> missing = import_map("/nonexistent/dir/x.osm");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message, "/nonexistent/dir/x.osm: no such file");
  Result<ImportedMap> dir = import_map(std::filesystem::temp_directory_path());
  ASSERT_FALSE(dir);
  EXPECT_NE(dir.error().message.find("not a regular file"), std::string::npos);
}

}  // namespace
}  // namespace lineloc
