// Drawing a LineMap on a Canvas: the base layer of `lineloc map render` and of replay/eval pictures.
#pragma once

#include "core/map/line_map.hpp"
#include "tools/render/canvas.hpp"

namespace lineloc::tools {

struct MapStyle {
  std::optional<Colour> building_fill = colours::kLightGrey;  // nullopt: outlines only
  Stroke outline{colours::kDarkGrey, 1};
  Stroke segment{colours::kBlack, 2};
};

// Buildings filled (largest first, so small ones on top stay visible; rings whose id contains "/inner/",
// the importers' courtyards, are filled with the background), then every outline and free segment.
void draw_line_map(Canvas& canvas, const LineMap& map, const MapStyle& style = {});

// True when the polygon ids say the map came from OpenStreetMap ("way/N", "relation/N"), so pictures of
// it carry the ODbL attribution.
bool map_from_openstreetmap(const LineMap& map);

inline constexpr const char* kOsmAttribution = "(c) OpenStreetMap contributors, ODbL 1.0";

}  // namespace lineloc::tools
