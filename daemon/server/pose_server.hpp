// The socket service of linelocd (protocol v1, DESIGN.md §5): one server thread, one epoll loop, owning the
// listening socket and every client fd. It sends VERSION on connect, answers watch/poll/status/set_pose/
// global (through PoseService), streams POSE lines to watching clients (and, protocol v1.1, PARTICLES and
// GRID to the watchers that asked: see live_view.hpp), refuses the client past the limit, drops clients that
// stop reading, and never blocks on a write, so one slow client delays nobody else.
//
// PARTICLES and GRID go to a client only while nothing else waits for it (newer replaces older), so they
// never hold up its POSE lines; PARTICLES at most once per `particles_interval` per client.
//
// Replies (see core/protocol/codec.hpp): poll and status always get one line; watch, set_pose and global
// get nothing when they succeed and an ERROR when they fail; a bad request line gets an ERROR and the
// connection stays open.
#pragma once

#include <boost/lockfree/spsc_queue.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/common/result.hpp"
#include "core/protocol/messages.hpp"
#include "daemon/server/client_connection.hpp"
#include "daemon/server/listen_socket.hpp"
#include "daemon/server/live_view.hpp"
#include "daemon/server/pose_service.hpp"
#include "daemon/server/server_options.hpp"

namespace lineloc::daemon {

class PoseServer final : public LiveViewSink {
 public:
  // Thread context: the thread that starts the daemon, before the server thread runs. Validates the options,
  // opens the listening socket (systemd's or our own bind), the epoll set and the wake-up eventfds.
  // `service` must outlive the server.
  static Result<std::unique_ptr<PoseServer>> create(ServerOptions options, PoseService& service);

  // Thread context: any, after run() has returned (or was never called). Closes every client and removes the
  // socket file this server bound.
  ~PoseServer() override;
  PoseServer(const PoseServer&) = delete;
  PoseServer& operator=(const PoseServer&) = delete;

  // Thread context: the server thread. Serves until stop(); an error only when epoll itself fails.
  Status run();
  // Thread context: any (also a signal-handling thread). run() returns soon after.
  void stop();

  // Thread context: the ONE producer thread (the localization thread). Hands the pose to the server thread
  // without locks (SPSC queue + eventfd); false when the queue is full (counted as publish_full).
  bool publish(const protocol::PoseMessage& pose);

  // LiveViewSink: live_demand() on any thread; publish_live() on the ONE producer thread (the localization
  // thread), lock-free like publish().
  LiveDemand live_demand() const override;
  bool publish_live(std::unique_ptr<LiveSnapshot> snapshot) override;

  // Thread context: any.
  protocol::ServerCounters counters() const;
  int clients() const { return clients_.load(std::memory_order_relaxed); }
  const std::string& socket_path() const { return options_.socket_path; }
  bool from_systemd() const { return listen_.from_systemd; }
  // Removes the socket file (the destructor does too). For shutdown: run() has returned, clients must see
  // the daemon gone, but threads that publish may still be stopping, so the server must outlive them.
  void remove_socket() const;

 private:
  PoseServer(ServerOptions options, PoseService& service, ListenSocket listen);
  Status open_wakeups();

  // Server thread.
  void accept_clients();
  void handle_client(uint64_t id, uint32_t events);
  void read_requests(ClientConnection& client);
  void handle_line(ClientConnection& client, std::string_view line);
  void send_to(ClientConnection& client, std::string_view line, bool bulk = false);
  void update_interest(ClientConnection& client);
  void close_client(uint64_t id);
  void fan_out_poses();
  void take_live_snapshots();
  void send_live(ClientConnection& client, std::chrono::steady_clock::time_point now);
  void update_demand();
  void close_or_update_all();
  protocol::StatusMessage status_with_server_fields() const;

  ServerOptions options_;
  PoseService& service_;
  ListenSocket listen_;
  UniqueFd epoll_;
  UniqueFd pose_wake_;          // written by publish()
  UniqueFd live_wake_;          // written by publish_live()
  UniqueFd stop_wake_;          // written by stop()
  bool listen_paused_ = false;  // out of fds: accept again at the next tick
  std::unordered_map<uint64_t, std::unique_ptr<ClientConnection>> connections_;
  uint64_t next_id_ = 16;  // below: the fixed epoll tags
  std::vector<char> read_buffer_;

  boost::lockfree::spsc_queue<protocol::PoseMessage> poses_;
  boost::lockfree::spsc_queue<LiveSnapshot*> live_;  // owned while queued; freed by the server thread
  std::atomic<int> demand_particles_{0};
  std::atomic<bool> demand_grid_{false};
  std::atomic<bool> stop_requested_{false};
  std::atomic<int> clients_{0};
  std::atomic<uint64_t> accepted_{0}, refused_{0}, dropped_slow_{0}, bad_requests_{0}, published_{0},
      publish_full_{0}, publish_high_water_{0};
};

}  // namespace lineloc::daemon
