// The localization thread's half of the protocol v1.1 live view: after a correction (or a reset) it samples
// the particles and renders the scan's local grid, but only as far as the server's watchers asked, and hands
// the result over without blocking (daemon/server/live_view.hpp). Runs between scans, never inside one.
#include <spdlog/spdlog.h>

#include <algorithm>

#include "core/mcl/localizer.hpp"
#include "core/protocol/grid_image.hpp"
#include "core/protocol/particle_samples.hpp"
#include "core/scan/local_grid.hpp"
#include "daemon/linelocd.hpp"

namespace lineloc::daemon {

void Linelocd::publish_live_view(const OmniScan* scan, const PoseUpdate& update) {
  if (live_sink_ == nullptr) return;
  const LiveDemand demand = live_sink_->live_demand();
  if (!demand.any()) return;
  const uint64_t scans = counters_.scans.load(std::memory_order_relaxed);
  auto snapshot = std::make_unique<LiveSnapshot>();
  if (demand.particles > 0) {
    const int n = std::min(demand.particles, protocol::kMaxWatchParticles);
    protocol::ParticlesMessage m = protocol::sample_particles(localizer_->particles(), n, scans + 1);
    m.t = update.t_unix;
    m.t_mono = 1e-9 * static_cast<double>(update.t_ns);
    m.scan = scans;
    snapshot->particles = std::move(m);
  }
  if (demand.grid && scan != nullptr) {
    const LocalGrid grid = LocalGrid::build(*scan, localizer_->options().local_grid);
    auto image = protocol::grid_image(grid);
    if (image) {
      protocol::GridMessage g;
      g.t = update.t_unix;
      g.scan = scans;
      g.x = update.pose.x;
      g.y = update.pose.y;
      g.theta = update.pose.theta;
      g.cell = image->cell;
      g.width = image->pixels.cols;
      g.height = image->pixels.rows;
      g.origin_x = image->origin_x;
      g.origin_y = image->origin_y;
      g.png_base64 = std::move(image->png_base64);
      snapshot->grid = std::move(g);
    } else {
      spdlog::warn("live view: scan {}: {}", scans, image.error().message);
    }
  }
  if (!snapshot->particles && !snapshot->grid) return;
  // A full hand-over drops this one: the server is behind, and the next scan's snapshot replaces it anyway.
  [[maybe_unused]] const bool taken = live_sink_->publish_live(std::move(snapshot));
}

}  // namespace lineloc::daemon
