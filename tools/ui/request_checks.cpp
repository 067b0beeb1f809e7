#include "tools/ui/request_checks.hpp"

#include <arpa/inet.h>
#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <set>
#include <sstream>
#include <variant>
#include <vector>

#include "core/protocol/codec.hpp"

namespace lineloc::tools::ui {
namespace {

bool equal_constant_time(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;  // the length is no secret: tokens are 32 hex digits or --token
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

// "a,b,c" -> the numbers, or nullopt when one is not a number or the count differs.
std::optional<std::vector<double>> parse_list(const std::string& text, std::size_t count) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto v = parse_number(item);
    if (!v) return std::nullopt;
    values.push_back(*v);
  }
  if (values.size() != count || (!text.empty() && text.back() == ',')) return std::nullopt;
  return values;
}

}  // namespace

std::optional<Refusal> check_write(const WritePolicy& policy, const WriteHeaders& headers) {
  if (policy.read_only) return Refusal{403, "this server is read-only (lineloc ui --read-only)"};
  if (headers.origin && *headers.origin != "null") {
    const std::string expected = "http://" + headers.host.value_or("");
    if (!headers.host || *headers.origin != expected)
      return Refusal{403, "cross-origin write refused: Origin " + *headers.origin + " is not " + expected};
  }
  if (policy.token_required) {
    if (!headers.token)
      return Refusal{401,
                     "this server needs its token for writes: send the header X-Lineloc-Token "
                     "(printed by lineloc ui at start)"};
    if (!equal_constant_time(*headers.token, policy.token))
      return Refusal{401, "wrong X-Lineloc-Token (use the token lineloc ui printed at start)"};
  }
  return std::nullopt;
}

bool host_is_loopback(const std::string& host_header) {
  std::string host = host_header;
  if (!host.empty() && host.front() == '[') {
    const auto close = host.find(']');
    if (close == std::string::npos) return false;
    const std::string rest = host.substr(close + 1);
    if (!rest.empty() && rest.front() != ':') return false;
    return host.substr(1, close - 1) == "::1";
  }
  if (const auto colon = host.find(':'); colon != std::string::npos) host = host.substr(0, colon);
  if (host == "localhost") return true;
  in_addr v4{};
  return inet_pton(AF_INET, host.c_str(), &v4) == 1 && (ntohl(v4.s_addr) >> 24) == 127;
}

std::optional<double> parse_number(const std::string& text) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

Result<ImportOptions> parse_import_query(const std::string& origin, const std::string& bbox) {
  ImportOptions options;
  if (!origin.empty()) {
    const auto v = parse_list(origin, 2);
    if (!v) return Error{"origin=" + origin + ": expected LAT,LON in degrees"};
    if (std::abs((*v)[0]) > 90 || std::abs((*v)[1]) > 180)
      return Error{"origin=" + origin + ": latitude must be in [-90, 90] and longitude in [-180, 180]"};
    options.origin = GeoOrigin{(*v)[0], (*v)[1]};
  }
  if (!bbox.empty()) {
    const auto v = parse_list(bbox, 4);
    if (!v) return Error{"bbox=" + bbox + ": expected S,W,N,E in degrees"};
    const GeoBox box{(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
    if (Status s = check_geo_box(box); !s) return Error{"bbox=" + bbox + ": " + s.error().message};
    options.bbox = box;
  }
  return options;
}

Result<VisibleQuery> parse_visible_query(const std::optional<std::string>& x,
                                         const std::optional<std::string>& y,
                                         const std::optional<std::string>& range) {
  VisibleQuery q;
  if (!x || !y) return Error{"give the viewpoint: ?x=X&y=Y (metres, map frame)"};
  const auto vx = parse_number(*x), vy = parse_number(*y);
  if (!vx) return Error{"x=" + *x + ": not a finite number"};
  if (!vy) return Error{"y=" + *y + ": not a finite number"};
  q.x = *vx;
  q.y = *vy;
  if (range) {
    const auto r = parse_number(*range);
    if (!r || *r <= 0 || *r > kMaxVisibleRange)
      return Error{"range=" + *range + ": must be a number in (0, 1000] (metres)"};
    q.range = *r;
  }
  return q;
}

Result<protocol::SetPoseRequest> parse_set_pose_body(const std::string& body) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(body);
  } catch (const nlohmann::json::parse_error& e) {
    return Error{std::string("malformed JSON: ") + e.what()};
  }
  if (!j.is_object())
    return Error{"expected a JSON object {\"x\":..,\"y\":..,\"theta\":..?,\"sigma_xy\":..?}"};
  static const std::set<std::string> kKeys = {"x", "y", "theta", "sigma_xy", "sigma_theta"};
  for (const auto& [key, value] : j.items()) {
    if (!kKeys.count(key))
      return Error{"unknown key \"" + key + "\" (expected x, y, theta, sigma_xy, sigma_theta)"};
    if (!value.is_number()) return Error{"\"" + key + "\" must be a number"};
    if (!std::isfinite(value.get<double>())) return Error{"\"" + key + "\" must be a finite number"};
  }
  j["cmd"] = "set_pose";
  Result<protocol::Request> request = protocol::parse_request(j.dump());
  if (!request) return request.error();
  const auto* set_pose = std::get_if<protocol::SetPoseRequest>(&*request);
  if (set_pose == nullptr) return Error{"internal: set_pose did not parse as set_pose"};
  return *set_pose;
}

}  // namespace lineloc::tools::ui
