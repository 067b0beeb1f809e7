// `lineloc map import | info | render`: building maps in and out of the map v1 format (DESIGN.md §5).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/map/map_import.hpp"
#include "core/map/map_yaml.hpp"
#include "tools/commands.hpp"
#include "tools/exit_codes.hpp"
#include "tools/render/map_render.hpp"
#include "tools/text_format.hpp"

namespace lineloc::tools {
namespace {

// "a,b,c" -> numbers; nullopt unless exactly `count` finite numbers.
std::optional<std::vector<double>> parse_numbers(const std::string& text, std::size_t count) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    while (end && *end == ' ') ++end;
    if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
    out.push_back(v);
  }
  if (out.size() != count || (!text.empty() && text.back() == ',')) return std::nullopt;
  return out;
}

std::string describe_extent(const Box2& box) {
  if (box.empty()) return "empty";
  return "x " + fixed(box.min.x(), 1) + " .. " + fixed(box.max.x(), 1) + " m, y " + fixed(box.min.y(), 1) +
         " .. " + fixed(box.max.y(), 1) + " m (" + fixed(box.size().x(), 1) + " x " +
         fixed(box.size().y(), 1) + " m)";
}

std::string describe_origin(const std::optional<GeoOrigin>& origin) {
  if (!origin) return "none";
  return "lat " + fixed(origin->lat, 7) + ", lon " + fixed(origin->lon, 7);
}

// Loads a map, warning (not failing) about the degenerate pieces the loader dropped.
Result<LineMap> load_map_warn(const std::string& path) {
  MapLoadReport report;
  Result<LineMap> map = load_map(path, &report);
  if (map && report.anything_dropped())
    std::cerr << "lineloc: warning: " << path << ": " << describe_drops(report) << "\n";
  return map;
}

struct ImportArgs {
  std::string input, out, origin, bbox;
};

int run_import(const ImportArgs& args) {
  ImportOptions options;
  if (!args.origin.empty()) {
    const auto v = parse_numbers(args.origin, 2);
    if (!v) return fail("lineloc", kBadInput, "--origin '" + args.origin + "': expected LAT,LON in degrees");
    if (Status st = check_lat_lon({(*v)[0], (*v)[1]}); !st)
      return fail("lineloc", kBadInput, "--origin: " + st.error().message);
    options.origin = GeoOrigin{(*v)[0], (*v)[1]};
  }
  if (!args.bbox.empty()) {
    const auto v = parse_numbers(args.bbox, 4);
    if (!v) return fail("lineloc", kBadInput, "--bbox '" + args.bbox + "': expected S,W,N,E in degrees");
    const GeoBox box{(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
    if (Status st = check_geo_box(box); !st)
      return fail("lineloc", kBadInput, "--bbox: " + st.error().message);
    options.bbox = box;
  }
  Result<ImportedMap> imported = import_map(args.input, options);
  if (!imported) return fail("lineloc", kBadInput, imported.error().message);
  const ImportCounts& c = imported->counts;
  if (imported->map.polygons.empty() && imported->map.segments.empty())
    return fail("lineloc", kBadInput,
                args.input + ": no buildings or lines to import (" + std::to_string(c.skipped_outside_bbox) +
                    " outside the bbox, " + std::to_string(c.skipped_invalid) + " invalid)");
  if (Status st = save_map(args.out, imported->map); !st)
    return fail("lineloc", kRuntimeFailure, st.error().message);

  std::cout << "imported " << to_string(imported->format) << " " << args.input << "\n"
            << "  buildings: " << c.buildings << " (" << c.rings << " rings), free segments: " << c.segments
            << "\n"
            << "  skipped: " << c.skipped_outside_bbox << " outside bbox, " << c.skipped_invalid
            << " invalid, " << c.skipped_unsupported << " unsupported\n"
            << "  origin: " << describe_origin(imported->map.origin) << "\n"
            << "  extent: " << describe_extent(imported->map.extent()) << "\n"
            << "wrote " << args.out << "\n";
  if (imported->format != MapSourceFormat::kGeoJson)
    std::cout
        << "note: map data " << kOsmAttribution
        << ". The map is a derived database: keep this attribution with it and share it under the ODbL.\n";
  return kOk;
}

int run_info(const std::string& path) {
  Result<LineMap> map = load_map_warn(path);
  if (!map) return fail("lineloc", kBadInput, map.error().message);
  const std::vector<Segment> walls = map->walls();
  double length = 0;
  for (const Segment& w : walls) length += w.length();
  int with_height = 0;
  for (const MapPolygon& p : map->polygons) with_height += p.height ? 1 : 0;
  std::cout << "map: " << path << "\n"
            << "  origin: " << describe_origin(map->origin) << "\n"
            << "  segments: " << map->segments.size() << "\n"
            << "  polygons: " << map->polygons.size() << " (" << with_height << " with a height)\n"
            << "  walls: " << walls.size() << ", total length " << fixed(length, 1) << " m\n"
            << "  extent: " << describe_extent(map->extent()) << "\n";
  return kOk;
}

struct RenderArgs {
  std::string map, out;
  int size = 1200;
};

int run_render(const RenderArgs& args) {
  if (args.size < 64 || args.size > 16384)
    return fail("lineloc", kBadInput, "--size must be between 64 and 16384 pixels");
  Result<LineMap> map = load_map_warn(args.map);
  if (!map) return fail("lineloc", kBadInput, map.error().message);
  Canvas::Options options;
  options.max_size_px = args.size;
  Canvas canvas(map->extent(), options);
  draw_line_map(canvas, *map);
  canvas.draw_scale_bar(Canvas::Corner::kBottomLeft);
  std::vector<Canvas::LegendItem> legend{
      {"building", colours::kLightGrey, Canvas::LegendItem::Symbol::kPatch}};
  if (!map->segments.empty())
    legend.push_back({"wall segment", colours::kBlack, Canvas::LegendItem::Symbol::kLine});
  canvas.draw_legend(legend, Canvas::Corner::kTopRight);
  if (map_from_openstreetmap(*map)) canvas.draw_caption(kOsmAttribution, Canvas::Corner::kBottomRight);
  if (Status st = canvas.save_png(args.out); !st) return fail("lineloc", kRuntimeFailure, st.error().message);
  std::cout << "wrote " << args.out << " (" << canvas.width() << "x" << canvas.height() << " px, "
            << fixed(canvas.pixels_per_metre(), 3) << " px/m)\n";
  return kOk;
}

}  // namespace

void register_map_command(CLI::App& app, CommandContext& ctx) {
  CLI::App* map =
      app.add_subcommand("map", "Building maps: import OSM/GeoJSON, inspect and render map v1 YAML files");
  map->require_subcommand(1);

  auto import_args = std::make_shared<ImportArgs>();
  CLI::App* import = map->add_subcommand(
      "import",
      "Convert OpenStreetMap XML/PBF (building=* ways and multipolygon relations) or GeoJSON (Polygon, "
      "MultiPolygon, LineString) into a map v1 YAML file in a local east/north metric frame");
  import
      ->add_option("input", import_args->input,
                   "OSM XML (.osm/.xml[.gz|.bz2]), OSM PBF (.pbf) or GeoJSON file")
      ->required();
  import->add_option("--out,-o", import_args->out, "map v1 YAML file to write (written only on success)")
      ->required();
  import->add_option("--origin", import_args->origin,
                     "LAT,LON (WGS84 degrees) of the map's (0,0); default: centre of the buildings' bbox. "
                     "Write negative values as --origin=-12.05,-77.08");
  import->add_option("--bbox", import_args->bbox,
                     "S,W,N,E (degrees): keep only buildings whose centroid is inside");
  import->callback([import_args, &ctx] { ctx.exit_code = run_import(*import_args);
});

auto info_path = std::make_shared<std::string>();
CLI::App* info = map->add_subcommand("info", "Print a map's counts, total wall length, extent and origin");
info->add_option("map", *info_path, "map v1 YAML file")->required();
info->callback([info_path, &ctx] { ctx.exit_code = run_info(*info_path); });

auto render_args = std::make_shared<RenderArgs>();
CLI::App* render =
    map->add_subcommand("render", "Draw a map as a PNG: buildings filled grey, outlines, scale bar");
render->add_option("map", render_args->map, "map v1 YAML file")->required();
render->add_option("--out,-o", render_args->out, "PNG file to write (written only on success)")->required();
render->add_option("--size", render_args->size, "longer image side in pixels (64..16384)")
    ->capture_default_str();
render->callback([render_args, &ctx] { ctx.exit_code = run_render(*render_args); });
}  // namespace lineloc::tools

}  // namespace lineloc::tools
