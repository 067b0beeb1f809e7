#include "daemon/server/server_options.hpp"

#include <sys/un.h>

#include <string>

namespace lineloc::daemon {

Status validate_server_options(const ServerOptions& o) {
  std::string problems;
  auto problem = [&problems](const std::string& p) { problems += (problems.empty() ? "" : "; ") + p; };
  if (o.socket_path.empty()) problem("socket path is empty");
  if (o.socket_path.size() >= sizeof(sockaddr_un{}.sun_path)) {
    problem("socket path '" + o.socket_path + "' is longer than " +
            std::to_string(sizeof(sockaddr_un{}.sun_path) - 1) +
            " bytes (the limit of a UNIX socket address)");
  }
  if ((o.socket_mode & ~mode_t{07777}) != 0)
    problem("socket mode " + std::to_string(o.socket_mode) + " is not a file mode");
  if (o.max_clients < 1) problem("max_clients must be >= 1, got " + std::to_string(o.max_clients));
  if (o.max_client_backlog < protocol::kMaxRequestLine) {
    problem("max_client_backlog must be >= " + std::to_string(protocol::kMaxRequestLine) + " bytes, got " +
            std::to_string(o.max_client_backlog));
  }
  if (o.client_send_buffer < 0) problem("client_send_buffer must be >= 0 (0: kernel default)");
  const std::size_t q = o.publish_queue_capacity;
  if (q < 2 || (q & (q - 1)) != 0)
    problem("publish_queue_capacity must be a power of two >= 2, got " + std::to_string(q));
  if (o.live_queue_capacity < 1)
    problem("live_queue_capacity must be >= 1, got " + std::to_string(o.live_queue_capacity));
  if (o.particles_interval.count() < 0) {
    problem("particles_interval must be >= 0 ms, got " + std::to_string(o.particles_interval.count()) +
            " ms");
  }
  if (o.tick_interval.count() <= 0 || o.tick_interval.count() > 250) {
    problem("tick_interval must be in 1..250 ms, got " + std::to_string(o.tick_interval.count()) + " ms");
  }
  if (!problems.empty()) return Error{"socket server options: " + problems};
  return ok_status();
}

}  // namespace lineloc::daemon
