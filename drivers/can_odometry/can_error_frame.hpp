// SocketCAN error frames (CAN_ERR_FLAG, <linux/can/error.h>) reduced to what the driver's health needs.
// Pure, allocation-free.
#pragma once

#include <linux/can.h>

#include <cstdint>

namespace lineloc::drivers {

// The error classes the driver subscribes to with CAN_RAW_ERR_FILTER. Bus errors (CAN_ERR_BUSERROR) are
// left out on purpose: a disturbed bus raises one per bad bit and would flood the socket.
uint32_t can_error_subscription_mask();

struct CanErrorInfo {
  bool bus_off = false;             // the controller left the bus (too many errors): no traffic until restart
  bool restarted = false;           // the controller came back after bus-off
  bool controller_problem = false;  // warning/passive levels, RX/TX overflow
  bool error_active = false;        // the controller is back to error-active (problems are over)
  bool rx_overflow = false;         // the controller dropped frames
  bool other = false;               // tx timeout, lost arbitration, protocol, transceiver, no ack
};

// `frame` must carry CAN_ERR_FLAG.
CanErrorInfo decode_error_frame(const can_frame& frame);

// An error frame as the kernel builds it (class bits in the id, controller detail in data[1]), for the
// simulated bus and tests.
can_frame make_error_frame(uint32_t error_class, uint8_t controller_detail = 0);

}  // namespace lineloc::drivers
