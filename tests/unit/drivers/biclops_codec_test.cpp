// The Biclops codec against byte vectors worked out from DESIGN.md §3 (checksum = -(sum of the other bytes),
// words big-endian, high word first), independently of the encoder under test.
#include <gtest/gtest.h>

#include <vector>

#include "drivers/biclops/command_parser.hpp"
#include "drivers/biclops/packet.hpp"
#include "drivers/biclops/reply_parser.hpp"
#include "drivers/biclops/units.hpp"

namespace lineloc::drivers::biclops {
namespace {

struct CommandVector {
  Opcode op;
  uint8_t address;
  Axis axis;
  std::vector<uint16_t> words;
  std::vector<uint8_t> bytes;
};

const std::vector<CommandVector>& command_vectors() {
  static const std::vector<CommandVector> v = {
      {Opcode::kNoOp, 0, Axis::kPan, {}, {0x00, 0x00, 0x00, 0x00}},
      {Opcode::kGetVersion, 0, Axis::kPan, {}, {0x00, 0x71, 0x00, 0x8F}},
      {Opcode::kSetMotorMode, 0, Axis::kTilt, {0x0001}, {0x00, 0x22, 0x01, 0xDC, 0x00, 0x01}},
      {Opcode::kSetProfileMode, 0, Axis::kPan, {0x0000}, {0x00, 0x60, 0x00, 0xA0, 0x00, 0x00}},
      {Opcode::kSetVelocity,
       0,
       Axis::kPan,
       {0x0003, 0x0000},
       {0x00, 0xEC, 0x00, 0x11, 0x00, 0x03, 0x00, 0x00}},
      {Opcode::kSetAcceleration,
       0,
       Axis::kTilt,
       {0x0000, 0x0312},
       {0x00, 0x5A, 0x01, 0x90, 0x00, 0x00, 0x03, 0x12}},
      {Opcode::kSetDeceleration,
       0,
       Axis::kTilt,
       {0x0000, 0x0312},
       {0x00, 0x59, 0x01, 0x91, 0x00, 0x00, 0x03, 0x12}},
      {Opcode::kSetPosition,
       0,
       Axis::kPan,
       {0xFFFF, 0xF060},
       {0x00, 0xA2, 0x00, 0x10, 0xFF, 0xFF, 0xF0, 0x60}},
      {Opcode::kResetEventStatus, 0, Axis::kTilt, {0xFF8E}, {0x00, 0x3E, 0x01, 0x34, 0xFF, 0x8E}},
      {Opcode::kMultiUpdate, 0, Axis::kPan, {0x0003}, {0x00, 0xA2, 0x00, 0x5B, 0x00, 0x03}},
      {Opcode::kUpdate, 0, Axis::kTilt, {}, {0x00, 0xE5, 0x01, 0x1A}},
      {Opcode::kGetEventStatus, 0, Axis::kTilt, {}, {0x00, 0xCE, 0x01, 0x31}},
      {Opcode::kGetActualPosition, 0, Axis::kPan, {}, {0x00, 0xC9, 0x00, 0x37}},
      {Opcode::kSetCaptureSource, 0, Axis::kTilt, {0x0001}, {0x00, 0x26, 0x01, 0xD8, 0x00, 0x01}},
      {Opcode::kGetCaptureValue, 0, Axis::kPan, {}, {0x00, 0xCA, 0x00, 0x36}},
      {Opcode::kGetSignalStatus, 0, Axis::kTilt, {}, {0x00, 0x5B, 0x01, 0xA4}},
      // Address 0x25 goes out masked to 5 bits (0x05).
      {Opcode::kAdjustActualPosition,
       0x25,
       Axis::kPan,
       {0xFFFE, 0x1DC0},
       {0x05, 0x2C, 0x00, 0xF5, 0xFF, 0xFE, 0x1D, 0xC0}},
      {Opcode::kSetActualPosition,
       0,
       Axis::kPan,
       {0x0000, 0x0000},
       {0x00, 0xB3, 0x00, 0x4D, 0x00, 0x00, 0x00, 0x00}},
      {Opcode::kReset, 0, Axis::kPan, {}, {0x00, 0xC7, 0x00, 0x39}},
      {Opcode::kSetJerk, 0, Axis::kPan, {0x0000, 0x0005}, {0x00, 0xE8, 0x00, 0x13, 0x00, 0x00, 0x00, 0x05}},
      {Opcode::kGetActivityStatus, 0, Axis::kTilt, {}, {0x00, 0x59, 0x01, 0xA6}},
      {Opcode::kSetAutoStopMode, 0, Axis::kPan, {0x0001}, {0x00, 0x2D, 0x00, 0xD2, 0x00, 0x01}},
  };
  return v;
}

std::vector<uint8_t> copy_bytes(std::span<const uint8_t> s) { return {s.begin(), s.end()}; }

TEST(BiclopsCodec, EncodesEveryOpcodeAsTheByteVector) {
  for (const CommandVector& c : command_vectors()) {
    const CommandPacket p = encode_command(c.address, c.axis, c.op, c.words);
    EXPECT_EQ(copy_bytes(p.view()), c.bytes) << to_string(c.op);
    EXPECT_TRUE(checksum_ok(p.view())) << to_string(c.op);
  }
}

TEST(BiclopsCodec, DeviceSideParserDecodesEveryVector) {
  for (const CommandVector& c : command_vectors()) {
    CommandParser parser;
    CommandParser::Step step = CommandParser::Step::kNeedMore;
    for (std::size_t i = 0; i < c.bytes.size(); ++i) {
      step = parser.push(c.bytes[i]);
      if (i + 1 < c.bytes.size()) {
        EXPECT_EQ(step, CommandParser::Step::kNeedMore) << to_string(c.op) << " byte " << i;
      }
    }
    ASSERT_EQ(step, CommandParser::Step::kCommand) << to_string(c.op);
    EXPECT_EQ(parser.command().opcode, static_cast<uint8_t>(c.op));
    EXPECT_EQ(parser.command().axis, static_cast<uint8_t>(c.axis));
    EXPECT_EQ(parser.command().address, c.address & 0x1F);
    ASSERT_EQ(parser.command().word_count, c.words.size());
    for (std::size_t w = 0; w < c.words.size(); ++w) EXPECT_EQ(parser.command().words[w], c.words[w]);
  }
}

TEST(BiclopsCodec, RefusesAWrongWordCount) {
  const std::array<uint16_t, 1> one{5};
  EXPECT_EQ(encode_command(0, Axis::kPan, Opcode::kSetPosition, one).size, 0);
  EXPECT_EQ(encode_command(0, Axis::kPan, Opcode::kGetEventStatus, one).size, 0);
}

TEST(BiclopsCodec, DeviceSideParserRejectsABadChecksumAndStaysFramed) {
  CommandParser parser;
  const std::vector<uint8_t> bad = {0x00, 0xA3, 0x00, 0x10, 0xFF, 0xFF, 0xF0, 0x60};  // checksum off by one
  for (std::size_t i = 0; i + 1 < bad.size(); ++i)
    EXPECT_EQ(parser.push(bad[i]), CommandParser::Step::kNeedMore);
  EXPECT_EQ(parser.push(bad.back()), CommandParser::Step::kBadChecksum);
  // The next packet parses: the whole bad packet was discarded, not re-scanned.
  for (uint8_t b : {0x00, 0xC9, 0x00}) EXPECT_EQ(parser.push(b), CommandParser::Step::kNeedMore);
  EXPECT_EQ(parser.push(0x37), CommandParser::Step::kCommand);
}

TEST(BiclopsCodec, ZerosCompleteAPartialPacket) {
  // What the host's resync relies on: half a SetPosition, then zeros, ends in an answer within 8 bytes.
  CommandParser parser;
  for (uint8_t b : {0x00, 0xA2, 0x00, 0x10, 0xFF}) parser.push(b);
  int zeros = 0;
  CommandParser::Step step = CommandParser::Step::kNeedMore;
  while (step == CommandParser::Step::kNeedMore && zeros < 16) {
    step = parser.push(0x00);
    ++zeros;
  }
  EXPECT_EQ(zeros, 3);
  EXPECT_EQ(step, CommandParser::Step::kBadChecksum);
}

// Reply vectors: GetActualPosition = -4000, GetEventStatus = 0x0009, GetVersion = 0x00020A01.
const std::vector<uint8_t> kPositionReply = {0x00, 0xB2, 0xFF, 0xFF, 0xF0, 0x60};
const std::vector<uint8_t> kEventReply = {0x00, 0xF7, 0x00, 0x09};
const std::vector<uint8_t> kVersionReply = {0x00, 0xF3, 0x00, 0x02, 0x0A, 0x01};

Reply parse_all(ReplyParser& parser, const std::vector<uint8_t>& bytes, int* replies) {
  Reply last;
  for (uint8_t b : bytes)
    if (parser.push(b) == ReplyParser::Step::kReply) {
      last = parser.reply();
      ++*replies;
    }
  return last;
}

TEST(BiclopsCodec, ParsesRepliesWithTheExpectedWordCounts) {
  EXPECT_EQ(reply_data_words(Opcode::kGetActualPosition), 2);
  EXPECT_EQ(reply_data_words(Opcode::kGetCaptureValue), 2);
  EXPECT_EQ(reply_data_words(Opcode::kGetVersion), 2);
  EXPECT_EQ(reply_data_words(Opcode::kGetEventStatus), 1);
  EXPECT_EQ(reply_data_words(Opcode::kGetSignalStatus), 1);
  EXPECT_EQ(reply_data_words(Opcode::kGetActivityStatus), 1);
  EXPECT_EQ(reply_data_words(Opcode::kSetPosition), 0);
  EXPECT_EQ(reply_data_words(Opcode::kReset), -1);
  ReplyParser parser;
  int n = 0;
  parser.expect(2);
  EXPECT_EQ(parse_all(parser, kPositionReply, &n).value32(), -4000);
  parser.expect(1);
  EXPECT_EQ(parse_all(parser, kEventReply, &n).value16(), 0x0009);
  parser.expect(2);
  EXPECT_EQ(static_cast<uint32_t>(parse_all(parser, kVersionReply, &n).value32()), 0x00020A01u);
  parser.expect(0);
  EXPECT_EQ(parse_all(parser, {0x00, 0x00}, &n).status, status::kOk);
  EXPECT_EQ(n, 4);
  EXPECT_EQ(copy_bytes(encode_reply(status::kOk, std::array<uint16_t, 2>{0xFFFF, 0xF060}).view()),
            kPositionReply);
}

TEST(BiclopsCodec, AnErrorReplyIsTheHeaderAlone) {
  ReplyParser parser;
  parser.expect(2);
  int n = 0;
  const Reply r = parse_all(parser, {0x09, 0xF7}, &n);
  EXPECT_EQ(n, 1);
  EXPECT_EQ(r.status, status::kBadChecksum);
  EXPECT_EQ(r.word_count, 0);
}

TEST(BiclopsCodec, WrongChecksumIsNoReply) {
  ReplyParser parser;
  parser.expect(2);
  int n = 0;
  parse_all(parser, {0x00, 0xB3, 0xFF, 0xFF, 0xF0, 0x60}, &n);
  EXPECT_EQ(n, 0);
  EXPECT_GT(parser.bytes_discarded(), 0u);
}

TEST(BiclopsCodec, ShortReplyWaitsAndCompletesLater) {
  ReplyParser parser;
  parser.expect(2);
  int n = 0;
  parse_all(parser, {0x00, 0xB2, 0xFF}, &n);
  EXPECT_EQ(n, 0);
  EXPECT_EQ(parser.buffered(), 3u);
  EXPECT_EQ(parse_all(parser, {0xFF, 0xF0, 0x60}, &n).value32(), -4000);
  EXPECT_EQ(n, 1);
  // A new request forgets a reply that never completed.
  parse_all(parser, {0x00, 0xB2}, &n);
  parser.expect(1);
  EXPECT_EQ(parse_all(parser, kEventReply, &n).value16(), 0x0009);
}

TEST(BiclopsCodec, GarbageBetweenRepliesIsSkipped) {
  ReplyParser parser;
  parser.expect(2);
  std::vector<uint8_t> stream = {0x13, 0x37, 0xFE};
  stream.insert(stream.end(), kPositionReply.begin(), kPositionReply.end());
  stream.insert(stream.end(), {0x55, 0xAA, 0x01});
  stream.insert(stream.end(), kVersionReply.begin(), kVersionReply.end());
  int n = 0;
  std::vector<int32_t> values;
  for (uint8_t b : stream)
    if (parser.push(b) == ReplyParser::Step::kReply) {
      values.push_back(parser.reply().value32());
      ++n;
    }
  ASSERT_EQ(values.size(), 2u);
  EXPECT_EQ(values[0], -4000);
  EXPECT_EQ(values[1], 0x00020A01);
  EXPECT_EQ(parser.bytes_discarded(), 6u);
}

TEST(BiclopsCodec, DegreesAndCounts) {
  EXPECT_EQ(deg_to_counts(360), 12000);
  EXPECT_EQ(deg_to_counts(-90), -3000);
  EXPECT_EQ(deg_to_counts(0.03), 1);
  EXPECT_NEAR(counts_to_deg(1000), 30.0, 1e-12);
  EXPECT_NEAR(register_to_counts_per_s(velocity_register(90)), 3000, 0.1);
  EXPECT_NEAR(register_to_counts_per_s2(acceleration_register(360)), 12000, 20);
  SoftLimits l;
  EXPECT_TRUE(l.contains(Axis::kPan, 180));
  EXPECT_FALSE(l.contains(Axis::kPan, 180.01));
  EXPECT_TRUE(l.contains(Axis::kTilt, -60));
  EXPECT_FALSE(l.contains(Axis::kTilt, 61));
  EXPECT_FALSE(l.contains(Axis::kTilt, std::numeric_limits<double>::quiet_NaN()));
}

}  // namespace
}  // namespace lineloc::drivers::biclops
