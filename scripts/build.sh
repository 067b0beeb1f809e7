#!/usr/bin/env bash
# Configures and builds lineloc into build/ (Release with debug info, warnings as errors).
# Usage: scripts/build.sh [ninja targets...]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
# ccache, when installed, makes rebuilds in several checkouts cheap; nothing depends on it.
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# Prefix /usr: the .deb's layout (scripts/package.sh packs this tree without recompiling; the installed data
# folder is compiled in). Binaries run from here still find config/ in this checkout.
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLINELOC_WERROR=ON \
  -DCMAKE_INSTALL_PREFIX=/usr "${launcher[@]}" >/dev/null
ninja -C "$root/build" -j"$(nproc)" "$@"
