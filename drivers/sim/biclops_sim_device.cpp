#include "drivers/sim/biclops_sim_device.hpp"

namespace lineloc::drivers::sim {

using biclops::Opcode;
using biclops::ReplyPacket;

namespace {

ReplyPacket ok_reply() { return biclops::encode_reply(biclops::status::kOk); }

ReplyPacket word_reply(uint16_t w) {
  const std::array<uint16_t, 1> words{w};
  return biclops::encode_reply(biclops::status::kOk, words);
}

ReplyPacket long_reply(int32_t v) {
  const std::array<uint16_t, 2> words = biclops::split32(v);
  return biclops::encode_reply(biclops::status::kOk, words);
}

}  // namespace

BiclopsSimDevice::BiclopsSimDevice(const SimHeadSpec& spec)
    : spec_(spec), axes_{BiclopsSimAxis(spec.pan), BiclopsSimAxis(spec.tilt)} {}

bool BiclopsSimDevice::receive(uint8_t byte, ReplyPacket* reply) {
  switch (parser_.push(byte)) {
    case biclops::CommandParser::Step::kNeedMore:
      return false;
    case biclops::CommandParser::Step::kBadChecksum:
      ++checksum_errors_;
      *reply = biclops::encode_reply(biclops::status::kBadChecksum);
      return true;
    case biclops::CommandParser::Step::kCommand:
      break;
  }
  ++commands_;
  const biclops::Command& c = parser_.command();
  if (c.opcode == static_cast<uint8_t>(Opcode::kReset)) {
    // No reply. Power-on state again: the head stays where it is, its encoders read 0 there.
    SimHeadSpec now = spec_;
    now.pan.start_true_deg = axes_[0].true_deg();
    now.tilt.start_true_deg = axes_[1].true_deg();
    axes_ = {BiclopsSimAxis(now.pan), BiclopsSimAxis(now.tilt)};
    return false;
  }
  *reply = execute(c);
  return true;
}

ReplyPacket BiclopsSimDevice::execute(const biclops::Command& c) {
  if (biclops::command_data_words(c.opcode) < 0)
    return biclops::encode_reply(biclops::status::kInvalidInstruction);
  if (c.axis >= biclops::kAxisCount) return biclops::encode_reply(biclops::status::kInvalidAxis);
  BiclopsSimAxis& axis = axes_[c.axis];
  switch (static_cast<Opcode>(c.opcode)) {
    case Opcode::kSetPosition:
      axis.set_position(c.value32());
      break;
    case Opcode::kSetVelocity:
      axis.set_velocity(c.value32());
      break;
    case Opcode::kSetAcceleration:
      axis.set_acceleration(c.value32());
      break;
    case Opcode::kSetDeceleration:
      axis.set_deceleration(c.value32());
      break;
    case Opcode::kUpdate:
      axis.update();
      break;
    case Opcode::kMultiUpdate:
      for (int a = 0; a < biclops::kAxisCount; ++a)
        if (c.words[0] & (1u << a)) axes_[a].update();
      break;
    case Opcode::kGetEventStatus:
      return word_reply(axis.event_status());
    case Opcode::kResetEventStatus:
      axis.reset_event_status(c.words[0]);
      break;
    case Opcode::kGetCaptureValue:
      return long_reply(axis.read_capture());
    case Opcode::kGetActualPosition:
      return long_reply(axis.actual());
    case Opcode::kSetActualPosition:
      axis.set_actual(c.value32());
      break;
    case Opcode::kAdjustActualPosition:
      axis.adjust_actual(c.value32());
      break;
    case Opcode::kGetVersion:
      return long_reply(static_cast<int32_t>(spec_.version));
    case Opcode::kGetSignalStatus:
      return word_reply(axis.signal_status());
    case Opcode::kGetActivityStatus:
      return word_reply(axis.activity_status());
    case Opcode::kSetCaptureSource:
      axis.set_capture_source(c.words[0]);
      break;
    case Opcode::kSetMotorMode:
      axis.set_motor_on(c.words[0] != 0);
      break;
    case Opcode::kNoOp:
    case Opcode::kSetJerk:          // S-curve profiles are not simulated
    case Opcode::kSetProfileMode:   // trapezoidal only
    case Opcode::kSetAutoStopMode:  // limit switches always stop the axis here
    case Opcode::kReset:
      break;
  }
  return ok_reply();
}

void BiclopsSimDevice::step(double dt) {
  // Servo-cycle sized steps, however late the caller is: the profile and the capture latch stay exact.
  constexpr double kMaxStep = 0.001;
  for (; dt > 0; dt -= kMaxStep)
    for (BiclopsSimAxis& a : axes_) a.step(dt < kMaxStep ? dt : kMaxStep);
}

}  // namespace lineloc::drivers::sim
