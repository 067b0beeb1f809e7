#include "tools/ui/ui_server.hpp"

#include <netdb.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/map/map_import.hpp"
#include "tools/ui/daemon_commands.hpp"
#include "tools/ui/live_relay.hpp"
#include "tools/ui/map_json.hpp"
#include "tools/ui/map_store.hpp"
#include "tools/ui/request_checks.hpp"
#include "tools/ui/static_files.hpp"

// Last: it brings <resolv.h>, whose `_res` macro breaks Eigen's headers when they come after it.
#include <httplib.h>

namespace lineloc::tools::ui {

namespace fs = std::filesystem;

namespace {

constexpr int kThreads = 32;  // a handful of browsers, each with a live stream and a few fetches

void send_json(httplib::Response& res, int status, const OrderedJson& body) {
  res.status = status;
  res.set_content(body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json");
}

void send_error(httplib::Response& res, int status, const std::string& message,
                const ErrorPlace& place = {}) {
  send_json(res, status, error_json(message, place));
}

std::optional<std::string> header(const httplib::Request& req, const char* name) {
  if (!req.has_header(name)) return std::nullopt;
  return req.get_header_value(name);
}

std::optional<std::string> param(const httplib::Request& req, const char* name) {
  if (!req.has_param(name)) return std::nullopt;
  return req.get_param_value(name);
}

// Why binding would fail, asked of the kernel with a socket of our own, because the HTTP library only says
// that it failed. Empty when a bind would work.
std::string bind_problem(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_NUMERICHOST | AI_PASSIVE;
  addrinfo* found = nullptr;
  if (const int rc = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found); rc != 0)
    return gai_strerror(rc);
  std::string problem;
  const int fd = ::socket(found->ai_family, found->ai_socktype | SOCK_CLOEXEC, found->ai_protocol);
  if (fd < 0) {
    problem = std::strerror(errno);
  } else {
    const int yes = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);  // as the HTTP library does
    if (::bind(fd, found->ai_addr, found->ai_addrlen) != 0) problem = std::strerror(errno);
    ::close(fd);
  }
  freeaddrinfo(found);
  return problem;
}

std::string describe_size(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 20)) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes >> 10) + " KiB";
}

std::string library_error_message(const httplib::Request& req, int status) {
  switch (status) {
    case 400:
      return "bad request";
    case 404:
      return "not found: " + req.method + " " + req.path;
    case 405:
      return "method not allowed: " + req.method + " " + req.path;
    case 413:
      return "request body too large (limit " + std::to_string(kMaxImportBody >> 20) + " MiB)";
    case 414:
      return "request URI too long";
    default:
      return "HTTP error " + std::to_string(status);
  }
}

class Routes {
 public:
  Routes(const UiConfig& config, LiveRelay& relay)
      : config_(config), store_(config.map_file), relay_(relay) {}

  void install(httplib::Server& server) {
    server.Get("/api/info", [this](const auto& req, auto& res) { info(req, res); });
    server.Get("/api/map", [this](const auto& req, auto& res) { get_map(req, res); });
    server.Put("/api/map", body_route(kMaxMapBody, &Routes::put_map));
    server.Post("/api/import", body_route(kMaxImportBody, &Routes::import));
    server.Get("/api/visible", [this](const auto& req, auto& res) { visible(req, res); });
    server.Get("/api/live", [this](const auto& req, auto& res) { live(req, res); });
    server.Post("/api/set_pose", body_route(kMaxSmallBody, &Routes::set_pose));
    server.Post("/api/global", body_route(kMaxSmallBody, &Routes::global));
    server.Get("/.*", [this](const auto& req, auto& res) { static_file(req, res); });
    if (config_.loopback) {
      server.set_pre_routing_handler([](const httplib::Request& req, httplib::Response& res) {
        const std::string host = req.get_header_value("Host");
        if (host_is_loopback(host)) return httplib::Server::HandlerResponse::Unhandled;
        send_error(res, 403,
                   "Host '" + host +
                       "' is not this machine: a loopback server answers localhost, 127.x.y.z "
                       "and [::1] only");
        return httplib::Server::HandlerResponse::Handled;
      });
    }
    // Every error has a JSON body, also those the library makes itself (413, 404 of unknown methods).
    server.set_error_handler(
        httplib::Server::HandlerWithResponse([](const httplib::Request& req, httplib::Response& res) {
          if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
          send_error(res, res.status, library_error_message(req, res.status));
          return httplib::Server::HandlerResponse::Handled;
        }));
    server.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr e) {
      std::string what = "internal error";
      try {
        if (e) std::rethrow_exception(e);
      } catch (const std::exception& ex) {
        what += std::string(": ") + ex.what();
      } catch (...) {
      }
      send_error(res, 500, what);
    });
  }

 private:
  using BodyHandler = void (Routes::*)(const httplib::Request&, const std::string&, httplib::Response&);

  // A write route: the write policy is checked first, then the body is read by this code rather than by the
  // library, which would refuse a form-encoded body over 8 KB (what `curl --data` and some browsers send)
  // and read any body up to the global limit before a route could say 413.
  httplib::Server::HandlerWithContentReader body_route(std::size_t max_body, BodyHandler handler) {
    return [this, max_body, handler](const httplib::Request& req, httplib::Response& res,
                                     const httplib::ContentReader& reader) {
      const WritePolicy policy{config_.read_only, config_.token_required, config_.token};
      const WriteHeaders headers{header(req, "X-Lineloc-Token"), header(req, "Origin"), header(req, "Host")};
      if (const auto refusal = check_write(policy, headers))
        return send_error(res, refusal->status, refusal->message);
      if (req.is_multipart_form_data())
        return send_error(res, 415, "multipart bodies are not accepted: send the file's bytes as the body");
      std::string body;
      bool too_large = false;
      reader([&](const char* data, std::size_t length) {
        if (body.size() + length > max_body) {
          too_large = true;
          return false;
        }
        body.append(data, length);
        return true;
      });
      if (too_large)
        return send_error(res, 413, "request body over this route's limit of " + describe_size(max_body));
      (this->*handler)(req, body, res);
    };
  }

  void info(const httplib::Request&, httplib::Response& res) {
    OrderedJson j;
    j["release"] = LINELOC_VERSION;
    j["read_only"] = config_.read_only;
    j["token_required"] = config_.token_required;
    j["map_file"] =
        config_.map_file ? OrderedJson(config_.map_file->filename().string()) : OrderedJson(nullptr);
    j["socket"] = config_.socket;
    send_json(res, 200, j);
  }

  void get_map(const httplib::Request&, httplib::Response& res) {
    auto loaded = store_.load();
    if (auto* failure = std::get_if<StoreFailure>(&loaded)) {
      send_error(res, failure->status, failure->message, find_error_place(failure->message));
      return;
    }
    send_json(res, 200, map_to_json(std::get<LineMap>(loaded)));
  }

  void put_map(const httplib::Request&, const std::string& body_text, httplib::Response& res) {
    if (!config_.map_file) return send_error(res, 409, "no --map file given");
    auto parsed = parse_map_body(body_text);
    if (auto* bad = std::get_if<BodyError>(&parsed))
      return send_error(res, bad->status, bad->message, bad->place);
    const MapBody& body = std::get<MapBody>(parsed);
    if (auto failure = store_.save(body.map))
      return send_error(res, failure->status, failure->message, find_error_place(failure->message));
    OrderedJson j;
    j["ok"] = true;
    j["polygons"] = body.map.polygons.size();
    j["segments"] = body.map.segments.size();
    if (!body.warning.empty()) j["warning"] = body.warning;
    send_json(res, 200, j);
  }

  void import(const httplib::Request& req, const std::string& body, httplib::Response& res) {
    if (body.empty()) return send_error(res, 400, "empty body: send the OSM XML, OSM PBF or GeoJSON bytes");
    Result<ImportOptions> options =
        parse_import_query(param(req, "origin").value_or(""), param(req, "bbox").value_or(""));
    if (!options) return send_error(res, 400, options.error().message);
    // The importer reads files: the body goes to a private file in a private folder, removed after.
    std::string dir_template = (fs::temp_directory_path() / "lineloc-ui.XXXXXX").string();
    if (::mkdtemp(dir_template.data()) == nullptr)
      return send_error(res, 500, std::string("cannot make a temporary folder: ") + std::strerror(errno));
    const fs::path dir = dir_template;
    struct RemoveAfter {
      fs::path dir;
      ~RemoveAfter() {
        std::error_code ec;
        fs::remove_all(dir, ec);
      }
    } remove_after{dir};
    std::string file_template = (dir / "uploadXXXXXX").string();  // no extension: the bytes tell the format
    const int fd = ::mkstemp(file_template.data());
    if (fd < 0)
      return send_error(res, 500, std::string("cannot make a temporary file: ") + std::strerror(errno));
    std::size_t done = 0;
    while (done < body.size()) {
      const ssize_t n = ::write(fd, body.data() + done, body.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        ::close(fd);
        return send_error(res, 500, std::string("cannot write the upload: ") + std::strerror(errno));
      }
      done += static_cast<std::size_t>(n);
    }
    ::close(fd);
    Result<ImportedMap> imported = import_map(file_template, *options);
    if (!imported) {
      // The core names the file: say "upload" instead of the temporary path.
      std::string message = imported.error().message;
      for (auto at = message.find(file_template); at != std::string::npos; at = message.find(file_template))
        message.replace(at, file_template.size(), "upload");
      return send_error(res, 422, message);
    }
    const ImportCounts& c = imported->counts;
    OrderedJson j;
    j["map"] = map_to_json(imported->map);
    j["format"] = to_string(imported->format);
    j["counts"] = {{"buildings", c.buildings},
                   {"rings", c.rings},
                   {"segments", c.segments},
                   {"skipped_outside_bbox", c.skipped_outside_bbox},
                   {"skipped_unsupported", c.skipped_unsupported},
                   {"skipped_invalid", c.skipped_invalid}};
    send_json(res, 200, j);
  }

  void visible(const httplib::Request& req, httplib::Response& res) {
    Result<VisibleQuery> q = parse_visible_query(param(req, "x"), param(req, "y"), param(req, "range"));
    if (!q) return send_error(res, 400, q.error().message);
    auto pieces = store_.visible(Vec2(q->x, q->y), q->range);
    if (auto* failure = std::get_if<StoreFailure>(&pieces))
      return send_error(res, failure->status, failure->message);
    OrderedJson segments = OrderedJson::array();
    for (const Segment& s : std::get<std::vector<Segment>>(pieces))
      segments.push_back({s.a.x(), s.a.y(), s.b.x(), s.b.y()});
    send_json(res, 200, OrderedJson{{"segments", std::move(segments)}});
  }

  void live(const httplib::Request&, httplib::Response& res) {
    auto queue = relay_.subscribe();
    if (!queue) return send_error(res, 503, "too many live streams open (at most 16)");
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider(
        "text/event-stream",
        [queue](std::size_t, httplib::DataSink& sink) {
          std::uint64_t dropped = 0;
          const auto lines = queue->pop_all(std::chrono::seconds(5), &dropped);
          if (queue->closed()) {
            sink.done();
            return true;
          }
          std::string out;
          if (dropped > 0) out += sse_event(ui_dropped_line(dropped));
          for (const auto& line : lines) out += sse_event(line);
          if (out.empty()) out = ": keep-alive\n\n";  // finds closed browsers, keeps proxies open
          return sink.write(out.data(), out.size());
        },
        [this, queue](bool) { relay_.unsubscribe(queue); });
  }

  void forward(httplib::Response& res, const protocol::Request& request) {
    const CommandOutcome outcome = forward_to_daemon(config_.socket, request);
    if (outcome.status != 200) return send_error(res, outcome.status, outcome.message);
    send_json(res, 200, OrderedJson{{"ok", true}});
  }

  void set_pose(const httplib::Request&, const std::string& body, httplib::Response& res) {
    Result<protocol::SetPoseRequest> request = parse_set_pose_body(body);
    if (!request) return send_error(res, 400, request.error().message);
    forward(res, *request);
  }

  void global(const httplib::Request&, const std::string& body, httplib::Response& res) {
    if (body.find_first_not_of(" \t\r\n") != std::string::npos &&
        body.find_first_not_of(" \t\r\n{}") != std::string::npos)
      return send_error(res, 400, "global takes no body (or an empty JSON object)");
    forward(res, protocol::GlobalRequest{});
  }

  void static_file(const httplib::Request& req, httplib::Response& res) {
    const auto file = resolve_static_file(config_.ui_dir, req.path);
    if (!file) return send_error(res, 404, "not found: " + req.path);
    std::ifstream in(*file, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (!in) return send_error(res, 500, "cannot read " + file->filename().string());
    res.set_header("Cache-Control", "no-cache");
    res.set_header("X-Content-Type-Options", "nosniff");
    res.set_content(bytes.str(), content_type_for(*file).c_str());
  }

  const UiConfig& config_;
  MapStore store_;
  LiveRelay& relay_;
};

}  // namespace

Status run_ui_server(const UiConfig& config, const std::function<void(int port)>& on_listening,
                     std::atomic<bool>& stop) {
  if (config.port != 0) {
    if (const std::string problem = bind_problem(config.bind, config.port); !problem.empty())
      return Error{"cannot bind " + config.bind + ":" + std::to_string(config.port) + ": " + problem};
  }
  httplib::Server server;
  server.new_task_queue = [] { return new httplib::ThreadPool(kThreads); };
  server.set_payload_max_length(kMaxImportBody);
  LiveRelay relay(config.socket);
  Routes routes(config, relay);
  routes.install(server);
  int port = config.port;
  if (port == 0) {
    port = server.bind_to_any_port(config.bind);
    if (port < 0) return Error{"cannot bind " + config.bind + " to any port"};
  } else if (!server.bind_to_port(config.bind, port)) {
    return Error{"cannot bind " + config.bind + ":" + std::to_string(port)};
  }
  relay.start();
  std::thread stopper([&] {
    while (!stop) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    relay.stop();  // closes the live streams first, so the pool's threads can finish
    server.stop();
  });
  on_listening(port);
  const bool listened = server.listen_after_bind();
  if (!stop) {
    stop = true;  // listen ended by itself: let the stopper thread end too
  }
  stopper.join();
  if (!listened) return Error{"the HTTP server on " + config.bind + ":" + std::to_string(port) + " failed"};
  return ok_status();
}

}  // namespace lineloc::tools::ui
