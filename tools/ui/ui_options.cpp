#include "tools/ui/ui_options.hpp"

#include <arpa/inet.h>
#include <sys/random.h>

#include <cerrno>
#include <cstring>

namespace lineloc::tools::ui {

namespace fs = std::filesystem;

bool is_ip_address(const std::string& address) {
  in_addr v4{};
  in6_addr v6{};
  return inet_pton(AF_INET, address.c_str(), &v4) == 1 || inet_pton(AF_INET6, address.c_str(), &v6) == 1;
}

bool is_loopback_address(const std::string& address) {
  in_addr v4{};
  if (inet_pton(AF_INET, address.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  if (inet_pton(AF_INET6, address.c_str(), &v6) == 1) return IN6_IS_ADDR_LOOPBACK(&v6);
  return false;
}

Status check_token(const std::string& token) {
  if (token.size() < 16 || token.size() > 128)
    return Error{"--token must be 16..128 characters, got " + std::to_string(token.size())};
  for (const char c : token) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '~' || c == '-';
    if (!ok) return Error{"--token may hold only letters, digits and . _ ~ - (it travels in a header)"};
  }
  return ok_status();
}

Result<UiConfig> validate_ui_options(const UiOptions& options, const fs::path& ui_dir,
                                     const std::string& socket_path, const std::string& random_token) {
  UiConfig config;
  if (options.port < 0 || options.port > 65535)
    return Error{"--port " + std::to_string(options.port) + ": must be 0..65535 (0: any free port)"};
  config.port = options.port;
  if (!is_ip_address(options.bind))
    return Error{"--bind " + options.bind + ": not a numeric IP address (e.g. 127.0.0.1, ::1 or 0.0.0.0)"};
  config.bind = options.bind;
  config.loopback = is_loopback_address(options.bind);
  config.read_only = options.read_only;
  if (!options.token.empty()) {
    if (Status s = check_token(options.token); !s) return s.error();
    config.token = options.token;
  } else if (!config.loopback) {
    config.token = random_token;
  }
  config.token_required = !config.token.empty();
  config.socket = socket_path;

  std::error_code ec;
  if (!fs::is_regular_file(ui_dir / "index.html", ec))
    return Error{"the browser UI's files are missing: no index.html in " + ui_dir.string()};
  config.ui_dir = fs::canonical(ui_dir, ec);
  if (ec) return Error{ui_dir.string() + ": " + ec.message()};

  if (!options.map_file.empty()) {
    const fs::path map = fs::absolute(options.map_file, ec);
    if (ec) return Error{"--map " + options.map_file + ": " + ec.message()};
    if (fs::exists(map, ec) && !fs::is_regular_file(map, ec))
      return Error{"--map " + options.map_file + ": exists and is not a regular file"};
    if (!fs::is_directory(map.parent_path(), ec))
      return Error{"--map " + options.map_file + ": its folder " + map.parent_path().string() +
                   " does not exist"};
    config.map_file = map;
  }
  return config;
}

Result<std::string> make_random_token() {
  unsigned char bytes[16];
  std::size_t got = 0;
  while (got < sizeof bytes) {
    const ssize_t n = getrandom(bytes + got, sizeof bytes - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return Error{std::string("cannot make a random token: ") + std::strerror(errno)};
    got += static_cast<std::size_t>(n);
  }
  static const char* kHex = "0123456789abcdef";
  std::string token;
  for (const unsigned char b : bytes) {
    token += kHex[b >> 4];
    token += kHex[b & 15];
  }
  return token;
}

std::string server_url(const std::string& bind, int port) {
  const std::string host = bind.find(':') != std::string::npos ? "[" + bind + "]" : bind;
  return "http://" + host + ":" + std::to_string(port) + "/";
}

}  // namespace lineloc::tools::ui
