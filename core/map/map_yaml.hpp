// Reading and writing map v1 files (DESIGN.md §5):
//
//   lineloc_map: 1
//   origin: {lat: -12.0570, lon: -77.0850}   # optional
//   segments: [[x1, y1, x2, y2], ...]        # optional
//   polygons:                                # optional; rings close implicitly
//     - {points: [[x, y], ...], height: 12.0, id: "way/123"}
//
// Loading is strict: any malformed input is an Error naming the file, the line and the reason, and no map
// is returned. Harmless degeneracies (zero-length segments, a ring point repeated right after itself or an
// explicit closing point) are dropped instead and counted in MapLoadReport so callers can warn.
#pragma once

#include <filesystem>
#include <string>

#include "core/common/result.hpp"
#include "core/map/line_map.hpp"

namespace lineloc {

// Segments shorter than this and ring points closer than this to their predecessor are dropped on load.
inline constexpr double kMapDegenerateLength = 1e-6;  // metres

struct MapLoadReport {
  int dropped_degenerate_segments = 0;
  int dropped_repeated_points = 0;  // consecutive duplicates in rings, including an explicit closing point
  bool anything_dropped() const { return dropped_degenerate_segments > 0 || dropped_repeated_points > 0; }
};

// A one-line warning such as "dropped 2 zero-length segments and 1 repeated polygon point"; empty when
// nothing was dropped.
std::string describe_drops(const MapLoadReport& report);

// `source_name` is used in error messages ("campus.yaml:12: ..."). `report`, when given, receives the
// drop counts.
Result<LineMap> parse_map_yaml(const std::string& text, const std::string& source_name,
                               MapLoadReport* report = nullptr);
Result<LineMap> load_map(const std::filesystem::path& path, MapLoadReport* report = nullptr);

// The map v1 text of `map`: coordinates and heights in millimetres, origin to 1e-9 degrees (0.1 mm), so
// parse_map_yaml(format_map_yaml(m)) equals m within 1e-3 m. Fails if the map could not be loaded back
// (non-finite values, rings with fewer than 3 points, negative heights).
Result<std::string> format_map_yaml(const LineMap& map);

// Writes format_map_yaml(map) atomically: a temporary file in the same directory, flushed, then renamed
// over `path`. On failure `path` is left as it was and the temporary file is removed.
Status save_map(const std::filesystem::path& path, const LineMap& map);

}  // namespace lineloc
