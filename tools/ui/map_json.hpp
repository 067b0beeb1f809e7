// Map v1 as JSON for the browser (issue 6 contract, GET /api/map) and the checks on a map a browser sends
// (PUT /api/map). JSON is valid YAML for yaml-cpp, so the core's parse_map_yaml reads either; the extra work
// here only tells a body that is not JSON/YAML at all (400) from a map that does not validate (422).
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <variant>

#include "core/map/line_map.hpp"

namespace lineloc::tools::ui {

using OrderedJson = nlohmann::ordered_json;

// {"lineloc_map":1,"origin":{"lat","lon"}?,"segments":[[x1,y1,x2,y2],...],
//  "polygons":[{"points":[[x,y],...],"height"?,"id"?},...]}
OrderedJson map_to_json(const LineMap& map);

// The place a core error message names, for the editor to highlight: "body:12: polygons[3].points[1]: ..."
// -> element "polygons[3]", line 12.
struct ErrorPlace {
  std::optional<std::string> element;  // "polygons[i]" or "segments[i]"
  std::optional<int> line;
};
ErrorPlace find_error_place(const std::string& message);

// {"error": message, "element"?, "line"?}
OrderedJson error_json(const std::string& message, const ErrorPlace& place = {});

struct MapBody {
  LineMap map;
  std::string warning;  // describe_drops(): what the core dropped as degenerate; empty when nothing
};
struct BodyError {
  int status = 400;  // 400: not JSON/YAML at all; 422: a map that does not validate
  std::string message;
  ErrorPlace place;
};

// Validates a PUT body with the core's parse_map_yaml; error messages start with "body:LINE:".
std::variant<MapBody, BodyError> parse_map_body(const std::string& body);

}  // namespace lineloc::tools::ui
