#!/usr/bin/env bash
# Installs the Debian packages the build, tests and examples need, then fetches the pinned
# LAMMPS source tarball into a cache outside the clone (lammps-package/cmake/fetch-lammps-source.sh).
# Idempotent: a second run does nothing that is already done.
set -euo pipefail

PACKAGES=(build-essential cmake ninja-build ccache git pkg-config clang-format
  libopenmpi-dev openmpi-bin libfftw3-dev libpng-dev libjpeg-dev zlib1g-dev
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy python3-matplotlib python3-venv dpkg-dev)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

apt_updated=0
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  apt_updated=1
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# a user's own LAMMPS tree or tarball needs no download
if [ -n "${LAMMPS_SOURCE_DIR:-}" ] || [ -n "${LAMMPS_TARBALL:-}" ]; then exit 0; fi
exec bash "$(dirname "$0")/../lammps-package/cmake/fetch-lammps-source.sh"
