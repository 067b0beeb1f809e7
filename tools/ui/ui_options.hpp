// `lineloc ui` options (issue 6 contract): what the command line gives, validated in one place into the
// configuration the server runs with. Pure apart from the checks on the --map file's folder and ui/.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/common/result.hpp"

namespace lineloc::tools::ui {

inline constexpr int kDefaultPort = 8321;
inline constexpr const char* kDefaultBind = "127.0.0.1";

struct UiOptions {
  std::string map_file;  // empty: no map is served (GET 404, PUT 409)
  std::string socket;    // empty: $LINELOC_SOCKET, else the default socket
  std::string bind = kDefaultBind;
  int port = kDefaultPort;  // 0: any free port (the banner says which)
  bool read_only = false;
  std::string token;  // empty: a random one when the bind address is not loopback
};

struct UiConfig {
  std::optional<std::filesystem::path> map_file;  // absolute
  std::string socket;
  std::string bind;
  int port = kDefaultPort;
  bool loopback = true;  // the bind address is 127.0.0.0/8 or ::1
  bool read_only = false;
  bool token_required = false;  // not loopback, or --token given
  std::string token;
  std::filesystem::path ui_dir;  // canonical
};

// True for 127.0.0.0/8 and ::1; false for anything else, including names and 0.0.0.0.
bool is_loopback_address(const std::string& address);
// True for a numeric IPv4 or IPv6 address.
bool is_ip_address(const std::string& address);

// Tokens travel in a header: 16..128 characters of [A-Za-z0-9._~-].
Status check_token(const std::string& token);

// `random_token` is used when a token is needed and --token was not given (so the check stays pure).
Result<UiConfig> validate_ui_options(const UiOptions& options, const std::filesystem::path& ui_dir,
                                     const std::string& socket_path, const std::string& random_token);

// 128 random bits from the kernel (getrandom), as 32 hex digits.
Result<std::string> make_random_token();

// "http://127.0.0.1:8321/", "http://[::1]:8321/".
std::string server_url(const std::string& bind, int port);

}  // namespace lineloc::tools::ui
