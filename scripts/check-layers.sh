#!/usr/bin/env bash
# The layer rule of DESIGN.md §1: core/ is pure (no threads, devices, sockets, logging or outer layers),
# sim/ depends on core only, drivers/ never on daemon/ or tools/.
set -euo pipefail
cd "$(dirname "$0")/.."
fail=0
check() {  # folder, forbidden-include regex, reason
  local hits
  hits=$(grep -rnE "#include *[<\"]($2)" "$1" 2>/dev/null || true)
  if [ -n "$hits" ]; then
    echo "layer rule: $1 must not include $3:"; echo "$hits"; fail=1
  fi
}
check core 'thread>|mutex>|condition_variable>|future>|chrono>|termios\.h|linux/can\.h|dc1394/|libusb|sys/socket\.h|spdlog/|drivers/|daemon/|sim/|tools/' \
  'threads, clocks, devices, sockets, logging or outer layers'
check sim 'drivers/|daemon/|tools/|thread>|spdlog/' 'drivers, daemon, tools, threads or logging'
[ -d drivers ] && check drivers 'daemon/|tools/' 'daemon or tools'
check tools 'daemon/' 'the daemon (clients speak the socket protocol through core/protocol)'
[ $fail -eq 0 ] && echo "layer rule: ok"
exit $fail
