#include "tools/ui/daemon_commands.hpp"

#include <variant>

#include "tools/socket_client.hpp"

namespace lineloc::tools::ui {

CommandOutcome forward_to_daemon(const std::string& socket_path, const protocol::Request& request) {
  constexpr int kReplyTimeoutMs = 5000;
  auto client = SocketClient::connect(socket_path);
  if (!client) return {502, client.error().message};
  if (Status s = client->send(request); !s) return {502, s.error().message};
  if (Status s = client->send(protocol::StatusRequest{}); !s) return {502, s.error().message};
  for (;;) {
    std::string raw;
    auto line = client->read_line(kReplyTimeoutMs);
    if (!line) return {502, line.error().message};
    auto message = protocol::parse_server_line(*line);
    if (!message) continue;  // a line of a newer protocol minor this build cannot read: not the reply
    if (const auto* e = std::get_if<protocol::ErrorMessage>(&*message))
      return {422, "linelocd refused: " + e->message};
    if (std::holds_alternative<protocol::StatusMessage>(*message)) return {200, ""};
  }
}

}  // namespace lineloc::tools::ui
