// Importing building maps from geographic data (DESIGN.md §5): OSM XML, OSM PBF and GeoJSON.
//
// Each reader (osm_import, geojson_import) produces GeoFeatures in WGS84; project_features() then applies
// the bbox filter, picks the origin and projects everything into the local ENU plane. import_map() picks
// the reader from the file name, or from the first bytes when the extension says nothing.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.hpp"
#include "core/map/enu_projection.hpp"
#include "core/map/line_map.hpp"

namespace lineloc {

// A geographic box, degrees. Does not wrap around the antimeridian (west must be < east).
struct GeoBox {
  double south = 0;
  double west = 0;
  double north = 0;
  double east = 0;
  bool contains(const LatLon& p) const {
    return p.lat >= south && p.lat <= north && p.lon >= west && p.lon <= east;
  }
};
// Ok for finite, in-range corners with south < north and west < east.
Status check_geo_box(const GeoBox& box);

using GeoRing = std::vector<LatLon>;  // open ring: the closing point is not repeated

struct GeoBuilding {
  std::string id;  // "way/12", "relation/34", a GeoJSON feature id, or empty
  std::vector<GeoRing> outer_rings;
  std::vector<GeoRing> inner_rings;  // courtyards: their walls are walls too
  std::optional<double> height;      // metres
};

struct GeoLine {
  std::string id;
  std::vector<LatLon> points;
};

struct GeoFeatures {
  std::vector<GeoBuilding> buildings;
  std::vector<GeoLine> lines;
  int skipped_unsupported = 0;  // objects of a kind the importer does not use (e.g. GeoJSON Point)
  int skipped_invalid = 0;      // buildings whose geometry could not be built (unclosed, missing nodes)
};

struct ImportOptions {
  std::optional<GeoOrigin> origin;  // default: the centre of the kept features' lat/lon bbox
  std::optional<GeoBox> bbox;       // keep a feature when its centroid is inside
};

enum class MapSourceFormat { kOsmXml, kOsmPbf, kGeoJson };
const char* to_string(MapSourceFormat format);

struct ImportCounts {
  int buildings = 0;             // buildings (OSM ways/relations, GeoJSON polygon features) kept
  int rings = 0;                 // polygons in the map: outer and inner rings
  int segments = 0;              // free segments (from GeoJSON lines)
  int skipped_outside_bbox = 0;  // features whose centroid fell outside the bbox
  int skipped_unsupported = 0;
  int skipped_invalid = 0;
};

struct ImportedMap {
  LineMap map;  // origin always set
  ImportCounts counts;
  MapSourceFormat format = MapSourceFormat::kOsmXml;
};

// Filters, picks the origin and projects. Fails when options hold an invalid origin or bbox.
Result<ImportedMap> project_features(const GeoFeatures& features, const ImportOptions& options);

// .osm/.xml (optionally .gz/.bz2) -> OSM XML, .pbf -> PBF, .geojson/.json -> GeoJSON; otherwise by the
// first bytes ('<' XML, '{' JSON, a PBF BlobHeader). Errors name the file.
Result<MapSourceFormat> detect_map_format(const std::filesystem::path& path);
Result<ImportedMap> import_map(const std::filesystem::path& path, const ImportOptions& options = {});

// Building height from OSM-style tag values (either may be null/empty): `height` ("12", "12.5 m", "12m")
// wins, else `building:levels` * 3 m, else none. Unparseable or non-positive values count as absent.
std::optional<double> building_height(const char* height, const char* levels);

}  // namespace lineloc
