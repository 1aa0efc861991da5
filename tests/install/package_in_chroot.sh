#!/usr/bin/env bash
# tests/install/package_in_chroot.sh DEB [ROOT]: the .deb on a Debian 12 that never built
# evocpg, as a new worker host gets it: a minimal bookworm in ROOT (made with debootstrap when
# missing; default /var/tmp/evocpg-chroot), `apt-get install ./evocpg_….deb` inside it, then
# a walk, and the smoke optimisation over two DDS workers. With the evocpg-dev .deb beside
# DEB, that too with build-essential, and the example objective and optimiser built against it alone. Needs root and Debian's archive, so
# it is run by hand before a release rather than by ctest (tests/install/ checks the same
# package in a clean prefix on every run).
set -euo pipefail
deb="$(readlink -f "$1")"
root="${2:-/var/tmp/evocpg-chroot}"
if [ ! -x "$root/usr/bin/apt-get" ]; then
  command -v debootstrap >/dev/null || apt-get install -y -qq debootstrap
  debootstrap --variant=minbase bookworm "$root" http://deb.debian.org/debian
fi
cp "$deb" "$root/tmp/"
mount -t proc proc "$root/proc"
trap 'umount "$root/proc"' EXIT
cp /etc/resolv.conf "$root/etc/resolv.conf"
chroot "$root" /bin/bash -euo pipefail -c "
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends /tmp/$(basename "$deb")
  evocpg --version
  evocpg eval /usr/share/evocpg/configs/paper/fig7-uz04.yaml walk.duration=2 | grep time_walked
  rm -rf /tmp/smoke
  evocpg run /usr/share/evocpg/configs/smoke.yaml --out /tmp/smoke
"
echo "the package alone runs a walk and DDS workers on a fresh Debian 12"

dev="$(dirname "$deb")/$(basename "$deb" | sed 's/^evocpg_/evocpg-dev_/')"
[ -f "$dev" ] || exit 0
cp "$dev" "$root/tmp/"
rm -rf "$root/tmp/sphere_objective" "$root/tmp/one_plus_lambda_es"
cp -r "$(dirname "${BASH_SOURCE[0]}")/../../examples/sphere_objective" \
  "$(dirname "${BASH_SOURCE[0]}")/../../examples/one_plus_lambda_es" "$root/tmp/"
chroot "$root" /bin/bash -euo pipefail -c "
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends build-essential \
    /tmp/$(basename "$dev")
  rm -rf /tmp/sphere-build
  cmake -S /tmp/sphere_objective -B /tmp/sphere-build -DCMAKE_BUILD_TYPE=Release
  cmake --build /tmp/sphere-build -j2
  /tmp/sphere-build/evocpg-sphere run /tmp/sphere_objective/sphere.yaml qea.generations=20 \
    --out /tmp/sphere-run
  rm -rf /tmp/es-build /tmp/es-run
  cmake -S /tmp/one_plus_lambda_es -B /tmp/es-build -DCMAKE_BUILD_TYPE=Release
  cmake --build /tmp/es-build -j2
  /tmp/es-build/evocpg-es run /tmp/one_plus_lambda_es/es.yaml --out /tmp/es-run
"
echo "evocpg-dev alone builds a program of one's own on a fresh Debian 12"
