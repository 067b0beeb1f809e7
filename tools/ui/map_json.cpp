#include "tools/ui/map_json.hpp"

#include <yaml-cpp/yaml.h>

#include <regex>

#include "core/map/map_yaml.hpp"

namespace lineloc::tools::ui {

OrderedJson map_to_json(const LineMap& map) {
  OrderedJson j;
  j["lineloc_map"] = 1;
  if (map.origin) j["origin"] = {{"lat", map.origin->lat}, {"lon", map.origin->lon}};
  OrderedJson segments = OrderedJson::array();
  for (const Segment& s : map.segments) segments.push_back({s.a.x(), s.a.y(), s.b.x(), s.b.y()});
  j["segments"] = std::move(segments);
  OrderedJson polygons = OrderedJson::array();
  for (const MapPolygon& poly : map.polygons) {
    OrderedJson points = OrderedJson::array();
    for (const Vec2& p : poly.points) points.push_back({p.x(), p.y()});
    OrderedJson entry;
    entry["points"] = std::move(points);
    if (poly.height) entry["height"] = *poly.height;
    if (!poly.id.empty()) entry["id"] = poly.id;
    polygons.push_back(std::move(entry));
  }
  j["polygons"] = std::move(polygons);
  return j;
}

ErrorPlace find_error_place(const std::string& message) {
  static const std::regex kLine(R"(^[^:\s]*:(\d{1,9}): )");
  static const std::regex kElement(R"(\b(polygons|segments)\[(\d{1,9})\])");
  ErrorPlace place;
  std::smatch m;
  if (std::regex_search(message, m, kLine)) place.line = std::stoi(m[1].str());
  if (std::regex_search(message, m, kElement)) place.element = m[1].str() + "[" + m[2].str() + "]";
  return place;
}

OrderedJson error_json(const std::string& message, const ErrorPlace& place) {
  OrderedJson j;
  j["error"] = message;
  if (place.element) j["element"] = *place.element;
  if (place.line) j["line"] = *place.line;
  return j;
}

namespace {

// A body whose first non-blank character opens a JSON value is JSON; otherwise YAML.
bool looks_like_json(const std::string& body) {
  const auto first = body.find_first_not_of(" \t\r\n");
  return first != std::string::npos && (body[first] == '{' || body[first] == '[');
}

}  // namespace

std::variant<MapBody, BodyError> parse_map_body(const std::string& body) {
  if (body.find_first_not_of(" \t\r\n") == std::string::npos)
    return BodyError{400, "empty body: expected a map v1 (JSON or YAML)", {}};
  if (looks_like_json(body)) {
    try {
      const nlohmann::json parsed = nlohmann::json::parse(body);
      (void)parsed;
    } catch (const nlohmann::json::parse_error& e) {
      return BodyError{400, std::string("malformed JSON: ") + e.what(), {}};
    }
  } else {
    try {
      const YAML::Node parsed = YAML::Load(body);
      (void)parsed;
    } catch (const YAML::ParserException& e) {
      return BodyError{400, "malformed YAML: line " + std::to_string(e.mark.line + 1) + ": " + e.msg, {}};
    } catch (const YAML::Exception& e) {
      return BodyError{400, std::string("malformed YAML: ") + e.what(), {}};
    }
  }
  MapLoadReport report;
  Result<LineMap> map = parse_map_yaml(body, "body", &report);
  if (!map) return BodyError{422, map.error().message, find_error_place(map.error().message)};
  return MapBody{std::move(*map), describe_drops(report)};
}

}  // namespace lineloc::tools::ui
