#include "core/map/geojson_import.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace lineloc {
namespace {

using nlohmann::json;

struct GeoJsonFailure {
  std::string message;
};

class GeoJsonReader {
 public:
  explicit GeoJsonReader(std::string source) : source_(std::move(source)) {}

  GeoFeatures read(const json& root) {
    const std::string type = type_of(root, "");
    if (type == "FeatureCollection") {
      const auto it = root.find("features");
      if (it == root.end() || !it->is_array())
        fail("features", "a FeatureCollection needs a 'features' array");
      for (std::size_t i = 0; i < it->size(); ++i)
        read_feature((*it)[i], "features[" + std::to_string(i) + "]");
    } else if (type == "Feature") {
      read_feature(root, "");
    } else {
      read_geometry(root, "", {}, {});
    }
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& reason) const {
    std::string msg = source_ + ": " + (where.empty() ? "" : where + ": ") + reason;
    if (!feature_id_.empty()) msg += " (feature id \"" + feature_id_ + "\")";
    throw GeoJsonFailure{msg};
  }

  static std::string join(const std::string& base, const std::string& key) {
    return base.empty() ? key : base + "." + key;
  }

  std::string type_of(const json& object, const std::string& where) const {
    if (!object.is_object()) fail(where, "expected a GeoJSON object, got " + std::string(object.type_name()));
    const auto it = object.find("type");
    if (it == object.end() || !it->is_string()) fail(join(where, "type"), "missing or not a string");
    return it->get<std::string>();
  }

  static std::string property_text(const json& properties, const char* key) {
    if (!properties.is_object()) return "";
    const auto it = properties.find(key);
    if (it == properties.end()) return "";
    if (it->is_string()) return it->get<std::string>();
    if (it->is_number()) return it->dump();
    return "";
  }

  void read_feature(const json& feature, const std::string& where) {
    if (type_of(feature, where) != "Feature") fail(join(where, "type"), "expected \"Feature\"");
    feature_id_.clear();
    if (const auto id = feature.find("id"); id != feature.end()) {
      if (id->is_string())
        feature_id_ = id->get<std::string>();
      else if (id->is_number())
        feature_id_ = id->dump();
      else if (!id->is_null())
        fail(join(where, "id"), "expected a string or a number");
    }
    const auto geometry = feature.find("geometry");
    if (geometry == feature.end() || geometry->is_null()) {
      ++out_.skipped_unsupported;
      return;
    }
    const json properties = feature.value("properties", json::object());
    const std::string height = property_text(properties, "height");
    const std::string levels = property_text(properties, "building:levels");
    read_geometry(*geometry, join(where, "geometry"), feature_id_,
                  building_height(height.c_str(), levels.c_str()));
  }

  void read_geometry(const json& geometry, const std::string& where, const std::string& id,
                     std::optional<double> height) {
    const std::string type = type_of(geometry, where);
    const bool known =
        type == "Polygon" || type == "MultiPolygon" || type == "LineString" || type == "MultiLineString";
    const bool skipped = type == "Point" || type == "MultiPoint" || type == "GeometryCollection";
    if (skipped) {
      ++out_.skipped_unsupported;
      return;
    }
    if (!known) fail(join(where, "type"), "unknown GeoJSON geometry type \"" + type + "\"");
    const std::string at = join(where, "coordinates");
    const auto c = geometry.find("coordinates");
    if (c == geometry.end() || !c->is_array()) fail(at, "missing or not an array");
    if (type == "Polygon") {
      GeoBuilding b{id, {}, {}, height};
      add_polygon(b, *c, at);
      out_.buildings.push_back(std::move(b));
    } else if (type == "MultiPolygon") {
      GeoBuilding b{id, {}, {}, height};
      for (std::size_t i = 0; i < c->size(); ++i) add_polygon(b, (*c)[i], at + "[" + std::to_string(i) + "]");
      if (b.outer_rings.empty()) fail(at, "a MultiPolygon needs at least one polygon");
      out_.buildings.push_back(std::move(b));
    } else if (type == "LineString") {
      out_.lines.push_back({id, line(*c, at)});
    } else {
      for (std::size_t i = 0; i < c->size(); ++i)
        out_.lines.push_back({id, line((*c)[i], at + "[" + std::to_string(i) + "]")});
    }
  }

  void add_polygon(GeoBuilding& b, const json& rings, const std::string& where) {
    if (!rings.is_array() || rings.empty()) fail(where, "expected an array of linear rings");
    for (std::size_t r = 0; r < rings.size(); ++r) {
      GeoRing ring = linear_ring(rings[r], where + "[" + std::to_string(r) + "]");
      (r == 0 ? b.outer_rings : b.inner_rings).push_back(std::move(ring));
    }
  }

  GeoRing linear_ring(const json& positions, const std::string& where) {
    std::vector<LatLon> ring = points(positions, where);
    if (ring.size() > 1 && ring.back().lat == ring.front().lat && ring.back().lon == ring.front().lon)
      ring.pop_back();
    if (ring.size() < 3)
      fail(where, std::to_string(ring.size()) + " distinct positions (a ring needs at least 3)");
    return ring;
  }

  std::vector<LatLon> line(const json& positions, const std::string& where) {
    std::vector<LatLon> pts = points(positions, where);
    if (pts.size() < 2) fail(where, "a line needs at least 2 distinct positions");
    return pts;
  }

  // Positions, with consecutive duplicates removed.
  std::vector<LatLon> points(const json& positions, const std::string& where) {
    if (!positions.is_array()) fail(where, "expected an array of [lon, lat] positions");
    std::vector<LatLon> out;
    out.reserve(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const LatLon p = position(positions[i], where + "[" + std::to_string(i) + "]");
      if (out.empty() || out.back().lat != p.lat || out.back().lon != p.lon) out.push_back(p);
    }
    return out;
  }

  LatLon position(const json& pos, const std::string& where) const {
    if (!pos.is_array() || pos.size() < 2 || !pos[0].is_number() || !pos[1].is_number())
      fail(where, "expected [lon, lat]");
    const LatLon p{pos[1].get<double>(), pos[0].get<double>()};
    if (Status st = check_lat_lon(p); !st) fail(where, st.error().message);
    return p;
  }

  std::string source_;
  std::string feature_id_;
  GeoFeatures out_;
};

// "line:column" of a 1-based byte index (nlohmann's parse_error::byte, the last character it read).
std::string line_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 0;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 0;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column + 1);
}

}  // namespace

Result<GeoFeatures> parse_geojson(const std::string& text, const std::string& source_name) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann's message restates the position; keep just its reason after "...: ".
    std::string reason = e.what();
    if (const std::size_t p = reason.find(": "); p != std::string::npos) reason = reason.substr(p + 2);
    return Error{source_name + ":" + line_column(text, e.byte) + ": malformed JSON: " + reason};
  }
  try {
    return GeoJsonReader(source_name).read(root);
  } catch (const GeoJsonFailure& f) {
    return Error{f.message};
  } catch (const json::exception& e) {  // should not happen: shapes are checked before access
    return Error{source_name + ": " + e.what()};
  }
}

Result<GeoFeatures> read_geojson(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return Error{path.string() + ": no such file"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open"};
  std::ostringstream text;
  text << in.rdbuf();
  return parse_geojson(text.str(), path.string());
}

}  // namespace lineloc
