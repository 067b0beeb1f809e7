#include "drivers/biclops/protocol.hpp"

namespace lineloc::drivers::biclops {

int command_data_words(uint8_t opcode) {
  switch (static_cast<Opcode>(opcode)) {
    case Opcode::kSetPosition:
    case Opcode::kSetVelocity:
    case Opcode::kSetJerk:
    case Opcode::kSetAcceleration:
    case Opcode::kSetDeceleration:
    case Opcode::kSetActualPosition:
    case Opcode::kAdjustActualPosition:
      return 2;
    case Opcode::kResetEventStatus:
    case Opcode::kMultiUpdate:
    case Opcode::kSetProfileMode:
    case Opcode::kSetAutoStopMode:
    case Opcode::kSetCaptureSource:
    case Opcode::kSetMotorMode:
      return 1;
    case Opcode::kNoOp:
    case Opcode::kUpdate:
    case Opcode::kGetEventStatus:
    case Opcode::kGetCaptureValue:
    case Opcode::kGetActualPosition:
    case Opcode::kReset:
    case Opcode::kGetVersion:
    case Opcode::kGetSignalStatus:
    case Opcode::kGetActivityStatus:
      return 0;
  }
  return -1;
}

int reply_data_words(Opcode opcode) {
  switch (opcode) {
    case Opcode::kGetEventStatus:
    case Opcode::kGetSignalStatus:
    case Opcode::kGetActivityStatus:
      return 1;
    case Opcode::kGetActualPosition:
    case Opcode::kGetCaptureValue:
    case Opcode::kGetVersion:
      return 2;
    case Opcode::kReset:
      return -1;
    default:
      return 0;
  }
}

const char* to_string(Opcode opcode) {
  switch (opcode) {
    case Opcode::kNoOp:
      return "NoOp";
    case Opcode::kSetPosition:
      return "SetPosition";
    case Opcode::kSetVelocity:
      return "SetVelocity";
    case Opcode::kSetJerk:
      return "SetJerk";
    case Opcode::kUpdate:
      return "Update";
    case Opcode::kGetEventStatus:
      return "GetEventStatus";
    case Opcode::kResetEventStatus:
      return "ResetEventStatus";
    case Opcode::kGetCaptureValue:
      return "GetCaptureValue";
    case Opcode::kGetActualPosition:
      return "GetActualPosition";
    case Opcode::kReset:
      return "Reset";
    case Opcode::kSetActualPosition:
      return "SetActualPosition";
    case Opcode::kMultiUpdate:
      return "MultiUpdate";
    case Opcode::kGetVersion:
      return "GetVersion";
    case Opcode::kSetAcceleration:
      return "SetAcceleration";
    case Opcode::kSetDeceleration:
      return "SetDeceleration";
    case Opcode::kSetProfileMode:
      return "SetProfileMode";
    case Opcode::kGetSignalStatus:
      return "GetSignalStatus";
    case Opcode::kGetActivityStatus:
      return "GetActivityStatus";
    case Opcode::kSetAutoStopMode:
      return "SetAutoStopMode";
    case Opcode::kSetCaptureSource:
      return "SetCaptureSource";
    case Opcode::kSetMotorMode:
      return "SetMotorMode";
    case Opcode::kAdjustActualPosition:
      return "AdjustActualPosition";
  }
  return "unknown";
}

}  // namespace lineloc::drivers::biclops
