// The pure checks of `lineloc ui` requests: who may write, query numbers, the import and visibility
// parameters, the set_pose body. Each refusal carries the HTTP status and a message naming what was wrong.
#pragma once

#include <optional>
#include <string>

#include "core/common/result.hpp"
#include "core/map/map_import.hpp"
#include "core/protocol/messages.hpp"

namespace lineloc::tools::ui {

// Body limits of the contract (413 beyond).
inline constexpr std::size_t kMaxMapBody = std::size_t{32} << 20;
inline constexpr std::size_t kMaxImportBody = std::size_t{64} << 20;
inline constexpr std::size_t kMaxSmallBody = std::size_t{64} << 10;

struct Refusal {
  int status = 400;
  std::string message;
};

struct WritePolicy {
  bool read_only = false;
  bool token_required = false;
  std::string token;
};

// The headers of a write request that matter (nullopt: absent).
struct WriteHeaders {
  std::optional<std::string> token;   // X-Lineloc-Token
  std::optional<std::string> origin;  // Origin (browsers send it on cross-site writes)
  std::optional<std::string> host;    // Host
};

// nullopt when the write may go ahead; else 403 (read-only, or another site's page: the Origin does not
// name this server, which stops a page on the web from writing to a loopback server through the user's
// browser) or 401 (token missing or wrong; compared in constant time).
std::optional<Refusal> check_write(const WritePolicy& policy, const WriteHeaders& headers);

// True when a Host header names this machine: localhost, 127.x.y.z or [::1], with or without a port. A server
// bound to loopback refuses other Host values, which is what a DNS-rebinding page would send.
bool host_is_loopback(const std::string& host_header);

// A whole-string finite number ("12", "-3.5e2"); nullopt otherwise.
std::optional<double> parse_number(const std::string& text);

// ?origin=LAT,LON&bbox=S,W,N,E (each optional; empty strings mean absent).
Result<ImportOptions> parse_import_query(const std::string& origin, const std::string& bbox);

struct VisibleQuery {
  double x = 0, y = 0;
  double range = 40;  // metres
};
inline constexpr double kMaxVisibleRange = 1000;
// x, y required; range optional, (0, 1000].
Result<VisibleQuery> parse_visible_query(const std::optional<std::string>& x,
                                         const std::optional<std::string>& y,
                                         const std::optional<std::string>& range);

// The body of POST /api/set_pose: a JSON object with x, y and optionally theta (radians) and sigma_xy,
// sigma_theta; checked by the core's request parser. Unknown keys are refused (nothing is ignored).
Result<protocol::SetPoseRequest> parse_set_pose_body(const std::string& body);

}  // namespace lineloc::tools::ui
