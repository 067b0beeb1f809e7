// The pose linelocd leaves behind for a warm start: the last estimate and its covariance, whether it had
// converged, when, and which map it is a pose in. A small versioned JSON document (state_store.hpp writes it
// atomically into the state directory):
//
//   {"lineloc_state": 1, "pose": {"x": 12.5, "y": -3.0, "theta": 1.57}, "covariance": [9 numbers, row-major
//    over x, y, theta], "converged": true, "t_unix": 1718000000.25, "t_mono": 5321.5,
//    "map": {"path": "/usr/share/lineloc/maps/campus.yaml", "digest": "fnv1a64:0123456789abcdef"}}
//
// A pose is only meaningful in the map it was estimated in, so the map's content digest is stored and a state
// from another map (or an edited one) is refused; the path is there for the message. Keys this version does
// not know are ignored, so a later minor addition does not break older readers.
//
// Thread context: any (pure, except identify_map_file(), which reads the map file; call it at start).
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/common/result.hpp"

namespace lineloc::daemon {

inline constexpr int kSavedStateVersion = 1;

struct MapIdentity {
  std::string path;
  std::string digest;  // "fnv1a64:" and 16 hex digits of the file's bytes
};

// Reads the map file and computes its digest.
Result<MapIdentity> identify_map_file(const std::filesystem::path& path);

struct SavedState {
  double x = 0, y = 0, theta = 0;  // metres, radians, in the map frame
  std::array<double, 9> cov{};     // row-major over x, y, theta
  bool converged = false;
  double t_unix = 0;  // seconds since the epoch of the estimate
  double t_mono = 0;  // CLOCK_MONOTONIC seconds of the same instant (meaningless after a reboot)
  MapIdentity map;
};

// Every field finite, the covariance symmetric with a non-negative diagonal, the map named; the error names
// the field ("pose.x is NaN").
Status validate_saved_state(const SavedState& state);

// The JSON text (one line and a newline) of a state that passed validate_saved_state().
std::string encode_saved_state(const SavedState& state);

// Parses and validates; errors start with `file` and name the field: "state.json: pose.x: not a number
// (null)", "state.json: lineloc_state: version 2 is not supported (this linelocd reads version 1)".
Result<SavedState> decode_saved_state(std::string_view text, std::string_view file);

// Refuses a state saved against another map than `running`, saying which.
Status check_same_map(const SavedState& state, const MapIdentity& running, std::string_view file);

}  // namespace lineloc::daemon
