// parse_server_line: what a client makes of one line from linelocd. Required fields of each class are
// checked; unknown extra keys are ignored (a newer v1.x server may add fields) and STATUS fields a server
// leaves out keep their defaults.
#include <cmath>
#include <string>
#include <vector>

#include "core/protocol/codec.hpp"
#include "core/protocol/json_fields.hpp"

namespace lineloc::protocol {
namespace {

using detail::Json;

// Reads an optional field into `out` (unchanged when absent); returns false and sets `error` on a bad type.
template <typename T, typename Reader>
bool read_optional(const Json& j, const char* key, std::string_view where, Reader reader, T& out,
                   Error& error) {
  auto value = reader(j, key, where);
  if (!value) {
    error = value.error();
    return false;
  }
  if (value->has_value()) out = static_cast<T>(**value);
  return true;
}

Result<ServerMessage> parse_version(const Json& j) {
  VersionMessage m;
  auto release = detail::required_string(j, "release", "VERSION");
  if (!release) return release.error();
  auto major = detail::required_count(j, "proto_major", "VERSION");
  if (!major) return major.error();
  auto minor = detail::required_count(j, "proto_minor", "VERSION");
  if (!minor) return minor.error();
  m.release = *release;
  m.proto_major = static_cast<int>(*major);
  m.proto_minor = static_cast<int>(*minor);
  return ServerMessage{m};
}

Result<ServerMessage> parse_pose(const Json& j) {
  PoseMessage m;
  auto seq = detail::required_count(j, "seq", "POSE");
  if (!seq) return seq.error();
  m.seq = *seq;
  double* numbers[] = {&m.t, &m.t_mono, &m.x, &m.y, &m.theta};
  const char* keys[] = {"t", "t_mono", "x", "y", "theta"};
  for (int i = 0; i < 5; ++i) {
    auto v = detail::required_number(j, keys[i], "POSE");
    if (!v) return v.error();
    *numbers[i] = *v;
  }
  const auto cov = j.find("cov");
  if (cov == j.end() || !cov->is_array() || cov->size() != 9)
    return Error{"POSE: \"cov\" must be an array of 9 numbers"};
  for (std::size_t i = 0; i < 9; ++i) {
    if (!(*cov)[i].is_number()) return Error{"POSE: \"cov\"[" + std::to_string(i) + "] must be a number"};
    m.cov[i] = (*cov)[i].get<double>();
  }
  auto source = detail::required_string(j, "source", "POSE");
  if (!source) return source.error();
  if (*source == "scan") {
    m.source = PoseSource::kScan;
  } else if (*source == "odom") {
    m.source = PoseSource::kOdom;
  } else {
    return Error{"POSE: \"source\" must be \"scan\" or \"odom\", got \"" + *source + "\""};
  }
  Error error;
  if (!read_optional(j, "converged", "POSE", detail::optional_bool, m.converged, error) ||
      !read_optional(j, "particles", "POSE", detail::optional_count, m.particles, error) ||
      !read_optional(j, "neff", "POSE", detail::optional_number, m.neff, error)) {
    return error;
  }
  return ServerMessage{m};
}

Result<DriverStatus> parse_driver(const Json& j) {
  DriverStatus d;
  Error e;
  const bool ok =
      read_optional(j, "name", "STATUS driver", detail::optional_string, d.name, e) &&
      read_optional(j, "kind", "STATUS driver", detail::optional_string, d.kind, e) &&
      read_optional(j, "state", "STATUS driver", detail::optional_string, d.state, e) &&
      read_optional(j, "rate_hz", "STATUS driver", detail::optional_number, d.rate_hz, e) &&
      read_optional(j, "frames", "STATUS driver", detail::optional_count, d.frames, e) &&
      read_optional(j, "errors", "STATUS driver", detail::optional_count, d.errors, e) &&
      read_optional(j, "retries", "STATUS driver", detail::optional_count, d.retries, e) &&
      read_optional(j, "drops", "STATUS driver", detail::optional_count, d.drops, e) &&
      read_optional(j, "reconnects", "STATUS driver", detail::optional_count, d.reconnects, e) &&
      read_optional(j, "last_data_age_s", "STATUS driver", detail::optional_number, d.last_data_age_s, e) &&
      read_optional(j, "detail", "STATUS driver", detail::optional_string, d.detail, e);
  if (!ok) return e;
  return d;
}

Result<QueueStatus> parse_queue(const Json& j) {
  QueueStatus q;
  Error e;
  const bool ok = read_optional(j, "name", "STATUS queue", detail::optional_string, q.name, e) &&
                  read_optional(j, "capacity", "STATUS queue", detail::optional_count, q.capacity, e) &&
                  read_optional(j, "high_water", "STATUS queue", detail::optional_count, q.high_water, e) &&
                  read_optional(j, "full", "STATUS queue", detail::optional_count, q.full, e);
  if (!ok) return e;
  return q;
}

Status parse_pipeline_counters(const Json& j, PipelineCounters& p) {
  Error e;
  const char* w = "STATUS pipeline";
  const bool ok =
      read_optional(j, "odometry_increments", w, detail::optional_count, p.odometry_increments, e) &&
      read_optional(j, "odometry_applied", w, detail::optional_count, p.odometry_applied, e) &&
      read_optional(j, "odometry_lost", w, detail::optional_count, p.odometry_lost, e) &&
      read_optional(j, "sweeps", w, detail::optional_count, p.sweeps, e) &&
      read_optional(j, "view_retries", w, detail::optional_count, p.view_retries, e) &&
      read_optional(j, "poses_published", w, detail::optional_count, p.poses_published, e) &&
      read_optional(j, "publish_refused", w, detail::optional_count, p.publish_refused, e);
  if (!ok) return e;
  return ok_status();
}

Status parse_server_counters(const Json& j, ServerCounters& s) {
  Error e;
  const char* w = "STATUS server";
  const bool ok = read_optional(j, "accepted", w, detail::optional_count, s.accepted, e) &&
                  read_optional(j, "refused", w, detail::optional_count, s.refused, e) &&
                  read_optional(j, "dropped_slow", w, detail::optional_count, s.dropped_slow, e) &&
                  read_optional(j, "bad_requests", w, detail::optional_count, s.bad_requests, e) &&
                  read_optional(j, "published", w, detail::optional_count, s.published, e) &&
                  read_optional(j, "publish_full", w, detail::optional_count, s.publish_full, e);
  if (!ok) return e;
  return ok_status();
}

// Each element of the array `key` (absent: none) through `parse`, appended to `out`.
template <typename T, typename Parse>
Status parse_list(const Json& j, const char* key, Parse parse, std::vector<T>& out) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return ok_status();
  if (!it->is_array()) return Error{std::string("STATUS: \"") + key + "\" must be an array"};
  for (const Json& item : *it) {
    if (!item.is_object()) return Error{std::string("STATUS: each of \"") + key + "\" must be an object"};
    auto parsed = parse(item);
    if (!parsed) return parsed.error();
    out.push_back(std::move(*parsed));
  }
  return ok_status();
}

Result<ServerMessage> parse_status(const Json& j) {
  StatusMessage m;
  Error e;
  const bool ok =
      read_optional(j, "t", "STATUS", detail::optional_number, m.t, e) &&
      read_optional(j, "t_mono", "STATUS", detail::optional_number, m.t_mono, e) &&
      read_optional(j, "profile", "STATUS", detail::optional_string, m.profile, e) &&
      read_optional(j, "state", "STATUS", detail::optional_string, m.state, e) &&
      read_optional(j, "scans", "STATUS", detail::optional_count, m.scans, e) &&
      read_optional(j, "scans_abandoned", "STATUS", detail::optional_count, m.scans_abandoned, e) &&
      read_optional(j, "last_scan_duration_s", "STATUS", detail::optional_number, m.last_scan_duration_s,
                    e) &&
      read_optional(j, "converged", "STATUS", detail::optional_bool, m.converged, e) &&
      read_optional(j, "clients", "STATUS", detail::optional_count, m.clients, e);
  if (!ok) return e;
  if (Status s = parse_list(j, "drivers", parse_driver, m.drivers); !s) return s.error();
  if (Status s = parse_list(j, "queues", parse_queue, m.queues); !s) return s.error();
  if (const auto pipeline = j.find("pipeline"); pipeline != j.end() && pipeline->is_object()) {
    if (Status s = parse_pipeline_counters(*pipeline, m.pipeline); !s) return s.error();
  }
  if (const auto server = j.find("server"); server != j.end() && server->is_object()) {
    if (Status s = parse_server_counters(*server, m.server); !s) return s.error();
  }
  if (const auto notes = j.find("notes"); notes != j.end() && notes->is_array()) {
    for (const Json& note : *notes) {
      if (!note.is_string()) return Error{"STATUS: \"notes\" must be strings"};
      m.notes.push_back(note.get<std::string>());
    }
  }
  return ServerMessage{m};
}

// A required array of finite numbers.
Status number_array(const Json& j, const char* key, std::string_view where, std::vector<double>& out) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_array())
    return Error{std::string(where) + ": \"" + key + "\" must be an array of numbers"};
  out.reserve(it->size());
  for (std::size_t i = 0; i < it->size(); ++i) {
    const Json& v = (*it)[i];
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      return Error{std::string(where) + ": \"" + key + "\"[" + std::to_string(i) +
                   "] must be a finite number, got " + detail::describe(v)};
    }
    out.push_back(v.get<double>());
  }
  return ok_status();
}

Result<ServerMessage> parse_particles(const Json& j) {
  ParticlesMessage m;
  auto t = detail::required_number(j, "t", "PARTICLES");
  if (!t) return t.error();
  auto t_mono = detail::required_number(j, "t_mono", "PARTICLES");
  if (!t_mono) return t_mono.error();
  auto scan = detail::required_count(j, "scan", "PARTICLES");
  if (!scan) return scan.error();
  auto total = detail::required_count(j, "total", "PARTICLES");
  if (!total) return total.error();
  m.t = *t;
  m.t_mono = *t_mono;
  m.scan = *scan;
  m.total = static_cast<int>(*total);
  if (Status s = number_array(j, "x", "PARTICLES", m.x); !s) return s.error();
  if (Status s = number_array(j, "y", "PARTICLES", m.y); !s) return s.error();
  if (Status s = number_array(j, "theta", "PARTICLES", m.theta); !s) return s.error();
  if (Status s = number_array(j, "w", "PARTICLES", m.w); !s) return s.error();
  if (m.y.size() != m.x.size() || m.theta.size() != m.x.size() || m.w.size() != m.x.size()) {
    return Error{"PARTICLES: \"x\", \"y\", \"theta\" and \"w\" must have the same length (" +
                 std::to_string(m.x.size()) + ", " + std::to_string(m.y.size()) + ", " +
                 std::to_string(m.theta.size()) + ", " + std::to_string(m.w.size()) + ")"};
  }
  return ServerMessage{std::move(m)};
}

Result<ServerMessage> parse_grid(const Json& j) {
  GridMessage m;
  auto t = detail::required_number(j, "t", "GRID");
  if (!t) return t.error();
  auto scan = detail::required_count(j, "scan", "GRID");
  if (!scan) return scan.error();
  const auto pose = j.find("pose");
  if (pose == j.end() || !pose->is_object()) return Error{"GRID: \"pose\" must be an object {x, y, theta}"};
  auto x = detail::required_number(*pose, "x", "GRID pose");
  if (!x) return x.error();
  auto y = detail::required_number(*pose, "y", "GRID pose");
  if (!y) return y.error();
  auto theta = detail::required_number(*pose, "theta", "GRID pose");
  if (!theta) return theta.error();
  auto cell = detail::required_number(j, "cell", "GRID");
  if (!cell) return cell.error();
  if (!(*cell > 0)) return Error{"GRID: \"cell\" must be > 0 (metres)"};
  auto width = detail::required_count(j, "width", "GRID");
  if (!width) return width.error();
  auto height = detail::required_count(j, "height", "GRID");
  if (!height) return height.error();
  std::vector<double> origin;
  if (Status s = number_array(j, "origin", "GRID", origin); !s) return s.error();
  if (origin.size() != 2) return Error{"GRID: \"origin\" must be [x, y]"};
  auto png = detail::required_string(j, "png", "GRID");
  if (!png) return png.error();
  m.t = *t;
  m.scan = *scan;
  m.x = *x;
  m.y = *y;
  m.theta = *theta;
  m.cell = *cell;
  m.width = static_cast<int>(*width);
  m.height = static_cast<int>(*height);
  m.origin_x = origin[0];
  m.origin_y = origin[1];
  m.png_base64 = std::move(*png);
  return ServerMessage{std::move(m)};
}

}  // namespace

Result<ServerMessage> parse_server_line(std::string_view line) {
  if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  auto parsed = detail::parse_object(line, "server line");
  if (!parsed) return parsed.error();
  const Json& j = *parsed;
  auto cls = detail::required_string(j, "class", "server line");
  if (!cls) return cls.error();
  if (*cls == "VERSION") return parse_version(j);
  if (*cls == "POSE") return parse_pose(j);
  if (*cls == "STATUS") return parse_status(j);
  if (*cls == "PARTICLES") return parse_particles(j);
  if (*cls == "GRID") return parse_grid(j);
  if (*cls == "ERROR") {
    auto message = detail::required_string(j, "message", "ERROR");
    if (!message) return message.error();
    return ServerMessage{ErrorMessage{*message}};
  }
  return Error{"server line has an unknown class \"" + *cls + "\" (a newer protocol?)"};
}

}  // namespace lineloc::protocol
