#include "tools/socket_format.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/protocol/codec.hpp"

namespace lineloc::tools {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

double sigma(double variance) { return variance > 0 ? std::sqrt(variance) : 0.0; }

std::string printf_string(const char* format, auto... args) {
  char buffer[512];
  const int n = std::snprintf(buffer, sizeof buffer, format, args...);
  return std::string(buffer,
                     n < 0 ? 0 : std::min<std::size_t>(static_cast<std::size_t>(n), sizeof buffer - 1));
}

std::string age(double seconds) {
  if (seconds < 0) return "never";
  return printf_string("%.2f s", seconds);
}

}  // namespace

std::string format_pose(const protocol::PoseMessage& p) {
  return printf_string(
      "x %.3f m  y %.3f m  theta %.1f deg  sigma %.1f cm, %.1f cm, %.2f deg  %s  %s  seq %llu  particles %d  "
      "neff %.0f",
      p.x, p.y, p.theta * kDeg, sigma(p.cov[0]) * 100, sigma(p.cov[4]) * 100, sigma(p.cov[8]) * kDeg,
      protocol::to_string(p.source), p.converged ? "converged" : "not converged",
      static_cast<unsigned long long>(p.seq), p.particles, p.neff);
}

std::string format_particles(const protocol::ParticlesMessage& p) {
  std::string out = printf_string("particles scan %llu: %zu of %d sent",
                                  static_cast<unsigned long long>(p.scan), p.x.size(), p.total);
  double mass = 0, mx = 0, my = 0;
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    mass += p.w[i];
    mx += p.w[i] * p.x[i];
    my += p.w[i] * p.y[i];
  }
  if (!(mass > 0)) return out;
  mx /= mass;
  my /= mass;
  double var = 0;
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    var += p.w[i] * ((p.x[i] - mx) * (p.x[i] - mx) + (p.y[i] - my) * (p.y[i] - my));
  }
  return out + printf_string("  mean x %.3f m  y %.3f m  spread %.3f m", mx, my, std::sqrt(var / mass));
}

std::string format_grid(const protocol::GridMessage& g) {
  // base64: 4 characters per 3 bytes, less the padding.
  std::size_t bytes = g.png_base64.size() / 4 * 3;
  if (!g.png_base64.empty() && g.png_base64.back() == '=') --bytes;
  if (g.png_base64.size() > 1 && g.png_base64[g.png_base64.size() - 2] == '=') --bytes;
  return printf_string(
      "grid scan %llu: %d x %d px, %.2f m/px, png %zu bytes  at x %.3f m  y %.3f m  theta %.1f deg",
      static_cast<unsigned long long>(g.scan), g.width, g.height, g.cell, bytes, g.x, g.y, g.theta * kDeg);
}

std::string format_status(const protocol::StatusMessage& s) {
  std::string out =
      printf_string("linelocd %s: %s, %s, %llu scans (%llu abandoned), last scan %.1f s, %d clients\n",
                    s.profile.empty() ? "?" : s.profile.c_str(), s.state.c_str(),
                    s.converged ? "converged" : "not converged", static_cast<unsigned long long>(s.scans),
                    static_cast<unsigned long long>(s.scans_abandoned), s.last_scan_duration_s, s.clients);
  if (!s.drivers.empty()) {
    out += printf_string("  %-10s %-10s %-9s %8s %9s %7s %7s %6s %6s %10s  %s\n", "driver", "kind", "state",
                         "rate Hz", "frames", "errors", "retries", "drops", "reconn", "last data", "detail");
    for (const protocol::DriverStatus& d : s.drivers) {
      out += printf_string(
          "  %-10s %-10s %-9s %8.1f %9llu %7llu %7llu %6llu %6llu %10s  %s\n", d.name.c_str(), d.kind.c_str(),
          d.state.c_str(), d.rate_hz, static_cast<unsigned long long>(d.frames),
          static_cast<unsigned long long>(d.errors), static_cast<unsigned long long>(d.retries),
          static_cast<unsigned long long>(d.drops), static_cast<unsigned long long>(d.reconnects),
          age(d.last_data_age_s).c_str(), d.detail.c_str());
    }
  }
  if (!s.queues.empty()) {
    out += printf_string("  %-24s %9s %10s %8s\n", "queue", "capacity", "high water", "full");
    for (const protocol::QueueStatus& q : s.queues) {
      out += printf_string(
          "  %-24s %9llu %10llu %8llu\n", q.name.c_str(), static_cast<unsigned long long>(q.capacity),
          static_cast<unsigned long long>(q.high_water), static_cast<unsigned long long>(q.full));
    }
  }
  const protocol::PipelineCounters& p = s.pipeline;
  out += printf_string(
      "  pipeline: %llu odometry increments, %llu applied, %llu lost; %llu sweeps, %llu view retries; %llu "
      "poses, %llu "
      "refused\n",
      static_cast<unsigned long long>(p.odometry_increments),
      static_cast<unsigned long long>(p.odometry_applied), static_cast<unsigned long long>(p.odometry_lost),
      static_cast<unsigned long long>(p.sweeps), static_cast<unsigned long long>(p.view_retries),
      static_cast<unsigned long long>(p.poses_published), static_cast<unsigned long long>(p.publish_refused));
  const protocol::ServerCounters& c = s.server;
  out += printf_string(
      "  socket: %llu accepted, %llu refused, %llu dropped (slow), %llu bad requests, %llu published, %llu "
      "publish full\n",
      static_cast<unsigned long long>(c.accepted), static_cast<unsigned long long>(c.refused),
      static_cast<unsigned long long>(c.dropped_slow), static_cast<unsigned long long>(c.bad_requests),
      static_cast<unsigned long long>(c.published), static_cast<unsigned long long>(c.publish_full));
  for (const std::string& note : s.notes) out += "  note: " + note + "\n";
  return out;
}

}  // namespace lineloc::tools
