// OpenStreetMap buildings (XML or PBF, read with libosmium): closed `building=*` ways and multipolygon
// relations, assembled into rings by osmium's MultipolygonManager. Ids are "way/N" and "relation/N";
// height comes from `height` or `building:levels` (see building_height()).
#pragma once

#include <filesystem>

#include "core/common/result.hpp"
#include "core/map/map_import.hpp"

namespace lineloc {

// `format` must be kOsmXml or kOsmPbf; compression (.gz/.bz2) follows the file name. Buildings whose
// geometry cannot be assembled (unclosed ways, missing nodes, self-intersections) are counted in
// skipped_invalid. Unreadable or broken files (not OSM, truncated PBF) are an Error naming the file and
// libosmium's reason.
//
// Note: libosmium's Reader decodes on its own worker threads; they live only inside this call.
Result<GeoFeatures> read_osm_buildings(const std::filesystem::path& path, MapSourceFormat format);

}  // namespace lineloc
