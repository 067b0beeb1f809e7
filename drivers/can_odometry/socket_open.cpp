// Opening the two kinds of CAN channel. SocketCAN is Linux-only and may be missing from the kernel (no
// AF_CAN, as on the CI machines): that is reported as an error, never a crash.
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "drivers/can_odometry/can_channel.hpp"
#include "drivers/can_odometry/can_error_frame.hpp"

namespace lineloc::drivers {
namespace {

std::string errno_text(int err) { return std::strerror(err); }

can_filter filter_for(uint32_t id) {
  // Match the id exactly, the frame format (standard/extended) and no remote frames.
  const bool extended = (id & CAN_EFF_FLAG) != 0;
  return {id, CAN_EFF_FLAG | CAN_RTR_FLAG | (extended ? CAN_EFF_MASK : CAN_SFF_MASK)};
}

}  // namespace

Result<int> open_socketcan(const std::string& interface, const uint32_t* ids, std::size_t id_count) {
  if (interface.empty() || interface.size() >= IFNAMSIZ) {
    return Error{"CAN interface '" + interface + "': the name must be 1.." + std::to_string(IFNAMSIZ - 1) +
                 " characters"};
  }
  const int fd = socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    const int err = errno;
    if (err == EAFNOSUPPORT || err == EPROTONOSUPPORT) {
      return Error{"CAN interface '" + interface +
                   "': SocketCAN is not available (this kernel has no AF_CAN/can_raw support); use "
                   "unix:PATH for a simulated bus"};
    }
    return Error{"CAN interface '" + interface + "': socket(PF_CAN): " + errno_text(err)};
  }
  auto fail = [&](const std::string& what) -> Result<int> {
    const int err = errno;
    ::close(fd);
    return Error{"CAN interface '" + interface + "': " + what + ": " + errno_text(err)};
  };
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, interface.c_str(), interface.size() + 1);
  if (ioctl(fd, SIOCGIFINDEX, &ifr) < 0) return fail("no such interface");
  const int index = ifr.ifr_ifindex;
  if (ioctl(fd, SIOCGIFFLAGS, &ifr) == 0 && (ifr.ifr_flags & IFF_UP) == 0) {
    errno = ENETDOWN;
    return fail("the interface is down (ip link set " + interface + " up)");
  }
  std::vector<can_filter> filters;
  for (std::size_t i = 0; i < id_count; ++i) filters.push_back(filter_for(ids[i]));
  if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
                 static_cast<socklen_t>(filters.size() * sizeof(can_filter))) < 0) {
    return fail("setting the receive filters");
  }
  const can_err_mask_t mask = can_error_subscription_mask();
  if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &mask, sizeof mask) < 0) {
    return fail("subscribing to error frames");
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = index;
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) return fail("bind");
  return fd;
}

Result<int> connect_seqpacket(const std::string& path) {
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (path.empty() || path.size() >= sizeof addr.sun_path) {
    return Error{"unix:" + path + ": the socket path must be 1.." + std::to_string(sizeof addr.sun_path - 1) +
                 " characters"};
  }
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  const int fd = socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
  if (fd < 0) return Error{"unix:" + path + ": socket: " + errno_text(errno)};
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
    const int err = errno;
    ::close(fd);
    return Error{"unix:" + path + ": connect: " + errno_text(err)};
  }
  return fd;
}

}  // namespace lineloc::drivers
