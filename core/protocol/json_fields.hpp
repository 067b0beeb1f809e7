// Helpers shared by the protocol's two parsers (requests, server lines): JSON text to an object with an error
// naming the byte offset, and typed field readers whose errors name the message, the key, what was expected
// and what came instead. Internal to core/protocol.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/common/result.hpp"

namespace lineloc::protocol::detail {

using Json = nlohmann::json;

// `what` names the line in errors ("request", "server line"). The result is a JSON object.
Result<Json> parse_object(std::string_view line, std::string_view what);

// A short, printable rendering of a JSON value for error messages (type and value, at most ~40 bytes).
std::string describe(const Json& value);

// Field readers. `where` prefixes errors, e.g. "set_pose" -> `set_pose: "x" must be a number, got string
// "a"`. Absent (or null) optional fields give nullopt; present ones must have the right type. Numbers must be
// finite.
Result<std::optional<double>> optional_number(const Json& object, const char* key, std::string_view where);
Result<double> required_number(const Json& object, const char* key, std::string_view where);
Result<std::optional<bool>> optional_bool(const Json& object, const char* key, std::string_view where);
Result<std::optional<std::string>> optional_string(const Json& object, const char* key,
                                                   std::string_view where);
Result<std::string> required_string(const Json& object, const char* key, std::string_view where);
// Non-negative integers (counters, seq): a JSON integer >= 0.
Result<std::optional<uint64_t>> optional_count(const Json& object, const char* key, std::string_view where);
Result<uint64_t> required_count(const Json& object, const char* key, std::string_view where);

}  // namespace lineloc::protocol::detail
