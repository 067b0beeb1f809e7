// GeoJSON (RFC 7946, WGS84 lon/lat) buildings and lines: a FeatureCollection, a single Feature or a bare
// geometry. Polygon -> one building (first ring outer, the others inner), MultiPolygon -> one building with
// several outer rings, LineString / MultiLineString -> lines (free segments). Other geometry types and
// features without geometry are skipped and counted. Height comes from the properties `height` or
// `building:levels` (see building_height()); the id from the feature's `id`.
#pragma once

#include <filesystem>
#include <string>

#include "core/common/result.hpp"
#include "core/map/map_import.hpp"

namespace lineloc {

// Errors name the source, the place and the reason, e.g.
// "city.geojson: features[3].geometry.coordinates[0][2]: expected [lon, lat] (feature id \"way/7\")".
Result<GeoFeatures> parse_geojson(const std::string& text, const std::string& source_name);
Result<GeoFeatures> read_geojson(const std::filesystem::path& path);

}  // namespace lineloc
