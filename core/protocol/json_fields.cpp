#include "core/protocol/json_fields.hpp"

#include <cmath>
#include <string>

namespace lineloc::protocol::detail {
namespace {

std::string prefix(std::string_view where, const char* key) {
  std::string s(where);
  s += ": \"";
  s += key;
  s += "\"";
  return s;
}

// nlohmann's parse_error text is "[json.exception.parse_error.101] parse error at line 1, column 3: REASON;
// last read: '...'". Keep REASON only: the "last read" part echoes the client's bytes back, which says
// nothing the byte offset does not.
std::string parse_error_reason(const std::string& what) {
  std::string reason = what;
  if (reason.rfind("[json.exception.", 0) == 0) {
    if (const auto end = reason.find("] "); end != std::string::npos) reason = reason.substr(end + 2);
  }
  if (const auto column = reason.find("column "); column != std::string::npos) {
    if (const auto colon = reason.find(": ", column); colon != std::string::npos)
      reason = reason.substr(colon + 2);
  }
  if (const auto last = reason.find("; last read"); last != std::string::npos) reason.resize(last);
  return reason;
}

// A SAX handler that only records the first error (where and why) instead of throwing it.
struct FirstError : nlohmann::json_sax<Json> {
  std::size_t position = 0;
  std::string reason = "malformed";
  bool overflow = false;
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t at, const std::string&, const nlohmann::detail::exception& e) override {
    position = at;
    reason = parse_error_reason(e.what());
    overflow = e.id == 406;
    return false;
  }
};

const Json* field(const Json& object, const char* key) {
  const auto it = object.find(key);
  if (it == object.end() || it->is_null()) return nullptr;
  return &*it;
}

}  // namespace

Result<Json> parse_object(std::string_view line, std::string_view what) {
  // No exceptions on the common paths: a flood of garbage lines must stay cheap for the server thread.
  Json json = Json::parse(line.begin(), line.end(), nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded()) {
    FirstError sax;
    Json::sax_parse(line.begin(), line.end(), &sax);
    if (sax.overflow)
      return Error{std::string(what) + " is not valid JSON: " + sax.reason + " (numbers must fit a double)"};
    return Error{std::string(what) + " is not JSON (at byte " + std::to_string(sax.position) +
                 "): " + sax.reason};
  }
  if (!json.is_object()) return Error{std::string(what) + " must be a JSON object, got " + describe(json)};
  return json;
}

std::string describe(const Json& value) {
  std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (text.size() > 32) text = text.substr(0, 29) + "...";
  for (char& c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  switch (value.type()) {
    case Json::value_t::string:
      return "string " + text;
    case Json::value_t::boolean:
      return "boolean " + text;
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "number " + text;
    case Json::value_t::array:
      return "an array";
    case Json::value_t::object:
      return "an object";
    case Json::value_t::null:
      return "null";
    default:
      return text;
  }
}

Result<std::optional<double>> optional_number(const Json& object, const char* key, std::string_view where) {
  const Json* value = field(object, key);
  if (value == nullptr) return std::optional<double>{};
  if (!value->is_number()) return Error{prefix(where, key) + " must be a number, got " + describe(*value)};
  const double number = value->get<double>();
  if (!std::isfinite(number)) return Error{prefix(where, key) + " must be a finite number"};
  return std::optional<double>{number};
}

Result<double> required_number(const Json& object, const char* key, std::string_view where) {
  auto number = optional_number(object, key, where);
  if (!number) return number.error();
  if (!number->has_value()) return Error{prefix(where, key) + " is missing (a number)"};
  return **number;
}

Result<std::optional<bool>> optional_bool(const Json& object, const char* key, std::string_view where) {
  const Json* value = field(object, key);
  if (value == nullptr) return std::optional<bool>{};
  if (!value->is_boolean())
    return Error{prefix(where, key) + " must be true or false, got " + describe(*value)};
  return std::optional<bool>{value->get<bool>()};
}

Result<std::optional<std::string>> optional_string(const Json& object, const char* key,
                                                   std::string_view where) {
  const Json* value = field(object, key);
  if (value == nullptr) return std::optional<std::string>{};
  if (!value->is_string()) return Error{prefix(where, key) + " must be a string, got " + describe(*value)};
  return std::optional<std::string>{value->get<std::string>()};
}

Result<std::string> required_string(const Json& object, const char* key, std::string_view where) {
  auto text = optional_string(object, key, where);
  if (!text) return text.error();
  if (!text->has_value()) return Error{prefix(where, key) + " is missing (a string)"};
  return **text;
}

Result<std::optional<uint64_t>> optional_count(const Json& object, const char* key, std::string_view where) {
  const Json* value = field(object, key);
  if (value == nullptr) return std::optional<uint64_t>{};
  if (value->is_number_unsigned()) return std::optional<uint64_t>{value->get<uint64_t>()};
  return Error{prefix(where, key) + " must be an integer >= 0, got " + describe(*value)};
}

Result<uint64_t> required_count(const Json& object, const char* key, std::string_view where) {
  auto count = optional_count(object, key, where);
  if (!count) return count.error();
  if (!count->has_value()) return Error{prefix(where, key) + " is missing (an integer >= 0)"};
  return **count;
}

}  // namespace lineloc::protocol::detail
