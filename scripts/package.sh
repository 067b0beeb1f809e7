#!/usr/bin/env bash
# Builds the lineloc .deb from a build tree and checks it in a scratch root: the file list and the control
# files, the user and folders its sysusers and tmpfiles snippets make, `systemd-analyze verify` on the units
# against the package's own binaries, and the hardening score (<= 2.0, else this fails).
# Usage: scripts/package.sh [BUILD_DIR]   (default build/, configured and built as scripts/build.sh does)
# Prints the package's path on its last line.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(realpath -m "${1:-$root/build}")"
max_exposure=2.0

fail() {
  echo "package: FAIL: $*" >&2
  exit 1
}

bash "$root/scripts/install-deps.sh"
# The package installs into /usr, and the binaries must be compiled for that prefix (the installed data
# folder is compiled in): the cache keeps it, so later builds of this tree keep it too.
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_INSTALL_PREFIX=/usr "${launcher[@]}" >/dev/null
targets=(lineloc)
ninja -C "$build" -t targets all | grep '^linelocd:' >/dev/null && targets+=(linelocd)
nice -n 19 ninja -C "$build" -j"$(nproc)" "${targets[@]}"
(cd "$build" && cpack -G DEB >/dev/null) || fail "cpack failed (see $build/_CPack_Packages)"
version="$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt")"
deb="$build/lineloc_${version}_$(dpkg --print-architecture).deb"
[ -f "$deb" ] || fail "cpack wrote no $deb"

scratch="$(mktemp -d /tmp/lineloc-package.XXXXXX)"
trap 'rm -rf "$scratch"' EXIT
dpkg-deb -x "$deb" "$scratch"
dpkg-deb -e "$deb" "$scratch/DEBIAN"

echo "== files"
dpkg-deb -c "$deb" | awk '{print $1, $2, $NF}' | sed 's| \./| /|'
expected=(
  usr/bin/lineloc
  lib/systemd/system/linelocd.service lib/systemd/system/linelocd.socket
  usr/lib/sysusers.d/lineloc.conf usr/lib/tmpfiles.d/lineloc.conf usr/lib/modules-load.d/lineloc.conf
  usr/share/lineloc/maps/campus.yaml usr/share/lineloc/cameras/xb3_sim.yaml
  usr/share/lineloc/classifier/camvid.yaml usr/share/lineloc/classifier/README.md
  usr/share/lineloc/ui/index.html
  usr/share/doc/lineloc/README.md
)
[[ " ${targets[*]} " == *" linelocd "* ]] && expected+=(usr/bin/linelocd)
for profile in hardware sim replay; do
  [ -f "$root/config/$profile.yaml" ] && expected+=("usr/share/lineloc/$profile.yaml")
done
[ -f "$root/config/hardware.yaml" ] && expected+=(etc/lineloc/linelocd.yaml)
for f in "${expected[@]}"; do
  [ -f "$scratch/$f" ] || fail "/$f is not in the package"
done
# Nothing outside the folders a package of this kind owns files in.
stray="$(dpkg-deb -c "$deb" | awk '{print $NF}' | grep -v '/$' |
  grep -Ev '^\./(usr/(bin|lib/(sysusers|tmpfiles|modules-load)\.d|share/(lineloc|doc/lineloc))|lib/systemd/system|etc/lineloc)/' || true)"
[ -z "$stray" ] || fail "unexpected files: $stray"
# The data folder compiled into the binaries (tools/default_paths.hpp) must be the installed one.
grep -Eq 'LINELOC_INSTALLED_DATA=[\\"]+/usr/share/lineloc[\\"]' "$build/compile_commands.json" ||
  fail "$build was not configured for /usr/share/lineloc (LINELOC_INSTALLED_DATA)"


# The packaged lineloc runs its main job on the packaged data alone (LINELOC_DATA_DIR points it there).
LINELOC_DATA_DIR="$scratch/usr/share/lineloc" "$scratch/usr/bin/lineloc" demo --scans 2 --out "$scratch/demo" \
  >"$scratch/demo.log" 2>&1 || fail "lineloc demo on the packaged data: $(cat "$scratch/demo.log")"
grep 'ATE RMSE' "$scratch/demo.log" | head -1

echo "== control"
cat "$scratch/DEBIAN/control"
depends="$(sed -n 's/^Depends: //p' "$scratch/DEBIAN/control")"
for lib in systemd libopencv-core libyaml-cpp libdc1394 libusb-1.0 libcpp-httplib; do
  [[ "$depends" == *"$lib"* ]] || fail "Depends lacks $lib: $depends"
done
for script in postinst prerm postrm; do
  [ -x "$scratch/DEBIAN/$script" ] || fail "no executable $script"
  sh -n "$scratch/DEBIAN/$script" || fail "$script: syntax error"
done
if [ -f "$root/config/hardware.yaml" ]; then
  grep -qx /etc/lineloc/linelocd.yaml "$scratch/DEBIAN/conffiles" || fail "/etc/lineloc/linelocd.yaml is no conffile"
fi
if [ -f "$scratch/DEBIAN/conffiles" ]; then
  echo "conffiles: $(tr '\n' ' ' <"$scratch/DEBIAN/conffiles")"
else
  echo "conffiles: none (no config/hardware.yaml yet)"
fi

echo "== sysusers and tmpfiles in the scratch root"
# Debian's base users and groups (dialout, video) as a real system has them; passwd and group only, no
# shadow files.
mkdir -p "$scratch/etc"
cp /etc/passwd /etc/group "$scratch/etc/"
systemd-sysusers --root="$scratch" "$scratch/usr/lib/sysusers.d/lineloc.conf"
grep -q '^lineloc:x:[0-9]*:[0-9]*:.*:/var/lib/lineloc:/usr/sbin/nologin$' "$scratch/etc/passwd" ||
  fail "no system user lineloc: $(grep lineloc "$scratch/etc/passwd" || true)"
for group in dialout video; do
  grep -Eq "^$group:x:[0-9]+:(.*,)?lineloc(,|$)" "$scratch/etc/group" || fail "lineloc is not in group $group"
done
grep -E '^(lineloc|dialout|video):' "$scratch/etc/passwd" "$scratch/etc/group" | sed "s|$scratch||"
systemd-tmpfiles --root="$scratch" --create "$scratch/usr/lib/tmpfiles.d/lineloc.conf"
uid="$(awk -F: '$1 == "lineloc" {print $3}' "$scratch/etc/passwd")"
for dir in run/lineloc var/lib/lineloc; do
  [ -d "$scratch/$dir" ] || fail "tmpfiles made no /$dir"
  [ "$(stat -c %u "$scratch/$dir")" = "$uid" ] || fail "/$dir is not owned by lineloc"
  stat -c "%A %U(%u) /$dir" "$scratch/$dir" | sed "s|$scratch||"
done

echo "== systemd-analyze verify"
# --root makes verify read the units and look up ExecStart= binaries in the scratch root. The targets and
# slices their default dependencies name (sysinit.target, sockets.target, system.slice...) come from this
# machine's systemd, as they would on the robot.
mkdir -p "$scratch/usr/lib/systemd/system"
cp /usr/lib/systemd/system/*.target /usr/lib/systemd/system/*.slice "$scratch/usr/lib/systemd/system/"
units=("$scratch/lib/systemd/system/linelocd.socket")
[ -f "$scratch/usr/bin/linelocd" ] && units+=("$scratch/lib/systemd/system/linelocd.service")
if ! out="$(systemd-analyze verify --root="$scratch" "${units[@]}" 2>&1)" || [ -n "$out" ]; then
  fail "systemd-analyze verify: $out"
fi
echo "ok: ${units[*]##*/}"

echo "== systemd-analyze security (threshold $max_exposure)"
# --threshold counts in tenths of the printed level.
threshold="$(awk -v t="$max_exposure" 'BEGIN {print int(t * 10 + 0.5)}')"
report="$(systemd-analyze security --offline=true --root="$scratch" --threshold="$threshold" \
  linelocd.service 2>&1)" || fail "exposure above $max_exposure: $(echo "$report" | grep -E '✗|Overall')"
echo "$report" | grep -E '✗|Overall'
echo "package: ok"
echo "$deb"
