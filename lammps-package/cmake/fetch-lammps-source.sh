#!/usr/bin/env bash
# Fetches the pinned LAMMPS 4 Jul 2026 upstream tarball from Debian's source package and
# caches it outside the clone; prints the tarball's path on its last line.
# No host name is written here: the deb-src entry is derived from the machine's own apt
# configuration, and only a source entry is added (never a binary entry for unstable).
set -euo pipefail

LAMMPS_DEB_VERSION="20260704+dfsg-2"
LAMMPS_TARBALL="lammps_20260704+dfsg.orig.tar.gz"
LAMMPS_SHA256="cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62"
CACHE_DIR="${1:-${GRANLIQ_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/granular-liquid}}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

mkdir -p "$CACHE_DIR"
tarball="$CACHE_DIR/$LAMMPS_TARBALL"
if [ -f "$tarball" ] && echo "$LAMMPS_SHA256  $tarball" | sha256sum -c --status; then
  echo "$tarball"
  exit 0
fi

# deb-src entry for the LAMMPS source package: same archive as the machine's own Debian entry,
# source only (never a binary entry for unstable, which would let apt upgrade the system).
srcfile=/etc/apt/sources.list.d/granular-liquid-src.sources
if [ ! -f "$srcfile" ]; then
  uri=""
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    if grep -qiE '^Suites:.*\b(bookworm|trixie|sid|stable|testing|unstable)\b' "$f"; then
      uri=$(awk 'tolower($1)=="uris:" {print $2; exit}' "$f")
      case "$uri" in *security*) uri="" ;; esac
      [ -n "$uri" ] && break
    fi
  done
  if [ -z "$uri" ] && [ -f /etc/apt/sources.list ]; then
    uri=$(awk '$1=="deb" && $0 !~ /security/ {for (i=2;i<=NF;i++) if ($i ~ /^[a-z]+:\/\//) {print $i; exit}}' /etc/apt/sources.list)
  fi
  if [ -z "$uri" ]; then
    echo "fetch: ERROR: cannot find a Debian archive in the apt configuration;" \
      "pass -DLAMMPS_SOURCE_DIR or -DLAMMPS_TARBALL instead" >&2
    exit 1
  fi
  keyring=/usr/share/keyrings/debian-archive-keyring.gpg
  printf 'Types: deb-src\nURIs: %s\nSuites: sid\nComponents: main\nSigned-By: %s\n' \
    "$uri" "$keyring" | $SUDO tee "$srcfile" >/dev/null
fi
$SUDO apt-get update -qq

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
chmod 755 "$work"
# only the upstream tarball is needed; apt may fail on the Debian-specific files of the
# source package, so its exit code is not trusted: the checksum below is
(cd "$work" && apt-get source --download-only -qq "lammps=$LAMMPS_DEB_VERSION" >/dev/null 2>&1) || true
if [ ! -f "$work/$LAMMPS_TARBALL" ]; then
  echo "fetch: ERROR: could not download $LAMMPS_TARBALL (source package lammps=$LAMMPS_DEB_VERSION)" >&2
  exit 1
fi
if ! echo "$LAMMPS_SHA256  $work/$LAMMPS_TARBALL" | sha256sum -c --status; then
  echo "fetch: ERROR: sha256 of $LAMMPS_TARBALL does not match the pinned value" >&2
  exit 1
fi
mv "$work/$LAMMPS_TARBALL" "$tarball"
echo "fetch: cached $tarball" >&2
echo "$tarball"
