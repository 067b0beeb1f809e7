// The JSON-lines codec of socket protocol v1 (DESIGN.md §5), shared by linelocd and its clients. Pure: bytes
// in, typed messages out (core/protocol/messages.hpp), and back; never throws, every failure is an Error
// whose message a client can act on (what was wrong, where, what was expected).
//
// Wire conventions (v1.0; v1.1 adds PARTICLES and GRID and the watch fields "particles" and "grid"): one JSON
// object per line, '\n' terminated; field names and order as DESIGN.md §5; angles (theta, sigma_theta) in
// radians; `cov` 9 numbers row-major over x, y, theta; `source` "scan" or "odom". Requests that only change
// state (watch, set_pose, global) get no reply when they succeed and an ERROR when they fail; queries (poll,
// status) always get exactly one reply (POSE/STATUS or ERROR). Replies come in request order on a connection,
// so a client that needs to know a set_pose was accepted sends a `status` right after it: an ERROR before
// that STATUS is the set_pose's refusal.
#pragma once

#include <string>
#include <string_view>
#include <variant>

#include "core/common/result.hpp"
#include "core/protocol/messages.hpp"

namespace lineloc::protocol {

// Server -> client: each returns exactly one line ending in '\n'. Strings that are not valid UTF-8 (an error
// message quoting a client's bytes) are encoded with U+FFFD replacements, never dropped.
std::string encode(const VersionMessage& message);
std::string encode(const PoseMessage& message);
std::string encode(const StatusMessage& message);
std::string encode(const ErrorMessage& message);
std::string encode(const ParticlesMessage& message);  // v1.1
std::string encode(const GridMessage& message);       // v1.1

// Client -> server: one request line ending in '\n'.
std::string encode_request(const Request& request);

// Parses one request line (without its '\n'; a trailing '\r' is tolerated). Unknown extra keys are ignored on
// purpose: a v1.1 client that sends a new optional field must still work with a v1.0 server.
Result<Request> parse_request(std::string_view line);

using ServerMessage =
    std::variant<VersionMessage, PoseMessage, StatusMessage, ErrorMessage, ParticlesMessage, GridMessage>;

// Parses one server line (for clients). Unknown classes and malformed lines are errors; unknown extra keys
// are ignored (a newer server may add fields), missing optional STATUS fields keep their defaults.
Result<ServerMessage> parse_server_line(std::string_view line);

const char* to_string(PoseSource source);  // "scan" | "odom"

}  // namespace lineloc::protocol
