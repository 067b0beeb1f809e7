#include "drivers/can_odometry/can_error_frame.hpp"

#include <linux/can/error.h>

namespace lineloc::drivers {

uint32_t can_error_subscription_mask() {
  return CAN_ERR_BUSOFF | CAN_ERR_RESTARTED | CAN_ERR_CRTL | CAN_ERR_TX_TIMEOUT | CAN_ERR_TRX;
}

CanErrorInfo decode_error_frame(const can_frame& frame) {
  const uint32_t cls = frame.can_id & CAN_ERR_MASK;
  // The detail bytes are only meaningful when the kernel sent a full error frame.
  const uint8_t controller = frame.len > 1 ? frame.data[1] : 0;
  CanErrorInfo info;
  info.bus_off = (cls & CAN_ERR_BUSOFF) != 0;
  info.restarted = (cls & CAN_ERR_RESTARTED) != 0;
  if ((cls & CAN_ERR_CRTL) != 0) {
    info.error_active = (controller & CAN_ERR_CRTL_ACTIVE) != 0;
    info.rx_overflow = (controller & CAN_ERR_CRTL_RX_OVERFLOW) != 0;
    info.controller_problem = (controller & ~CAN_ERR_CRTL_ACTIVE) != 0 || controller == CAN_ERR_CRTL_UNSPEC;
  }
  info.other = (cls & (CAN_ERR_TX_TIMEOUT | CAN_ERR_LOSTARB | CAN_ERR_PROT | CAN_ERR_TRX | CAN_ERR_ACK |
                       CAN_ERR_BUSERROR)) != 0;
  return info;
}

can_frame make_error_frame(uint32_t error_class, uint8_t controller_detail) {
  can_frame frame{};
  frame.can_id = CAN_ERR_FLAG | (error_class & CAN_ERR_MASK);
  frame.len = CAN_ERR_DLC;
  frame.data[1] = controller_detail;
  return frame;
}

}  // namespace lineloc::drivers
