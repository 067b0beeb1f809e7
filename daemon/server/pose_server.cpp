#include "daemon/server/pose_server.hpp"

#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <type_traits>

#include "core/protocol/codec.hpp"

namespace lineloc::daemon {
namespace {

// Fixed epoll tags; clients get ids from 16 up (never reused, so a stale event cannot reach a new client).
constexpr uint64_t kListenTag = 1, kPoseTag = 2, kStopTag = 3, kLiveTag = 4;
constexpr std::size_t kReadChunk = 64 * 1024;
constexpr std::size_t kReadBudget = 256 * 1024;  // per client per wake-up, so one flood cannot starve others
constexpr int kAcceptBudget = 64;

std::string last_errno_text() { return std::strerror(errno); }

Status add_to_epoll(int epoll, int fd, uint32_t events, uint64_t tag) {
  epoll_event ev{};
  ev.events = events;
  ev.data.u64 = tag;
  if (::epoll_ctl(epoll, EPOLL_CTL_ADD, fd, &ev) != 0) return Error{"epoll_ctl: " + last_errno_text()};
  return ok_status();
}

void drain_eventfd(int fd) {
  uint64_t value = 0;
  while (::read(fd, &value, sizeof value) == static_cast<ssize_t>(sizeof value)) {
  }
}

}  // namespace

Result<std::unique_ptr<PoseServer>> PoseServer::create(ServerOptions options, PoseService& service) {
  auto listen = open_listen_socket(options);
  if (!listen) return listen.error();
  std::unique_ptr<PoseServer> server(new PoseServer(std::move(options), service, std::move(*listen)));
  if (Status s = server->open_wakeups(); !s) return s.error();  // the destructor removes the socket file
  return server;
}

PoseServer::PoseServer(ServerOptions options, PoseService& service, ListenSocket listen)
    : options_(std::move(options)),
      service_(service),
      listen_(std::move(listen)),
      read_buffer_(kReadChunk),
      poses_(options_.publish_queue_capacity),
      live_(options_.live_queue_capacity) {}

PoseServer::~PoseServer() {
  LiveSnapshot* snapshot = nullptr;
  while (live_.pop(snapshot)) delete snapshot;
  connections_.clear();
  remove_socket_file(listen_);
}

void PoseServer::remove_socket() const { remove_socket_file(listen_); }

Status PoseServer::open_wakeups() {
  epoll_.reset(::epoll_create1(EPOLL_CLOEXEC));
  if (!epoll_.valid()) return Error{"epoll_create1: " + last_errno_text()};
  pose_wake_.reset(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC));
  stop_wake_.reset(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC));
  live_wake_.reset(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC));
  if (!pose_wake_.valid() || !stop_wake_.valid() || !live_wake_.valid())
    return Error{"eventfd: " + last_errno_text()};
  if (Status s = add_to_epoll(epoll_.get(), listen_.fd.get(), EPOLLIN, kListenTag); !s) return s;
  if (Status s = add_to_epoll(epoll_.get(), pose_wake_.get(), EPOLLIN, kPoseTag); !s) return s;
  if (Status s = add_to_epoll(epoll_.get(), live_wake_.get(), EPOLLIN, kLiveTag); !s) return s;
  return add_to_epoll(epoll_.get(), stop_wake_.get(), EPOLLIN, kStopTag);
}

void PoseServer::stop() {
  stop_requested_.store(true, std::memory_order_release);
  const uint64_t one = 1;
  // Cannot fail in a way that matters: a full counter still wakes epoll.
  [[maybe_unused]] const ssize_t n = ::write(stop_wake_.get(), &one, sizeof one);
}

bool PoseServer::publish(const protocol::PoseMessage& pose) {
  if (!poses_.push(pose)) {
    publish_full_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  published_.fetch_add(1, std::memory_order_relaxed);
  // Only this thread writes the high-water mark, so load + store is enough.
  const uint64_t held = options_.publish_queue_capacity - poses_.write_available();
  if (held > publish_high_water_.load(std::memory_order_relaxed)) {
    publish_high_water_.store(held, std::memory_order_relaxed);
  }
  const uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(pose_wake_.get(), &one, sizeof one);
  return true;
}

LiveDemand PoseServer::live_demand() const {
  return {demand_particles_.load(std::memory_order_relaxed), demand_grid_.load(std::memory_order_relaxed)};
}

bool PoseServer::publish_live(std::unique_ptr<LiveSnapshot> snapshot) {
  if (!snapshot || !live_.push(snapshot.get())) return false;
  snapshot.release();  // the queue owns it now
  const uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(live_wake_.get(), &one, sizeof one);
  return true;
}

protocol::ServerCounters PoseServer::counters() const {
  protocol::ServerCounters c;
  c.accepted = accepted_.load(std::memory_order_relaxed);
  c.refused = refused_.load(std::memory_order_relaxed);
  c.dropped_slow = dropped_slow_.load(std::memory_order_relaxed);
  c.bad_requests = bad_requests_.load(std::memory_order_relaxed);
  c.published = published_.load(std::memory_order_relaxed);
  c.publish_full = publish_full_.load(std::memory_order_relaxed);
  return c;
}

Status PoseServer::run() {
  using Clock = std::chrono::steady_clock;
  epoll_event events[64];
  auto next_tick = Clock::now();
  while (!stop_requested_.load(std::memory_order_acquire)) {
    const auto now = Clock::now();
    if (now >= next_tick) {
      if (options_.on_tick) options_.on_tick();
      for (auto& [id, client] : connections_) send_live(*client, now);  // rate-limited PARTICLES now due
      close_or_update_all();
      if (listen_paused_) {
        epoll_event ev{};
        ev.events = EPOLLIN;
        ev.data.u64 = kListenTag;
        if (::epoll_ctl(epoll_.get(), EPOLL_CTL_MOD, listen_.fd.get(), &ev) == 0) listen_paused_ = false;
      }
      next_tick = now + options_.tick_interval;
    }
    const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(next_tick - Clock::now()).count();
    const int n = ::epoll_wait(epoll_.get(), events, 64, static_cast<int>(std::max<int64_t>(wait, 0) + 1));
    if (n < 0) {
      if (errno == EINTR) continue;
      return Error{"socket server: epoll_wait: " + last_errno_text()};
    }
    // POSE first: a batch that also holds a live snapshot or client input never delays the fan-out.
    for (int i = 0; i < n; ++i) {
      if (events[i].data.u64 == kPoseTag) {
        drain_eventfd(pose_wake_.get());
        fan_out_poses();
      }
    }
    for (int i = 0; i < n; ++i) {
      const uint64_t tag = events[i].data.u64;
      if (tag == kPoseTag) continue;
      if (tag == kStopTag) {
        drain_eventfd(stop_wake_.get());
      } else if (tag == kLiveTag) {
        drain_eventfd(live_wake_.get());
        take_live_snapshots();
      } else if (tag == kListenTag) {
        accept_clients();
      } else {
        handle_client(tag, events[i].events);
      }
    }
  }
  return ok_status();
}

void PoseServer::accept_clients() {
  for (int i = 0; i < kAcceptBudget; ++i) {
    UniqueFd fd(::accept4(listen_.fd.get(), nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC));
    if (!fd.valid()) {
      if (errno == EMFILE || errno == ENFILE || errno == ENOBUFS || errno == ENOMEM) {
        // Out of descriptors: the listen socket would wake us forever. Stop listening until the next tick.
        epoll_event ev{};
        ev.data.u64 = kListenTag;
        if (::epoll_ctl(epoll_.get(), EPOLL_CTL_MOD, listen_.fd.get(), &ev) == 0) listen_paused_ = true;
      }
      return;  // EAGAIN: no more waiting; ECONNABORTED and the like: that client is gone
    }
    accepted_.fetch_add(1, std::memory_order_relaxed);
    if (static_cast<int>(connections_.size()) >= options_.max_clients) {
      const std::string line = protocol::encode(protocol::ErrorMessage{
          "too many clients (" + std::to_string(options_.max_clients) + " connected); try again later"});
      // A fresh socket's buffer takes one short line; nothing is waited for.
      [[maybe_unused]] const ssize_t n =
          ::send(fd.get(), line.data(), line.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
      refused_.fetch_add(1, std::memory_order_relaxed);
      continue;  // fd closes here
    }
    if (options_.client_send_buffer > 0) {
      ::setsockopt(fd.get(), SOL_SOCKET, SO_SNDBUF, &options_.client_send_buffer,
                   sizeof options_.client_send_buffer);
    }
    const uint64_t id = next_id_++;
    const int raw_fd = fd.get();
    auto client = std::make_unique<ClientConnection>(std::move(fd), id, options_.max_client_backlog);
    if (!add_to_epoll(epoll_.get(), raw_fd, EPOLLIN | EPOLLRDHUP, id)) continue;
    ClientConnection& c = *client;
    connections_.emplace(id, std::move(client));
    clients_.store(static_cast<int>(connections_.size()), std::memory_order_relaxed);
    send_to(c, protocol::encode(protocol::VersionMessage{options_.release}));
    if (c.closing) close_client(id);
  }
}

void PoseServer::handle_client(uint64_t id, uint32_t events) {
  const auto it = connections_.find(id);
  if (it == connections_.end()) return;  // closed earlier in this batch
  ClientConnection& client = *it->second;
  if (events & (EPOLLERR | EPOLLHUP)) {
    close_client(id);
    return;
  }
  if ((events & EPOLLOUT) && client.flush() == ClientConnection::SendResult::kFailed) client.closing = true;
  if ((events & EPOLLOUT) && !client.closing) send_live(client, std::chrono::steady_clock::now());
  if ((events & (EPOLLIN | EPOLLRDHUP)) && !client.input_closed && !client.closing) read_requests(client);
  // A client that shut down its side is done once its replies are out, unless it is watching: `printf
  // '{"cmd":"watch"}\n' | socat - UNIX:...` must keep streaming.
  if (!client.closing && client.input_closed && client.backlog() == 0 && !client.watching)
    client.closing = true;
  if (client.closing) {
    close_client(id);
    return;
  }
  update_interest(client);
}

void PoseServer::read_requests(ClientConnection& client) {
  std::size_t budget = kReadBudget;
  while (budget > 0 && !client.closing) {
    const ssize_t n = ::read(client.fd(), read_buffer_.data(), read_buffer_.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno != EAGAIN && errno != EWOULDBLOCK) client.closing = true;
      return;
    }
    if (n == 0) {  // the peer shut down its side: answer what it sent, then close
      if (auto rest = client.input().finish()) handle_line(client, *rest);
      client.input_closed = true;
      return;
    }
    budget -= std::min(budget, static_cast<std::size_t>(n));
    client.input().feed(
        std::string_view(read_buffer_.data(), static_cast<std::size_t>(n)),
        [this, &client](std::string_view line) { handle_line(client, line); },
        [this, &client] {
          bad_requests_.fetch_add(1, std::memory_order_relaxed);
          send_to(client, protocol::encode(protocol::ErrorMessage{"request line longer than " +
                                                                  std::to_string(protocol::kMaxRequestLine) +
                                                                  " bytes; discarded up to its end"}));
        });
  }
}

void PoseServer::handle_line(ClientConnection& client, std::string_view line) {
  if (client.closing) return;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (line.find_first_not_of(" \t") == std::string_view::npos)
    return;  // blank lines (a human typing) are no request
  auto request = protocol::parse_request(line);
  if (!request) {
    bad_requests_.fetch_add(1, std::memory_order_relaxed);
    send_to(client, protocol::encode(protocol::ErrorMessage{request.error().message}));
    return;
  }
  std::visit(
      [this, &client](const auto& r) {
        using T = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<T, protocol::WatchRequest>) {
          client.watching = r.enable;
          client.particles = r.enable ? r.particles : 0;
          client.grid = r.enable && r.grid;
          if (client.particles == 0) client.pending_particles.reset();
          if (!client.grid) client.pending_grid.reset();
          update_demand();
        } else if constexpr (std::is_same_v<T, protocol::PollRequest>) {
          const auto pose = service_.latest_pose();
          send_to(client,
                  pose ? protocol::encode(*pose) : protocol::encode(protocol::ErrorMessage{"no pose yet"}));
        } else if constexpr (std::is_same_v<T, protocol::StatusRequest>) {
          send_to(client, protocol::encode(status_with_server_fields()));
        } else if constexpr (std::is_same_v<T, protocol::SetPoseRequest>) {
          if (Status s = service_.set_pose(r); !s)
            send_to(client, protocol::encode(protocol::ErrorMessage{s.error().message}));
        } else {
          static_assert(std::is_same_v<T, protocol::GlobalRequest>);
          if (Status s = service_.global(); !s)
            send_to(client, protocol::encode(protocol::ErrorMessage{s.error().message}));
        }
      },
      *request);
}

protocol::StatusMessage PoseServer::status_with_server_fields() const {
  protocol::StatusMessage status = service_.status();
  status.clients = clients();
  status.server = counters();
  protocol::QueueStatus queue;
  queue.name = "server.publish";
  queue.capacity = options_.publish_queue_capacity;
  queue.high_water = publish_high_water_.load(std::memory_order_relaxed);
  queue.full = publish_full_.load(std::memory_order_relaxed);
  status.queues.push_back(queue);
  return status;
}

void PoseServer::send_to(ClientConnection& client, std::string_view line, bool bulk) {
  if (client.closing) return;
  switch (bulk ? client.send_bulk(line) : client.send(line)) {
    case ClientConnection::SendResult::kOk:
      break;
    case ClientConnection::SendResult::kOverBacklog:
      dropped_slow_.fetch_add(1, std::memory_order_relaxed);
      client.closing = true;
      break;
    case ClientConnection::SendResult::kFailed:
      client.closing = true;
      break;
  }
}

void PoseServer::update_interest(ClientConnection& client) {
  const bool want_out = client.backlog() > 0;
  if (want_out == client.waiting_for_out && !client.input_closed) return;
  epoll_event ev{};
  ev.events = (want_out ? EPOLLOUT : 0u) | (client.input_closed ? 0u : (EPOLLIN | EPOLLRDHUP));
  ev.data.u64 = client.id();
  if (::epoll_ctl(epoll_.get(), EPOLL_CTL_MOD, client.fd(), &ev) == 0) {
    client.waiting_for_out = want_out;
  } else {
    client.closing = true;
  }
}

void PoseServer::close_client(uint64_t id) {
  const auto it = connections_.find(id);
  if (it == connections_.end()) return;
  ::epoll_ctl(epoll_.get(), EPOLL_CTL_DEL, it->second->fd(), nullptr);
  connections_.erase(it);  // closes the fd
  clients_.store(static_cast<int>(connections_.size()), std::memory_order_relaxed);
  update_demand();
}

void PoseServer::fan_out_poses() {
  protocol::PoseMessage pose;
  while (poses_.pop(pose)) {
    const std::string line = protocol::encode(pose);
    for (auto& [id, client] : connections_) {
      if (client->watching) send_to(*client, line);
    }
  }
  close_or_update_all();
}

void PoseServer::close_or_update_all() {
  std::vector<uint64_t> to_close;
  for (auto& [id, client] : connections_) {
    if (client->closing) {
      to_close.push_back(id);
    } else {
      update_interest(*client);
    }
  }
  for (const uint64_t id : to_close) close_client(id);
}

}  // namespace lineloc::daemon
