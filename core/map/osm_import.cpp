#include "core/map/osm_import.hpp"

// GCC 12 reports a false -Wstringop-overread inside libosmium's builders once they are inlined at -O2.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-overread"
#include <osmium/area/assembler.hpp>
#include <osmium/area/multipolygon_manager.hpp>
#include <osmium/handler.hpp>
#include <osmium/handler/node_locations_for_ways.hpp>
#include <osmium/index/map/flex_mem.hpp>
#include <osmium/io/any_input.hpp>
#include <osmium/osm/area.hpp>
#include <osmium/relations/relations_manager.hpp>
#include <osmium/tags/tags_filter.hpp>
#include <osmium/visitor.hpp>
#pragma GCC diagnostic pop

#include <cstring>
#include <exception>
#include <string>

namespace lineloc {
namespace {

using LocationIndex = osmium::index::map::FlexMem<osmium::unsigned_object_id_type, osmium::Location>;
using LocationHandler = osmium::handler::NodeLocationsForWays<LocationIndex>;

bool is_building(const osmium::TagList& tags) {
  const char* v = tags["building"];
  return v != nullptr && std::strcmp(v, "no") != 0;
}

osmium::TagsFilter building_filter() {
  osmium::TagsFilter filter{false};
  filter.add_rule(false, osmium::TagMatcher{"building", "no"});
  filter.add_rule(true, osmium::TagMatcher{"building"});
  return filter;
}

// Counts the objects that should become buildings, so the ones the assembler could not build (or never
// saw complete) show up as skipped instead of vanishing.
class CandidateCounter : public osmium::handler::Handler {
 public:
  void way(const osmium::Way& way) {
    if (is_building(way.tags()) && !way.tags().has_tag("area", "no")) ++candidates;
  }
  void relation(const osmium::Relation& relation) {
    const char* type = relation.tags()["type"];
    if (type && (!std::strcmp(type, "multipolygon") || !std::strcmp(type, "boundary")) &&
        is_building(relation.tags()))
      ++candidates;
  }
  int candidates = 0;
};

GeoRing to_ring(const osmium::NodeRefList& nodes) {
  GeoRing ring;
  ring.reserve(nodes.size());
  for (const osmium::NodeRef& node : nodes) {
    const LatLon p{node.location().lat(), node.location().lon()};
    if (!ring.empty() && ring.back().lat == p.lat && ring.back().lon == p.lon) continue;
    ring.push_back(p);
  }
  if (ring.size() > 1 && ring.back().lat == ring.front().lat && ring.back().lon == ring.front().lon)
    ring.pop_back();
  return ring;
}

class AreaCollector : public osmium::handler::Handler {
 public:
  explicit AreaCollector(std::vector<GeoBuilding>& out) : out_(out) {}

  void area(const osmium::Area& area) {
    GeoBuilding b;
    b.id = std::string(area.from_way() ? "way/" : "relation/") + std::to_string(area.orig_id());
    for (const osmium::OuterRing& outer : area.outer_rings()) {
      b.outer_rings.push_back(to_ring(outer));
      for (const osmium::InnerRing& inner : area.inner_rings(outer)) b.inner_rings.push_back(to_ring(inner));
    }
    if (b.outer_rings.empty()) return;  // "empty area": assembly failed; counted via CandidateCounter
    b.height = building_height(area.tags()["height"], area.tags()["building:levels"]);
    out_.push_back(std::move(b));
  }

 private:
  std::vector<GeoBuilding>& out_;
};

osmium::io::File osm_file(const std::filesystem::path& path, MapSourceFormat format) {
  std::string description = format == MapSourceFormat::kOsmPbf ? "pbf" : "xml";
  const std::string ext = path.extension().string();
  if (ext == ".gz" || ext == ".bz2") description += ext;
  // An absolute name keeps osmium from reading "-" as stdin or "http://..." as a URL to download.
  return osmium::io::File(std::filesystem::absolute(path).string(), description);
}

}  // namespace

Result<GeoFeatures> read_osm_buildings(const std::filesystem::path& path, MapSourceFormat format) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return Error{path.string() + ": no such file"};
  try {
    const osmium::io::File file = osm_file(path, format);
    osmium::area::Assembler::config_type config;
    osmium::area::MultipolygonManager<osmium::area::Assembler> manager{config, building_filter()};
    osmium::relations::read_relations(file, manager);  // pass 1: which ways the relations need

    LocationIndex index;
    LocationHandler locations{index};
    locations.ignore_errors();  // ways with nodes outside the extract fail in the assembler, counted below
    GeoFeatures features;
    AreaCollector collector{features.buildings};
    CandidateCounter counter;
    osmium::io::Reader reader{file, osmium::io::read_meta::no};
    osmium::apply(reader, locations, counter, manager.handler([&collector](osmium::memory::Buffer&& buffer) {
      osmium::apply(buffer, collector);
    }));
    reader.close();
    features.skipped_invalid = counter.candidates - static_cast<int>(features.buildings.size());
    return features;
  } catch (const std::exception& e) {
    std::string reason = e.what();
    // The location index and relation manager need the usual OSM order (nodes, ways, relations by id).
    if (reason.find("out of order") != std::string::npos)
      reason += " (objects must be sorted by type and id, as OSM exports are; `osmium sort` fixes a file)";
    return Error{path.string() + ": cannot read OSM " + (format == MapSourceFormat::kOsmPbf ? "PBF" : "XML") +
                 ": " + reason};
  }
}

}  // namespace lineloc
