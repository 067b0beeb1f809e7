#!/usr/bin/env bash
# Installs lineloc's build and test dependencies from Debian 12 packages. Idempotent: packages already
# present are left alone, so running it again costs one dpkg query.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config clang-format
  libeigen3-dev libopencv-dev libopencv-contrib-dev libyaml-cpp-dev libspdlog-dev libcli11-dev nlohmann-json3-dev
  libosmium2-dev libprotozero-dev zlib1g-dev libbz2-dev libexpat1-dev liblz4-dev libboost-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libdc1394-dev libusb-1.0-0-dev libsystemd-dev clang
  libcpp-httplib-dev  # lineloc ui (tools/ui/): the browser interface's HTTP server
  python3  # tests/integration: the socket clients (standard library only)
  chromium nodejs  # tests/e2e: the browser UI in headless chromium, driven by playwright-core from npm
  dpkg-dev file systemd  # scripts/package.sh: dpkg-shlibdeps (file finds the ELF files), systemd-analyze/sysusers/tmpfiles
)
# Debian's nodejs comes without npm (package npm); a nodejs from elsewhere (NodeSource) brings its own.
command -v npm >/dev/null || packages+=(npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
