// libFuzzer target for the socket protocol's request path: the bytes a client sends go through the
// LineSplitter (whole, and again in small chunks: both must give the same lines and overlong reports) and
// each line through parse_request. Checks: no crash or UB; a request that parses encodes (encode_request)
// to a line that parses to the same request; an error message encodes to one valid ERROR line that
// parse_server_line reads back.
// Input: byte 0 chooses the line limit ((b % 64 + 1) * 16 bytes, so the overlong path is reached within
// -max_len) and the chunk size (b / 64 + 1); the rest is the stream.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "core/protocol/codec.hpp"
#include "core/protocol/line_splitter.hpp"

using namespace lineloc::protocol;

namespace {

struct Events {
  std::vector<std::string> items;  // lines, and "\x01overlong" markers
};

void split(LineSplitter& splitter, std::string_view bytes, Events& out) {
  splitter.feed(
      bytes, [&](std::string_view line) { out.items.emplace_back(line); },
      [&] { out.items.emplace_back("\x01overlong"); });
}

bool same_request(const Request& a, const Request& b) {
  if (a.index() != b.index()) return false;
  if (const auto* w = std::get_if<WatchRequest>(&a)) return w->enable == std::get<WatchRequest>(b).enable;
  if (const auto* s = std::get_if<SetPoseRequest>(&a)) {
    const auto& t = std::get<SetPoseRequest>(b);
    return s->x == t.x && s->y == t.y && s->theta == t.theta && s->sigma_xy == t.sigma_xy &&
           (!s->theta || s->sigma_theta == t.sigma_theta);
  }
  return true;
}

void check_line(std::string_view line) {
  auto parsed = parse_request(line);
  if (parsed.ok()) {
    const std::string again = encode_request(*parsed);
    if (again.empty() || again.back() != '\n') std::abort();
    auto reparsed = parse_request(std::string_view(again).substr(0, again.size() - 1));
    if (!reparsed.ok() || !same_request(*parsed, *reparsed)) std::abort();
    return;
  }
  if (parsed.error().message.empty()) std::abort();
  const std::string error_line = encode(ErrorMessage{parsed.error().message});
  if (error_line.find('\n') != error_line.size() - 1) std::abort();
  auto back = parse_server_line(error_line);
  if (!back.ok() || !std::holds_alternative<ErrorMessage>(*back)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::size_t max_line = (data[0] % 64 + 1) * 16;
  const std::size_t chunk = data[0] / 64 + 1;
  const std::string_view stream(reinterpret_cast<const char*>(data + 1), size - 1);

  LineSplitter whole(max_line), pieces(max_line);
  Events a, b;
  split(whole, stream, a);
  for (std::size_t i = 0; i < stream.size(); i += chunk) split(pieces, stream.substr(i, chunk), b);
  if (a.items != b.items || whole.finish() != pieces.finish()) std::abort();
  for (const std::string& item : a.items) {
    if (item.size() > max_line) std::abort();
    if (item != "\x01overlong") check_line(item);
  }
  return 0;
}
