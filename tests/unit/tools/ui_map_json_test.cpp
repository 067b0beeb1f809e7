#include "tools/ui/map_json.hpp"

#include <gtest/gtest.h>

namespace lineloc::tools::ui {
namespace {

LineMap ui_sample_map() {
  LineMap map;
  map.origin = GeoOrigin{-12.05, -77.08};
  map.segments.push_back(Segment{{0, 0}, {3, 4}});
  MapPolygon poly;
  poly.points = {{0, 0}, {10, 0}, {10, 5}};
  poly.height = 12;
  poly.id = "way/1";
  map.polygons.push_back(poly);
  MapPolygon bare;
  bare.points = {{20, 20}, {25, 20}, {25, 25}, {20, 25}};
  map.polygons.push_back(bare);
  return map;
}

TEST(UiMapJson, TheContractsShapeWithOptionalFieldsOnlyWhenSet) {
  const OrderedJson j = map_to_json(ui_sample_map());
  EXPECT_EQ(j["lineloc_map"], 1);
  EXPECT_EQ(j["origin"]["lat"], -12.05);
  EXPECT_EQ(j["segments"][0], OrderedJson({0.0, 0.0, 3.0, 4.0}));
  EXPECT_EQ(j["polygons"][0]["points"][2], OrderedJson({10.0, 5.0}));
  EXPECT_EQ(j["polygons"][0]["height"], 12.0);
  EXPECT_EQ(j["polygons"][0]["id"], "way/1");
  EXPECT_FALSE(j["polygons"][1].contains("height"));
  EXPECT_FALSE(j["polygons"][1].contains("id"));
  EXPECT_FALSE(map_to_json(LineMap{}).contains("origin"));
}

TEST(UiMapJson, ItsJsonIsMapV1ForTheCoreParser) {
  const LineMap map = ui_sample_map();
  auto parsed = parse_map_body(map_to_json(map).dump());
  ASSERT_TRUE(std::holds_alternative<MapBody>(parsed)) << std::get<BodyError>(parsed).message;
  const LineMap& back = std::get<MapBody>(parsed).map;
  ASSERT_EQ(back.polygons.size(), 2u);
  ASSERT_EQ(back.segments.size(), 1u);
  EXPECT_EQ(back.polygons[0].points[1], map.polygons[0].points[1]);
  EXPECT_EQ(back.polygons[0].id, "way/1");
  EXPECT_EQ(*back.polygons[0].height, 12.0);
  EXPECT_FALSE(back.polygons[1].height.has_value());
  EXPECT_EQ(back.origin->lon, -77.08);
}

TEST(UiMapJson, YamlBodiesAreAcceptedToo) {
  auto parsed = parse_map_body("lineloc_map: 1\nsegments:\n  - [0, 0, 0, 0]\n  - [0, 0, 1, 0]\n");
  ASSERT_TRUE(std::holds_alternative<MapBody>(parsed));
  EXPECT_EQ(std::get<MapBody>(parsed).map.segments.size(), 1u);
  EXPECT_EQ(std::get<MapBody>(parsed).warning, "dropped 1 zero-length segment");
}

TEST(UiMapJson, MalformedBodiesAre400) {
  for (const char* body : {"", "  \n", "{\"lineloc_map\":1,", "[1,2", "a: [1, 2\nb: }"}) {
    auto parsed = parse_map_body(body);
    ASSERT_TRUE(std::holds_alternative<BodyError>(parsed)) << body;
    EXPECT_EQ(std::get<BodyError>(parsed).status, 400) << body;
  }
  EXPECT_NE(std::get<BodyError>(parse_map_body("{\"a\":")).message.find("malformed JSON"), std::string::npos);
}

TEST(UiMapJson, MapsThatDoNotValidateAre422NamingTheElementAndLine) {
  const std::string body =
      "lineloc_map: 1\npolygons:\n  - {points: [[0, 0], [1, 0], [1, 1]]}\n  - {points: [[0, 0], [1, 1]]}\n";
  auto parsed = parse_map_body(body);
  ASSERT_TRUE(std::holds_alternative<BodyError>(parsed));
  const BodyError& e = std::get<BodyError>(parsed);
  EXPECT_EQ(e.status, 422);
  EXPECT_EQ(e.place.element, "polygons[1]");
  EXPECT_EQ(e.place.line, 4);
  EXPECT_EQ(e.message.rfind("body:4: ", 0), 0u) << e.message;

  auto wrong_version = parse_map_body("{\"lineloc_map\":2}");
  ASSERT_TRUE(std::holds_alternative<BodyError>(wrong_version));
  EXPECT_EQ(std::get<BodyError>(wrong_version).status, 422);
  EXPECT_FALSE(std::get<BodyError>(wrong_version).place.element.has_value());

  auto bad_segment = parse_map_body("{\"lineloc_map\":1,\"segments\":[[0,0,1,1],[0,0,1]]}");
  ASSERT_TRUE(std::holds_alternative<BodyError>(bad_segment));
  EXPECT_EQ(std::get<BodyError>(bad_segment).place.element, "segments[1]");
}

TEST(UiMapJson, ErrorPlacesAreFoundInCoreMessages) {
  const ErrorPlace p =
      find_error_place("campus.yaml:12: polygons[3].points[7]: expected [x, y], got 3 values");
  EXPECT_EQ(p.element, "polygons[3]");
  EXPECT_EQ(p.line, 12);
  const ErrorPlace none = find_error_place("cannot save map: origin is not a valid latitude/longitude");
  EXPECT_FALSE(none.element.has_value());
  EXPECT_FALSE(none.line.has_value());
  const OrderedJson j = error_json("x", p);
  EXPECT_EQ(j.dump(), R"({"error":"x","element":"polygons[3]","line":12})");
}

}  // namespace
}  // namespace lineloc::tools::ui
