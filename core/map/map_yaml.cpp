#include "core/map/map_yaml.hpp"

#include "core/common/atomic_write.hpp"

#include <yaml-cpp/yaml.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

namespace lineloc {
namespace {

// Thrown inside the parser only; load/parse turn it into an Error at the API boundary.
struct MapYamlFailure {
  std::string message;
};

// Where in the document a value sits: "segments", "polygons[3].points[7]". Kept as a base and an index
// and spelled out only for an error, because building a string per coordinate dominated large loads.
// A Place never outlives the full expression that made it, so a view of a temporary is fine.
struct Place {
  template <typename Text>
  Place(const Text& b) : base(b) {}  // NOLINT: implicit on purpose, from strings and literals
  Place(std::string_view b, std::size_t i) : base(b), index(static_cast<std::ptrdiff_t>(i)) {}
  std::string str() const {
    return index < 0 ? std::string(base) : std::string(base) + "[" + std::to_string(index) + "]";
  }
  std::string_view base;
  std::ptrdiff_t index = -1;
};

class MapParser {
 public:
  MapParser(std::string source, MapLoadReport& report) : source_(std::move(source)), report_(report) {}

  LineMap parse(const YAML::Node& root) {
    if (!root.IsMap()) fail(root, "", "expected a mapping with 'lineloc_map: 1' at the top level");
    check_version(root);
    LineMap map;
    for (const auto& entry : root) {
      const std::string key = entry.first.Scalar();
      if (key == "lineloc_map") continue;
      if (key == "origin") {
        if (!entry.second.IsNull()) map.origin = parse_origin(entry.second);
      } else if (key == "segments") {
        parse_segments(entry.second, map.segments);
      } else if (key == "polygons") {
        parse_polygons(entry.second, map.polygons);
      } else {
        fail(entry.first, "",
             "unknown top-level key '" + key + "' (expected lineloc_map, origin, segments, polygons)");
      }
    }
    return map;
  }

 private:
  [[noreturn]] void fail(const YAML::Node& at, const Place& place, const std::string& reason) const {
    const std::string where = place.str();
    const YAML::Mark mark = at.Mark();
    std::string msg = source_;
    if (!mark.is_null()) msg += ":" + std::to_string(mark.line + 1);
    msg += ": ";
    if (!where.empty()) msg += where + ": ";
    throw MapYamlFailure{msg + reason};
  }

  void check_version(const YAML::Node& root) const {
    const YAML::Node version = root["lineloc_map"];
    if (!version) fail(root, "", "missing 'lineloc_map: 1' (not a lineloc map file?)");
    int v = 0;
    try {
      v = version.as<int>();
    } catch (const YAML::Exception&) {
      fail(version, "lineloc_map", "version must be an integer, got '" + describe(version) + "'");
    }
    if (v != 1)
      fail(version, "lineloc_map", "unsupported version " + std::to_string(v) + " (this build reads 1)");
  }

  static std::string describe(const YAML::Node& node) {
    if (node.IsScalar()) return node.Scalar();
    if (node.IsSequence()) return "a sequence";
    if (node.IsMap()) return "a mapping";
    return "nothing";
  }

  double number(const YAML::Node& node, const Place& where) const {
    if (!node.IsScalar()) fail(node, where, "expected a number, got " + describe(node));
    double v = 0;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, where, "'" + node.Scalar() + "' is not a number");
    }
    if (!std::isfinite(v)) fail(node, where, "'" + node.Scalar() + "' is not a finite number");
    return v;
  }

  void check_sequence(const YAML::Node& node, const Place& where, std::size_t arity,
                      const char* shape) const {
    if (!node.IsSequence() || (arity > 0 && node.size() != arity)) {
      std::string got = node.IsSequence() ? std::to_string(node.size()) + " values" : describe(node);
      fail(node, where, std::string("expected ") + shape + ", got " + got);
    }
  }

  GeoOrigin parse_origin(const YAML::Node& node) const {
    if (!node.IsMap()) fail(node, "origin", "expected {lat: ..., lon: ...}, got " + describe(node));
    for (const auto& entry : node)
      if (entry.first.Scalar() != "lat" && entry.first.Scalar() != "lon")
        fail(entry.first, "origin", "unknown key '" + entry.first.Scalar() + "' (expected lat, lon)");
    if (!node["lat"] || !node["lon"]) fail(node, "origin", "needs both lat and lon");
    GeoOrigin origin{number(node["lat"], "origin.lat"), number(node["lon"], "origin.lon")};
    if (origin.lat < -90 || origin.lat > 90) fail(node["lat"], "origin.lat", "outside [-90, 90]");
    if (origin.lon < -180 || origin.lon > 180) fail(node["lon"], "origin.lon", "outside [-180, 180]");
    return origin;
  }

  void parse_segments(const YAML::Node& node, std::vector<Segment>& out) {
    static const std::string kSegments = "segments";
    if (node.IsNull()) return;
    check_sequence(node, "segments", 0, "a sequence of [x1, y1, x2, y2]");
    for (std::size_t i = 0; i < node.size(); ++i) {
      const Place where{kSegments, i};
      const YAML::Node s = node[i];
      check_sequence(s, where, 4, "[x1, y1, x2, y2]");
      const Segment seg{{number(s[0], where), number(s[1], where)},
                        {number(s[2], where), number(s[3], where)}};
      if (seg.length() < kMapDegenerateLength) {
        ++report_.dropped_degenerate_segments;
        continue;
      }
      out.push_back(seg);
    }
  }

  void parse_polygons(const YAML::Node& node, std::vector<MapPolygon>& out) {
    if (node.IsNull()) return;
    check_sequence(node, "polygons", 0, "a sequence of {points: [[x, y], ...], height, id}");
    for (std::size_t i = 0; i < node.size(); ++i) out.push_back(parse_polygon(node[i], i));
  }

  MapPolygon parse_polygon(const YAML::Node& node, std::size_t index) {
    const std::string where = "polygons[" + std::to_string(index) + "]";
    if (!node.IsMap())
      fail(node, where, "expected {points: [[x, y], ...], height, id}, got " + describe(node));
    MapPolygon polygon;
    bool has_points = false;
    for (const auto& entry : node) {
      const std::string key = entry.first.Scalar();
      if (key == "points") {
        polygon.points = parse_ring(entry.second, where + ".points");
        has_points = true;
      } else if (key == "height") {
        if (entry.second.IsNull()) continue;
        const double h = number(entry.second, where + ".height");
        if (h < 0) fail(entry.second, where + ".height", "negative height " + entry.second.Scalar());
        polygon.height = h;
      } else if (key == "id") {
        if (!entry.second.IsNull() && !entry.second.IsScalar())
          fail(entry.second, where + ".id", "expected a string, got " + describe(entry.second));
        polygon.id = entry.second.IsNull() ? "" : entry.second.Scalar();
      } else {
        fail(entry.first, where, "unknown key '" + key + "' (expected points, height, id)");
      }
    }
    if (!has_points) fail(node, where, "missing 'points'");
    return polygon;
  }

  std::vector<Vec2> parse_ring(const YAML::Node& node, const std::string& where) {
    check_sequence(node, where, 0, "a sequence of [x, y]");
    std::vector<Vec2> ring;
    ring.reserve(node.size());
    for (std::size_t j = 0; j < node.size(); ++j) {
      const Place here{where, j};
      check_sequence(node[j], here, 2, "[x, y]");
      const Vec2 p(number(node[j][0], here), number(node[j][1], here));
      if (!ring.empty() && (p - ring.back()).norm() < kMapDegenerateLength) {
        ++report_.dropped_repeated_points;
        continue;
      }
      ring.push_back(p);
    }
    // Rings close implicitly; an explicit closing point is a repeat of the first one.
    while (ring.size() > 1 && (ring.back() - ring.front()).norm() < kMapDegenerateLength) {
      ring.pop_back();
      ++report_.dropped_repeated_points;
    }
    if (ring.size() < 3)
      fail(node, where, std::to_string(ring.size()) + " distinct points (a ring needs at least 3)");
    return ring;
  }

  std::string source_;
  MapLoadReport& report_;
};

std::string plural(int n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// Millimetres, without trailing zeros: "12.5", "-3.125", "0".
std::string format_mm(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  std::string s = buf;
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string format_degrees(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9f", v);
  return buf;
}

// A YAML double-quoted scalar (JSON escaping is a subset of YAML's).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

Status check_savable(const LineMap& map) {
  const auto finite = [](const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); };
  if (map.origin && (!std::isfinite(map.origin->lat) || std::abs(map.origin->lat) > 90 ||
                     !std::isfinite(map.origin->lon) || std::abs(map.origin->lon) > 180))
    return Error{"origin is not a valid latitude/longitude"};
  for (std::size_t i = 0; i < map.segments.size(); ++i)
    if (!finite(map.segments[i].a) || !finite(map.segments[i].b))
      return Error{"segments[" + std::to_string(i) + "] has a non-finite coordinate"};
  for (std::size_t i = 0; i < map.polygons.size(); ++i) {
    const MapPolygon& poly = map.polygons[i];
    const std::string where = "polygons[" + std::to_string(i) + "]";
    if (poly.points.size() < 3)
      return Error{where + " has " + std::to_string(poly.points.size()) +
                   " points (a ring needs at least 3)"};
    for (const Vec2& p : poly.points)
      if (!finite(p)) return Error{where + " has a non-finite coordinate"};
    if (poly.height && (!std::isfinite(*poly.height) || *poly.height < 0))
      return Error{where + " has an invalid height"};
  }
  return ok_status();
}

}  // namespace

std::string describe_drops(const MapLoadReport& report) {
  std::string out;
  if (report.dropped_degenerate_segments > 0)
    out = "dropped " +
          plural(report.dropped_degenerate_segments, "zero-length segment", "zero-length segments");
  if (report.dropped_repeated_points > 0) {
    out += out.empty() ? "dropped " : " and ";
    out += plural(report.dropped_repeated_points, "repeated polygon point", "repeated polygon points");
  }
  return out;
}

Result<LineMap> parse_map_yaml(const std::string& text, const std::string& source_name,
                               MapLoadReport* report) {
  MapLoadReport local;
  try {
    const YAML::Node root = YAML::Load(text);
    LineMap map = MapParser(source_name, local).parse(root);
    if (report) *report = local;
    return map;
  } catch (const MapYamlFailure& f) {
    return Error{f.message};
  } catch (const YAML::ParserException& e) {
    return Error{source_name + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg};
  } catch (const YAML::Exception& e) {  // should not happen: the parser checks shapes before converting
    return Error{source_name + ": " + e.what()};
  }
}

Result<LineMap> load_map(const std::filesystem::path& path, MapLoadReport* report) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return Error{path.string() + ": is a directory, not a map file"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open map file"};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error{path.string() + ": read error"};
  return parse_map_yaml(text.str(), path.string(), report);
}

}  // namespace lineloc

namespace lineloc {

Result<std::string> format_map_yaml(const LineMap& map) {
  if (Status st = check_savable(map); !st) return Error{"cannot save map: " + st.error().message};
  std::string out = "lineloc_map: 1\n";
  if (map.origin)
    out += "origin: {lat: " + format_degrees(map.origin->lat) + ", lon: " + format_degrees(map.origin->lon) +
           "}\n";
  if (!map.segments.empty()) {
    out += "segments:\n";
    for (const Segment& s : map.segments)
      out += "  - [" + format_mm(s.a.x()) + ", " + format_mm(s.a.y()) + ", " + format_mm(s.b.x()) + ", " +
             format_mm(s.b.y()) + "]\n";
  }
  if (!map.polygons.empty()) {
    out += "polygons:\n";
    for (const MapPolygon& poly : map.polygons) {
      out += "  - {points: [";
      for (std::size_t j = 0; j < poly.points.size(); ++j) {
        if (j > 0) out += ", ";
        out += "[" + format_mm(poly.points[j].x()) + ", " + format_mm(poly.points[j].y()) + "]";
      }
      out += "]";
      if (poly.height) out += ", height: " + format_mm(*poly.height);
      if (!poly.id.empty()) out += ", id: " + quoted(poly.id);
      out += "}\n";
    }
  }
  return out;
}

Status save_map(const std::filesystem::path& path, const LineMap& map) {
  Result<std::string> text = format_map_yaml(map);
  if (!text) return Error{path.string() + ": " + text.error().message};
  return write_file_atomically(path, *text);
}

}  // namespace lineloc
