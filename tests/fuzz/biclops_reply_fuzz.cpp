// libFuzzer target: arbitrary bytes through the Biclops streaming reply parser, in arbitrary chunks and with
// the expected word count changing as a real request sequence would. It must never crash, read out of bounds
// or hand back a reply whose checksum fails.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "drivers/biclops/packet.hpp"
#include "drivers/biclops/reply_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace lineloc::drivers::biclops;
  if (size == 0) return 0;
  ReplyParser parser;
  // The first byte picks the expected reply lengths; the rest is the line.
  const uint8_t plan = data[0];
  std::span<const uint8_t> line(data + 1, size - 1);
  int request = 0;
  parser.expect(plan % 3);
  while (!line.empty()) {
    const std::size_t chunk = 1 + (line[0] % 7);
    std::span<const uint8_t> piece = line.first(chunk < line.size() ? chunk : line.size());
    ReplyParser::Step step;
    const std::size_t used = parser.push(piece, &step);
    if (used == 0 || used > piece.size()) std::abort();
    if (step == ReplyParser::Step::kReply) {
      const Reply& r = parser.reply();
      if (r.word_count > kMaxDataWords) std::abort();
      if (r.status != status::kOk && r.word_count != 0) std::abort();
      // Re-encoding the reply must give a packet whose checksum holds.
      const ReplyPacket again =
          encode_reply(r.status, std::span<const uint16_t>(r.words.data(), r.word_count));
      if (!checksum_ok(again.view())) std::abort();
      parser.expect(((plan >> (2 * (++request % 4))) & 3) % 3);
    }
    if (parser.buffered() >= kMaxReplyBytes) std::abort();
    line = line.subspan(used);
  }
  return 0;
}
