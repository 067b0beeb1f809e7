// parse_request: one request line -> a typed Request, or an ERROR text naming what is wrong and what was
// expected. Unknown extra keys are ignored ON PURPOSE (a v1.2 client that adds an optional field must keep
// working with this server), so only the keys below are checked.
#include <string>

#include "core/protocol/codec.hpp"
#include "core/protocol/json_fields.hpp"

namespace lineloc::protocol {
namespace {

using detail::Json;

constexpr const char* kCommands = "watch, poll, status, set_pose, global";

Result<Request> parse_watch(const Json& j) {
  auto enable = detail::optional_bool(j, "enable", "watch");
  if (!enable) return enable.error();
  auto grid = detail::optional_bool(j, "grid", "watch");
  if (!grid) return grid.error();
  WatchRequest r;
  r.enable = enable->value_or(true);
  r.grid = grid->value_or(false);
  const auto particles = j.find("particles");
  if (particles != j.end() && !particles->is_null()) {
    const std::string range = "an integer 0.." + std::to_string(kMaxWatchParticles);
    if (!particles->is_number_integer())
      return Error{"watch: \"particles\" must be " + range + ", got " + detail::describe(*particles)};
    if (particles->is_number_unsigned() ? particles->get<uint64_t>() > kMaxWatchParticles
                                        : particles->get<int64_t>() < 0) {
      return Error{"watch: \"particles\" must be " + range + ", got " + particles->dump()};
    }
    r.particles = particles->get<int>();
  }
  return Request{r};
}

Result<Request> parse_set_pose(const Json& j) {
  SetPoseRequest r;
  auto x = detail::required_number(j, "x", "set_pose");
  if (!x) return x.error();
  auto y = detail::required_number(j, "y", "set_pose");
  if (!y) return y.error();
  auto theta = detail::optional_number(j, "theta", "set_pose");
  if (!theta) return theta.error();
  auto sigma_xy = detail::optional_number(j, "sigma_xy", "set_pose");
  if (!sigma_xy) return sigma_xy.error();
  auto sigma_theta = detail::optional_number(j, "sigma_theta", "set_pose");
  if (!sigma_theta) return sigma_theta.error();
  r.x = *x;
  r.y = *y;
  r.theta = *theta;
  if (*sigma_xy) {
    if (**sigma_xy <= 0)
      return Error{"set_pose: \"sigma_xy\" must be > 0 (metres), got " + std::to_string(**sigma_xy)};
    r.sigma_xy = **sigma_xy;
  }
  if (*sigma_theta) {
    if (!r.theta) {
      return Error{
          "set_pose: \"sigma_theta\" given without \"theta\" (without theta the orientation is unknown)"};
    }
    if (**sigma_theta <= 0) {
      return Error{"set_pose: \"sigma_theta\" must be > 0 (radians), got " + std::to_string(**sigma_theta)};
    }
    r.sigma_theta = **sigma_theta;
  }
  return Request{r};
}

}  // namespace

Result<Request> parse_request(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  auto parsed = detail::parse_object(line, "request");
  if (!parsed) return parsed.error();
  const Json& j = *parsed;
  const auto cmd_it = j.find("cmd");
  if (cmd_it == j.end()) return Error{std::string("request has no \"cmd\" (one of ") + kCommands + ")"};
  if (!cmd_it->is_string()) {
    return Error{"request \"cmd\" must be a string (one of " + std::string(kCommands) + "), got " +
                 detail::describe(*cmd_it)};
  }
  const std::string& cmd = cmd_it->get_ref<const std::string&>();
  if (cmd == "watch") return parse_watch(j);
  if (cmd == "poll") return Request{PollRequest{}};
  if (cmd == "status") return Request{StatusRequest{}};
  if (cmd == "set_pose") return parse_set_pose(j);
  if (cmd == "global") return Request{GlobalRequest{}};
  return Error{"unknown cmd " + detail::describe(*cmd_it).substr(7) + " (one of " + kCommands + ")"};
}

}  // namespace lineloc::protocol
