#include "core/map/map_import.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "core/map/geojson_import.hpp"
#include "core/map/osm_import.hpp"

namespace lineloc {
namespace {

// Points this close after projection are one point (OSM never places distinct nodes 1 mm apart).
constexpr double kSamePoint = 1e-3;  // metres

// Area-weighted centroid of the outer rings in degrees (planar is plenty for a bbox test); the vertex
// mean when the rings have no area.
LatLon centroid(const std::vector<GeoRing>& rings) {
  double a = 0, cx = 0, cy = 0, mx = 0, my = 0;
  std::size_t n = 0;
  for (const GeoRing& r : rings) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const LatLon& p = r[i];
      const LatLon& q = r[(i + 1) % r.size()];
      const double cross = p.lon * q.lat - q.lon * p.lat;
      a += cross;
      cx += (p.lon + q.lon) * cross;
      cy += (p.lat + q.lat) * cross;
      mx += p.lon;
      my += p.lat;
      ++n;
    }
  }
  if (std::abs(a) > 1e-18) return {cy / (3 * a), cx / (3 * a)};
  return n ? LatLon{my / static_cast<double>(n), mx / static_cast<double>(n)} : LatLon{};
}

struct LatLonBox {
  double south = 90, west = 180, north = -90, east = -180;
  void extend(const LatLon& p) {
    south = std::min(south, p.lat);
    north = std::max(north, p.lat);
    west = std::min(west, p.lon);
    east = std::max(east, p.lon);
  }
  bool empty() const { return south > north; }
};

std::vector<Vec2> project_ring(const EnuProjection& enu, const GeoRing& ring) {
  std::vector<Vec2> out;
  out.reserve(ring.size());
  for (const LatLon& p : ring) {
    const Vec2 q = enu.to_local(p);
    if (out.empty() || (q - out.back()).norm() >= kSamePoint) out.push_back(q);
  }
  while (out.size() > 1 && (out.back() - out.front()).norm() < kSamePoint) out.pop_back();
  return out;
}

// Adds a building's rings as polygons; false when no outer ring survived projection.
bool add_building(const EnuProjection& enu, const GeoBuilding& b, LineMap& map) {
  const std::size_t before = map.polygons.size();
  const auto add = [&](const GeoRing& ring, const std::string& id) {
    std::vector<Vec2> pts = project_ring(enu, ring);
    if (pts.size() >= 3) map.polygons.push_back({std::move(pts), b.height, id});
  };
  for (std::size_t k = 0; k < b.outer_rings.size(); ++k)
    add(b.outer_rings[k], k == 0 || b.id.empty() ? b.id : b.id + "/outer/" + std::to_string(k));
  if (map.polygons.size() == before) return false;
  for (std::size_t k = 0; k < b.inner_rings.size(); ++k)
    add(b.inner_rings[k], b.id.empty() ? b.id : b.id + "/inner/" + std::to_string(k));
  return true;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool ends_with(const std::string& s, const char* suffix) {
  const std::size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

// strtod that must consume the number; returns NaN on failure. Leaves `end` after the number.
double leading_number(const char* text, const char** end) {
  char* stop = nullptr;
  const double v = std::strtod(text, &stop);
  *end = stop;
  return stop == text ? std::nan("") : v;
}

}  // namespace

Status check_geo_box(const GeoBox& box) {
  if (Status st = check_lat_lon({box.south, box.west}); !st)
    return Error{"bbox south-west corner: " + st.error().message};
  if (Status st = check_lat_lon({box.north, box.east}); !st)
    return Error{"bbox north-east corner: " + st.error().message};
  if (!(box.south < box.north)) return Error{"bbox south must be less than north"};
  if (!(box.west < box.east))
    return Error{"bbox west must be less than east (boxes across the antimeridian are not supported)"};
  return ok_status();
}

const char* to_string(MapSourceFormat format) {
  switch (format) {
    case MapSourceFormat::kOsmXml:
      return "OSM XML";
    case MapSourceFormat::kOsmPbf:
      return "OSM PBF";
    case MapSourceFormat::kGeoJson:
      return "GeoJSON";
  }
  return "?";
}

std::optional<double> building_height(const char* height, const char* levels) {
  if (height && *height) {
    const char* end = nullptr;
    double v = leading_number(height, &end);
    while (*end == ' ') ++end;
    const std::string unit = end;
    if (unit == "ft" || unit == "'")
      v *= 0.3048;
    else if (!unit.empty() && unit != "m")
      v = std::nan("");
    if (std::isfinite(v) && v > 0) return v;
  }
  if (levels && *levels) {
    const char* end = nullptr;
    const double v = leading_number(levels, &end);
    while (*end == ' ') ++end;
    // 3 m a storey: the usual rule of thumb (OSM wiki, 3D building renderers).
    if (*end == '\0' && std::isfinite(v) && v > 0) return 3.0 * v;
  }
  return std::nullopt;
}

Result<ImportedMap> project_features(const GeoFeatures& features, const ImportOptions& options) {
  if (options.origin)
    if (Status st = check_lat_lon({options.origin->lat, options.origin->lon}); !st)
      return Error{"origin: " + st.error().message};
  if (options.bbox)
    if (Status st = check_geo_box(*options.bbox); !st) return Error{st.error().message};

  ImportedMap out;
  ImportCounts& counts = out.counts;
  counts.skipped_unsupported = features.skipped_unsupported;
  counts.skipped_invalid = features.skipped_invalid;
  const auto inside = [&](const LatLon& c) { return !options.bbox || options.bbox->contains(c); };

  std::vector<const GeoBuilding*> buildings;
  std::vector<const GeoLine*> lines;
  LatLonBox data_box;
  for (const GeoBuilding& b : features.buildings) {
    if (!inside(centroid(b.outer_rings))) {
      ++counts.skipped_outside_bbox;
      continue;
    }
    buildings.push_back(&b);
    for (const GeoRing& r : b.outer_rings)
      for (const LatLon& p : r) data_box.extend(p);
  }
  for (const GeoLine& l : features.lines) {
    if (!inside(centroid({l.points}))) {
      ++counts.skipped_outside_bbox;
      continue;
    }
    lines.push_back(&l);
    for (const LatLon& p : l.points) data_box.extend(p);
  }

  GeoOrigin origin;
  if (options.origin)
    origin = *options.origin;
  else if (!data_box.empty())
    origin = {0.5 * (data_box.south + data_box.north), 0.5 * (data_box.west + data_box.east)};
  else if (options.bbox)
    origin = {0.5 * (options.bbox->south + options.bbox->north),
              0.5 * (options.bbox->west + options.bbox->east)};
  out.map.origin = origin;
  const EnuProjection enu(origin);

  for (const GeoBuilding* b : buildings) {
    if (add_building(enu, *b, out.map))
      ++counts.buildings;
    else
      ++counts.skipped_invalid;
  }
  counts.rings = static_cast<int>(out.map.polygons.size());
  for (const GeoLine* l : lines) {
    const std::vector<Vec2> pts = project_ring(enu, l->points);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) out.map.segments.push_back({pts[i], pts[i + 1]});
  }
  counts.segments = static_cast<int>(out.map.segments.size());
  return out;
}

Result<MapSourceFormat> detect_map_format(const std::filesystem::path& path) {
  std::string name = lower(path.filename().string());
  if (ends_with(name, ".gz"))
    name.resize(name.size() - 3);
  else if (ends_with(name, ".bz2"))
    name.resize(name.size() - 4);
  if (ends_with(name, ".osm") || ends_with(name, ".xml")) return MapSourceFormat::kOsmXml;
  if (ends_with(name, ".pbf")) return MapSourceFormat::kOsmPbf;
  if (ends_with(name, ".geojson") || ends_with(name, ".json")) return MapSourceFormat::kGeoJson;

  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open"};
  char head[64] = {};
  in.read(head, sizeof head);
  const std::string bytes(head, static_cast<std::size_t>(in.gcount()));
  // A PBF file starts with a 4-byte BlobHeader length, then the header's type string "OSMHeader".
  if (bytes.size() > 4 && bytes.find("OSMHeader") != std::string::npos && bytes.find("OSMHeader") < 16)
    return MapSourceFormat::kOsmPbf;
  std::size_t i = bytes.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // UTF-8 byte order mark
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  if (i < bytes.size() && bytes[i] == '<') return MapSourceFormat::kOsmXml;
  if (i < bytes.size() && bytes[i] == '{') return MapSourceFormat::kGeoJson;
  return Error{
      path.string() +
      ": cannot tell the format (expected .osm/.xml OSM XML, .pbf OSM PBF or .geojson/.json GeoJSON)"};
}

Result<ImportedMap> import_map(const std::filesystem::path& path, const ImportOptions& options) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Error{path.string() + ": no such file"};
  if (!std::filesystem::is_regular_file(path, ec)) return Error{path.string() + ": not a regular file"};
  Result<MapSourceFormat> format = detect_map_format(path);
  if (!format) return format.error();
  Result<GeoFeatures> features =
      *format == MapSourceFormat::kGeoJson ? read_geojson(path) : read_osm_buildings(path, *format);
  if (!features) return features.error();
  Result<ImportedMap> imported = project_features(*features, options);
  if (!imported) return Error{path.string() + ": " + imported.error().message};
  imported->format = *format;
  return imported;
}

}  // namespace lineloc
