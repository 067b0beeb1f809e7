#include "core/map/osm_import.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "core/map/map_import.hpp"

namespace lineloc {
namespace {

class OsmImportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("lineloc_osm_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const auto path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::filesystem::path dir_;
};

// Around lat -12.05, lon -77.08: 0.0001 deg is ~11 m. Way 1: a 4-node square building with 3 levels.
// Relation 10: a multipolygon building (height "12 m") whose outer way 20 has a courtyard, inner way 21.
// Way 3: building tag but not closed (skipped as invalid). Way 4: a closed non-building (ignored).
const char* kSampleOsm = R"(<?xml version="1.0" encoding="UTF-8"?>
<osm version="0.6" generator="hand">
  <node id="1" lat="-12.0500" lon="-77.0800"/>
  <node id="2" lat="-12.0500" lon="-77.0799"/>
  <node id="3" lat="-12.0499" lon="-77.0799"/>
  <node id="4" lat="-12.0499" lon="-77.0800"/>
  <node id="11" lat="-12.0510" lon="-77.0810"/>
  <node id="12" lat="-12.0510" lon="-77.0806"/>
  <node id="13" lat="-12.0506" lon="-77.0806"/>
  <node id="14" lat="-12.0506" lon="-77.0810"/>
  <node id="15" lat="-12.0509" lon="-77.0809"/>
  <node id="16" lat="-12.0509" lon="-77.0807"/>
  <node id="17" lat="-12.0507" lon="-77.0807"/>
  <node id="18" lat="-12.0507" lon="-77.0809"/>
  <node id="31" lat="-12.0520" lon="-77.0820"/>
  <node id="32" lat="-12.0520" lon="-77.0819"/>
  <node id="33" lat="-12.0519" lon="-77.0819"/>
  <way id="1"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="4"/><nd ref="1"/>
    <tag k="building" v="yes"/><tag k="building:levels" v="3"/></way>
  <way id="3"><nd ref="31"/><nd ref="32"/><nd ref="33"/><tag k="building" v="yes"/></way>
  <way id="4"><nd ref="31"/><nd ref="32"/><nd ref="33"/><nd ref="31"/><tag k="landuse" v="grass"/></way>
  <way id="20"><nd ref="11"/><nd ref="12"/><nd ref="13"/><nd ref="14"/><nd ref="11"/></way>
  <way id="21"><nd ref="15"/><nd ref="16"/><nd ref="17"/><nd ref="18"/><nd ref="15"/></way>
  <relation id="10">
    <member type="way" ref="20" role="outer"/><member type="way" ref="21" role="inner"/>
    <tag k="type" v="multipolygon"/><tag k="building" v="university"/><tag k="height" v="12 m"/>
  </relation>
</osm>
)";

const MapPolygon* find(const LineMap& map, const std::string& id) {
  for (const MapPolygon& p : map.polygons)
    if (p.id == id) return &p;
  return nullptr;
}

TEST_F(OsmImportTest, BuildingsWaysAndMultipolygonWithCourtyard) {
  const auto path = write("sample.osm", kSampleOsm);
  ImportOptions options;
  options.origin = GeoOrigin{-12.0500, -77.0800};
  Result<ImportedMap> imported = import_map(path, options);
  ASSERT_TRUE(imported) << imported.error().message;
  EXPECT_EQ(imported->format, MapSourceFormat::kOsmXml);
  EXPECT_EQ(imported->counts.buildings, 2);
  EXPECT_EQ(imported->counts.rings, 3);
  EXPECT_EQ(imported->counts.skipped_invalid, 1);  // the unclosed way 3
  const LineMap& map = imported->map;
  ASSERT_EQ(map.polygons.size(), 3u);

  const MapPolygon* way = find(map, "way/1");
  ASSERT_NE(way, nullptr);
  ASSERT_EQ(way->points.size(), 4u);  // closing node dropped
  ASSERT_TRUE(way->height);
  EXPECT_DOUBLE_EQ(*way->height, 9.0);
  // Node 1 is the origin; the square is ~10.9 m east and ~11.1 m north.
  const Box2 box = way->bounds();
  // Not exactly 0: east of the origin the tangent plane lies ~2 um off the ground's parallel.
  EXPECT_NEAR(box.min.x(), 0.0, 1e-5);
  EXPECT_NEAR(box.min.y(), 0.0, 1e-5);
  EXPECT_NEAR(box.max.x(), 10.89, 0.02);
  EXPECT_NEAR(box.max.y(), 11.06, 0.02);

  const MapPolygon* outer = find(map, "relation/10");
  const MapPolygon* inner = find(map, "relation/10/inner/0");
  ASSERT_NE(outer, nullptr);
  ASSERT_NE(inner, nullptr);
  EXPECT_EQ(outer->points.size(), 4u);
  EXPECT_EQ(inner->points.size(), 4u);
  EXPECT_DOUBLE_EQ(*outer->height, 12.0);
  EXPECT_DOUBLE_EQ(*inner->height, 12.0);
  const Box2 map_box = map.extent();
  EXPECT_NEAR(map_box.min.x(), -108.88, 0.02);  // lon -77.0810
  EXPECT_NEAR(map_box.min.y(), -110.62, 0.02);  // lat -12.0510
}

TEST_F(OsmImportTest, DefaultOriginIsTheCentreOfTheBuildings) {
  Result<ImportedMap> imported = import_map(write("sample.osm", kSampleOsm));
  ASSERT_TRUE(imported) << imported.error().message;
  // Buildings span lat -12.0510 .. -12.0499, lon -77.0810 .. -77.0799.
  EXPECT_NEAR(imported->map.origin->lat, -12.05045, 1e-9);
  EXPECT_NEAR(imported->map.origin->lon, -77.08045, 1e-9);
  const Box2 box = imported->map.extent();
  EXPECT_NEAR(box.centre().norm(), 0.0, 0.01);
}

TEST_F(OsmImportTest, BboxKeepsBuildingsWhoseCentroidIsInside) {
  ImportOptions options;
  options.bbox = GeoBox{-12.0502, -77.0802, -12.0490, -77.0790};  // around way 1 only
  Result<ImportedMap> imported = import_map(write("sample.osm", kSampleOsm), options);
  ASSERT_TRUE(imported) << imported.error().message;
  EXPECT_EQ(imported->counts.buildings, 1);
  EXPECT_EQ(imported->counts.skipped_outside_bbox, 1);
  ASSERT_EQ(imported->map.polygons.size(), 1u);
  EXPECT_EQ(imported->map.polygons[0].id, "way/1");
}

TEST_F(OsmImportTest, NotOsmXmlIsAnErrorNamingTheFileAndReason) {
  const auto path = write("garbage.osm", "this is not xml at all\n");
  Result<ImportedMap> imported = import_map(path);
  ASSERT_FALSE(imported);
  const std::string& msg = imported.error().message;
  EXPECT_EQ(msg.rfind(path.string() + ": cannot read OSM XML: ", 0), 0u) << msg;
  EXPECT_GT(msg.size(), path.string().size() + 30) << "libosmium's reason missing: " << msg;
}

TEST_F(OsmImportTest, TruncatedXmlIsAnError) {
  const std::string text = kSampleOsm;
  Result<ImportedMap> imported = import_map(write("cut.osm", text.substr(0, text.size() / 2)));
  ASSERT_FALSE(imported);
  EXPECT_NE(imported.error().message.find("cut.osm: cannot read OSM XML"), std::string::npos)
      << imported.error().message;
}

TEST_F(OsmImportTest, UnsortedInputIsAnErrorWithAHint) {
  const std::string text = std::string(kSampleOsm);
  std::string unsorted = text;
  const std::size_t w1 = unsorted.find("  <way id=\"1\">"), w20 = unsorted.find("  <way id=\"20\">");
  const std::string way1 = unsorted.substr(w1, unsorted.find("</way>", w1) + 7 - w1);
  unsorted.erase(w1, way1.size());
  unsorted.insert(unsorted.find("  <relation"), way1);
  ASSERT_LT(w1, w20);
  Result<ImportedMap> imported = import_map(write("unsorted.osm", unsorted));
  ASSERT_FALSE(imported);
  EXPECT_NE(imported.error().message.find("out of order"), std::string::npos) << imported.error().message;
  EXPECT_NE(imported.error().message.find("osmium sort"), std::string::npos) << imported.error().message;
}

TEST_F(OsmImportTest, BrokenPbfIsAnError) {
  const auto path = write("junk.osm.pbf", std::string("\x00\x00\x00\x0d\x0a\x09OSMHeader garbage", 24));
  Result<ImportedMap> imported = import_map(path);
  ASSERT_FALSE(imported);
  EXPECT_EQ(imported.error().message.rfind(path.string() + ": cannot read OSM PBF: ", 0), 0u)
      << imported.error().message;
}

TEST_F(OsmImportTest, TruncatedRealPbfIsAnError) {
  const std::filesystem::path monaco = std::filesystem::path(LINELOC_SHARED_DATA) / "osm/monaco.osm.pbf";
  if (!std::filesystem::exists(monaco)) GTEST_SKIP() << "shared data absent: " << monaco;
  std::ifstream in(monaco, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto path = write("monaco_cut.osm.pbf", bytes.substr(0, bytes.size() / 3));
  Result<ImportedMap> imported = import_map(path);
  ASSERT_FALSE(imported);
  EXPECT_NE(imported.error().message.find("monaco_cut.osm.pbf: cannot read OSM PBF: "), std::string::npos)
      << imported.error().message;
}

TEST_F(OsmImportTest, RealCampusFile) {
  const std::filesystem::path campus =
      std::filesystem::path(LINELOC_SHARED_DATA) / "osm/unmsm_campus_lima.osm";
  if (!std::filesystem::exists(campus)) GTEST_SKIP() << "shared data absent: " << campus;
  Result<ImportedMap> imported = import_map(campus);
  ASSERT_TRUE(imported) << imported.error().message;
  int ways = 0;
  std::set<std::string> relations;
  for (const MapPolygon& p : imported->map.polygons) {
    if (p.id.rfind("way/", 0) == 0) ++ways;
    if (p.id.rfind("relation/", 0) == 0) relations.insert(p.id.substr(0, p.id.find('/', 9)));
  }
  // The data README: 520 building ways and 8 building relations; a few may fail assembly.
  EXPECT_GE(ways, 510);
  EXPECT_LE(ways, 520);
  EXPECT_GE(relations.size(), 7u);
  EXPECT_LE(relations.size(), 8u);
  EXPECT_EQ(imported->counts.buildings, ways + static_cast<int>(relations.size()));
  EXPECT_EQ(imported->counts.buildings + imported->counts.skipped_invalid, 528);
  // Bounds -12.06156,-77.09332 .. -12.05192,-77.07647: about 1.84 km x 1.07 km.
  const Box2 box = imported->map.extent();
  // Buildings crossing the export's bounds keep all their nodes, so the extent is a little larger.
  EXPECT_LT(box.size().x(), 2000);
  EXPECT_LT(box.size().y(), 1200);
  EXPECT_GT(box.size().x(), 1000);
}

}  // namespace
}  // namespace lineloc
