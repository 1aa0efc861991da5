#!/usr/bin/env bash
# tests/install/package_in_chroot.sh DEB [ROOT]: the .deb on a Debian 12 that never built
# evocpg, as a new worker host gets it: a minimal bookworm in ROOT (made with debootstrap when
# missing; default /var/tmp/evocpg-chroot), `apt-get install ./evocpg_….deb` inside it, then
# a walk, and the smoke optimisation over two DDS workers. Needs root and Debian's archive, so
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
