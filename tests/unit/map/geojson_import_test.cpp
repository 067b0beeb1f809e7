#include "core/map/geojson_import.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/map/map_import.hpp"

namespace lineloc {
namespace {

std::string geojson_error(const std::string& text) {
  Result<GeoFeatures> features = parse_geojson(text, "bad.geojson");
  EXPECT_FALSE(features.ok()) << text;
  return features.ok() ? std::string() : features.error().message;
}

const char* kCollection = R"({
  "type": "FeatureCollection",
  "features": [
    {"type": "Feature", "id": "way/7", "properties": {"height": "15 m"},
     "geometry": {"type": "Polygon", "coordinates": [
       [[-77.08, -12.05], [-77.0799, -12.05], [-77.0799, -12.0499], [-77.08, -12.0499], [-77.08, -12.05]],
       [[-77.07995, -12.04998], [-77.07992, -12.04998], [-77.07992, -12.04994], [-77.07995, -12.04998]]]}},
    {"type": "Feature", "id": 42, "properties": {"building:levels": 2},
     "geometry": {"type": "MultiPolygon", "coordinates": [
       [[[-77.081, -12.051], [-77.0809, -12.051], [-77.0809, -12.0509], [-77.081, -12.051]]],
       [[[-77.082, -12.052], [-77.0819, -12.052], [-77.0819, -12.0519], [-77.082, -12.052]]]]}},
    {"type": "Feature", "properties": null,
     "geometry": {"type": "LineString", "coordinates": [[-77.08, -12.05, 150.0], [-77.0801, -12.05], [-77.0801, -12.0501]]}},
    {"type": "Feature", "properties": {},
     "geometry": {"type": "MultiLineString", "coordinates": [[[-77.08, -12.05], [-77.0802, -12.05]]]}},
    {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [-77.08, -12.05]}},
    {"type": "Feature", "properties": {}, "geometry": null}
  ]
})";

TEST(GeoJsonImportTest, FeatureCollectionWithEveryGeometryKind) {
  Result<GeoFeatures> features = parse_geojson(kCollection, "c.geojson");
  ASSERT_TRUE(features) << features.error().message;
  ASSERT_EQ(features->buildings.size(), 2u);
  const GeoBuilding& first = features->buildings[0];
  EXPECT_EQ(first.id, "way/7");
  EXPECT_EQ(first.outer_rings.size(), 1u);
  EXPECT_EQ(first.outer_rings[0].size(), 4u);  // closing position dropped
  EXPECT_EQ(first.inner_rings.size(), 1u);
  EXPECT_DOUBLE_EQ(*first.height, 15.0);
  EXPECT_DOUBLE_EQ(first.outer_rings[0][1].lon, -77.0799);
  EXPECT_DOUBLE_EQ(first.outer_rings[0][1].lat, -12.05);
  const GeoBuilding& second = features->buildings[1];
  EXPECT_EQ(second.id, "42");
  EXPECT_EQ(second.outer_rings.size(), 2u);
  EXPECT_DOUBLE_EQ(*second.height, 6.0);
  ASSERT_EQ(features->lines.size(), 2u);
  EXPECT_EQ(features->lines[0].points.size(), 3u);
  EXPECT_EQ(features->skipped_unsupported, 2);  // the Point and the null geometry
}

TEST(GeoJsonImportTest, ProjectedMapHasRingsAndSegmentsWithIds) {
  Result<GeoFeatures> features = parse_geojson(kCollection, "c.geojson");
  ASSERT_TRUE(features);
  Result<ImportedMap> imported = project_features(*features, {});
  ASSERT_TRUE(imported) << imported.error().message;
  EXPECT_EQ(imported->counts.buildings, 2);
  EXPECT_EQ(imported->counts.rings, 4);
  EXPECT_EQ(imported->counts.segments, 3);
  EXPECT_EQ(imported->counts.skipped_unsupported, 2);
  std::vector<std::string> ids;
  for (const MapPolygon& p : imported->map.polygons) ids.push_back(p.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"way/7", "way/7/inner/0", "42", "42/outer/1"}));
}

TEST(GeoJsonImportTest, BareGeometryAndSingleFeature) {
  Result<GeoFeatures> bare =
      parse_geojson(R"({"type": "LineString", "coordinates": [[0, 0], [0.001, 0]]})", "bare.json");
  ASSERT_TRUE(bare) << bare.error().message;
  EXPECT_EQ(bare->lines.size(), 1u);
  Result<GeoFeatures> one = parse_geojson(
      R"({"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [[[0,0],[0.001,0],[0,0.001],[0,0]]]}})",
      "one.json");
  ASSERT_TRUE(one) << one.error().message;
  EXPECT_EQ(one->buildings.size(), 1u);
  EXPECT_FALSE(one->buildings[0].height);
}

TEST(GeoJsonImportTest, ErrorsNameTheFeatureAndPlace) {
  std::string msg = geojson_error(R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [0, 0]}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [0, 0]}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [0, 0]}},
    {"type": "Feature", "id": "way/9", "geometry": {"type": "Polygon", "coordinates": [[[0,0],[1,0],[1],[0,0]]]}}]})");
  EXPECT_EQ(
      msg, "bad.geojson: features[3].geometry.coordinates[0][2]: expected [lon, lat] (feature id \"way/9\")");
  msg = geojson_error(R"({"type": "Polygon", "coordinates": [[[0,0],[1,0],[0,0]]]})");
  EXPECT_EQ(msg, "bad.geojson: coordinates[0]: 2 distinct positions (a ring needs at least 3)");
  msg = geojson_error(R"({"type": "LineString", "coordinates": [[0, 0], [200, 0]]})");
  EXPECT_NE(msg.find("coordinates[1]: longitude 200"), std::string::npos) << msg;
  msg = geojson_error(R"({"type": "LineString", "coordinates": [[0, 0], ["a", 0]]})");
  EXPECT_NE(msg.find("coordinates[1]: expected [lon, lat]"), std::string::npos) << msg;
  msg = geojson_error(R"({"type": "FeatureCollection"})");
  EXPECT_NE(msg.find("features: a FeatureCollection needs a 'features' array"), std::string::npos) << msg;
  msg = geojson_error(
      R"({"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": {"type": "Blob"}}]})");
  EXPECT_NE(msg.find("features[0].geometry.type: unknown GeoJSON geometry type \"Blob\""), std::string::npos)
      << msg;
  msg = geojson_error(R"({"type": "FeatureCollection", "features": [{"geometry": null}]})");
  EXPECT_NE(msg.find("features[0].type: missing"), std::string::npos) << msg;
  msg = geojson_error("[1, 2]");
  EXPECT_NE(msg.find("expected a GeoJSON object"), std::string::npos) << msg;
}

TEST(GeoJsonImportTest, MalformedJsonNamesLineAndColumn) {
  const std::string msg = geojson_error("{\n  \"type\": \"Feature\",\n  \"geometry\": nul\n}");
  EXPECT_EQ(msg.rfind("bad.geojson:3:", 0), 0u) << msg;
  EXPECT_NE(msg.find("malformed JSON"), std::string::npos) << msg;
}

TEST(GeoJsonImportTest, ReadFromFileNamesThePath) {
  const auto path =
      std::filesystem::temp_directory_path() / ("lineloc_geojson_" + std::to_string(::getpid()) + ".geojson");
  std::ofstream(path) << R"({"type": "Polygon", "coordinates": [[[0,0],[1,0]]]})";
  Result<ImportedMap> imported = import_map(path);
  std::filesystem::remove(path);
  ASSERT_FALSE(imported);
  EXPECT_EQ(imported.error().message.rfind(path.string() + ": coordinates[0]: ", 0), 0u)
      << imported.error().message;
}

}  // namespace
}  // namespace lineloc
