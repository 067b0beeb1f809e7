// The pose server's v1.1 live view: PARTICLES and GRID lines from the localization thread's snapshots to the
// watchers that asked for them. Encoded once per snapshot (and per distinct sample count), queued per client
// as "the latest", and written only into an empty backlog so that POSE lines never wait behind them.
#include <algorithm>
#include <map>

#include "core/protocol/codec.hpp"
#include "core/protocol/particle_samples.hpp"
#include "daemon/server/pose_server.hpp"

namespace lineloc::daemon {

void PoseServer::update_demand() {
  LiveDemand demand;
  for (const auto& [id, client] : connections_) {
    if (!client->watching || client->closing) continue;
    demand.particles = std::max(demand.particles, client->particles);
    demand.grid = demand.grid || client->grid;
  }
  demand_particles_.store(std::min(demand.particles, protocol::kMaxWatchParticles),
                          std::memory_order_relaxed);
  demand_grid_.store(demand.grid, std::memory_order_relaxed);
}

void PoseServer::take_live_snapshots() {
  LiveSnapshot* raw = nullptr;
  while (live_.pop(raw)) {
    const std::unique_ptr<LiveSnapshot> snapshot(raw);
    if (snapshot->particles) {
      const protocol::ParticlesMessage& full = *snapshot->particles;
      const int sent = static_cast<int>(full.x.size());
      std::map<int, std::shared_ptr<const std::string>> lines;  // by the samples a client gets
      for (auto& [id, client] : connections_) {
        if (!client->watching || client->particles <= 0) continue;
        const int n = std::min(client->particles, sent);
        auto& line = lines[n];
        if (!line) {
          line = std::make_shared<const std::string>(
              protocol::encode(n == sent ? full : protocol::thin_particles(full, n, full.scan)));
        }
        client->pending_particles = line;
      }
    }
    if (snapshot->grid) {
      std::shared_ptr<const std::string> line;
      for (auto& [id, client] : connections_) {
        if (!client->watching || !client->grid) continue;
        if (!line) line = std::make_shared<const std::string>(protocol::encode(*snapshot->grid));
        client->pending_grid = line;
      }
    }
  }
  const auto now = std::chrono::steady_clock::now();
  for (auto& [id, client] : connections_) send_live(*client, now);
  close_or_update_all();
}

void PoseServer::send_live(ClientConnection& client, std::chrono::steady_clock::time_point now) {
  if (client.closing || client.backlog() > 0) return;
  if (client.pending_grid) {
    const auto line = std::move(client.pending_grid);
    send_to(client, *line, true);
    if (client.closing || client.backlog() > 0) return;  // the rest after EPOLLOUT
  }
  if (client.pending_particles && now >= client.next_particles) {
    const auto line = std::move(client.pending_particles);
    client.next_particles = now + options_.particles_interval;
    send_to(client, *line, true);
  }
}

}  // namespace lineloc::daemon
