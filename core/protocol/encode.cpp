// Encoding of protocol v1 lines. ordered_json keeps the field order of DESIGN.md §5 (plain json sorts keys).
#include <nlohmann/json.hpp>

#include <cmath>
#include <type_traits>

#include "core/protocol/codec.hpp"

namespace lineloc::protocol {
namespace {

using Ordered = nlohmann::ordered_json;

std::string line(const Ordered& object) {
  // replace: an invalid UTF-8 sequence (a client's bytes quoted in an error) becomes U+FFFD instead of
  // throwing; non-finite numbers (which the daemon should never produce) become null, still one valid line.
  std::string text = object.dump(-1, ' ', false, Ordered::error_handler_t::replace);
  text += '\n';
  return text;
}

Ordered driver_json(const DriverStatus& d) {
  Ordered j;
  j["name"] = d.name;
  j["kind"] = d.kind;
  j["state"] = d.state;
  j["rate_hz"] = d.rate_hz;
  j["frames"] = d.frames;
  j["errors"] = d.errors;
  j["retries"] = d.retries;
  j["drops"] = d.drops;
  j["reconnects"] = d.reconnects;
  j["last_data_age_s"] = d.last_data_age_s;
  j["detail"] = d.detail;
  return j;
}

Ordered queue_json(const QueueStatus& q) {
  Ordered j;
  j["name"] = q.name;
  j["capacity"] = q.capacity;
  j["high_water"] = q.high_water;
  j["full"] = q.full;
  return j;
}

Ordered pipeline_json(const PipelineCounters& p) {
  Ordered j;
  j["odometry_increments"] = p.odometry_increments;
  j["odometry_applied"] = p.odometry_applied;
  j["odometry_lost"] = p.odometry_lost;
  j["sweeps"] = p.sweeps;
  j["view_retries"] = p.view_retries;
  j["poses_published"] = p.poses_published;
  j["publish_refused"] = p.publish_refused;
  return j;
}

Ordered server_json(const ServerCounters& s) {
  Ordered j;
  j["accepted"] = s.accepted;
  j["refused"] = s.refused;
  j["dropped_slow"] = s.dropped_slow;
  j["bad_requests"] = s.bad_requests;
  j["published"] = s.published;
  j["publish_full"] = s.publish_full;
  return j;
}

// Wire precision of PARTICLES: a 10000-sample line stays well under 1 MB.
double rounded(double value, double step) { return std::round(value / step) * step; }

Ordered rounded_array(const std::vector<double>& values, double step) {
  Ordered a = Ordered::array();
  for (const double v : values) a.push_back(step > 0 ? rounded(v, step) : v);
  return a;
}

}  // namespace

const char* to_string(PoseSource source) { return source == PoseSource::kOdom ? "odom" : "scan"; }

std::string encode(const VersionMessage& m) {
  Ordered j;
  j["class"] = "VERSION";
  j["release"] = m.release;
  j["proto_major"] = m.proto_major;
  j["proto_minor"] = m.proto_minor;
  return line(j);
}

std::string encode(const PoseMessage& m) {
  Ordered j;
  j["class"] = "POSE";
  j["seq"] = m.seq;
  j["t"] = m.t;
  j["t_mono"] = m.t_mono;
  j["frame"] = "map";
  j["x"] = m.x;
  j["y"] = m.y;
  j["theta"] = m.theta;
  j["cov"] = m.cov;
  j["source"] = to_string(m.source);
  j["converged"] = m.converged;
  j["particles"] = m.particles;
  j["neff"] = m.neff;
  return line(j);
}

std::string encode(const StatusMessage& m) {
  Ordered j;
  j["class"] = "STATUS";
  j["t"] = m.t;
  j["t_mono"] = m.t_mono;
  j["profile"] = m.profile;
  j["state"] = m.state;
  j["drivers"] = Ordered::array();
  for (const DriverStatus& d : m.drivers) j["drivers"].push_back(driver_json(d));
  j["queues"] = Ordered::array();
  for (const QueueStatus& q : m.queues) j["queues"].push_back(queue_json(q));
  j["scans"] = m.scans;
  j["scans_abandoned"] = m.scans_abandoned;
  j["last_scan_duration_s"] = m.last_scan_duration_s;
  j["converged"] = m.converged;
  j["clients"] = m.clients;
  j["pipeline"] = pipeline_json(m.pipeline);
  j["server"] = server_json(m.server);
  j["notes"] = m.notes;
  return line(j);
}

std::string encode(const ErrorMessage& m) {
  Ordered j;
  j["class"] = "ERROR";
  j["message"] = m.message;
  return line(j);
}

std::string encode(const ParticlesMessage& m) {
  Ordered j;
  j["class"] = "PARTICLES";
  j["t"] = m.t;
  j["t_mono"] = m.t_mono;
  j["scan"] = m.scan;
  j["total"] = m.total;
  j["x"] = rounded_array(m.x, 1e-3);
  j["y"] = rounded_array(m.y, 1e-3);
  j["theta"] = rounded_array(m.theta, 1e-4);
  j["w"] = rounded_array(m.w, 0);
  return line(j);
}

std::string encode(const GridMessage& m) {
  Ordered j;
  j["class"] = "GRID";
  j["t"] = m.t;
  j["scan"] = m.scan;
  j["pose"] = {{"x", m.x}, {"y", m.y}, {"theta", m.theta}};
  j["cell"] = m.cell;
  j["width"] = m.width;
  j["height"] = m.height;
  j["origin"] = {m.origin_x, m.origin_y};
  j["png"] = m.png_base64;
  return line(j);
}

std::string encode_request(const Request& request) {
  Ordered j;
  std::visit(
      [&j](const auto& r) {
        using T = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<T, WatchRequest>) {
          j["cmd"] = "watch";
          j["enable"] = r.enable;
          if (r.particles > 0) j["particles"] = r.particles;  // v1.0 requests stay byte-identical
          if (r.grid) j["grid"] = true;
        } else if constexpr (std::is_same_v<T, PollRequest>) {
          j["cmd"] = "poll";
        } else if constexpr (std::is_same_v<T, StatusRequest>) {
          j["cmd"] = "status";
        } else if constexpr (std::is_same_v<T, SetPoseRequest>) {
          j["cmd"] = "set_pose";
          j["x"] = r.x;
          j["y"] = r.y;
          if (r.theta) j["theta"] = *r.theta;
          j["sigma_xy"] = r.sigma_xy;
          if (r.theta) j["sigma_theta"] = r.sigma_theta;
        } else {
          static_assert(std::is_same_v<T, GlobalRequest>);
          j["cmd"] = "global";
        }
      },
      request);
  return line(j);
}

}  // namespace lineloc::protocol
