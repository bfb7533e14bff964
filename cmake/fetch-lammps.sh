#!/usr/bin/env bash
# Obtain the pinned LAMMPS source (Debian source package, LAMMPS 4 Feb 2025),
# verify its SHA-256 and unpack it once into the ignored cache folder.
# Usage: cmake/fetch-lammps.sh [cache-dir]   (default: .cache next to this repo)
# Prints the path of the unpacked source tree on its last line.
set -euo pipefail

version=20250204+dfsg.1-2
tarball=lammps_20250204+dfsg.1.orig.tar.xz
sha256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
here=$(cd "$(dirname "$0")/.." && pwd)
cache=${1:-$here/.cache}
srcdir=$cache/lammps-src
mkdir -p "$cache"

if [ -f "$srcdir/.verified" ] && [ "$(cat "$srcdir/.verified")" = "$sha256" ]; then
  echo "$srcdir"
  exit 0
fi

verify() { [ -f "$1" ] && echo "$sha256  $1" | sha256sum --check --status; }

if ! verify "$cache/$tarball"; then
  rm -f "$cache/$tarball"
  # A private deb-src list for trixie: the machine's apt configuration is not
  # touched, and the mirror is the one the machine already uses.
  uri=$(sed -n 's/^URIs:[[:space:]]*\([^[:space:]]*\).*/\1/p' /etc/apt/sources.list.d/debian.sources 2>/dev/null | grep -v security | head -n 1 || true)
  if [ -z "$uri" ] && [ -f /etc/apt/sources.list ]; then
    uri=$(awk '$1=="deb" && $0 !~ /security/ {for(i=2;i<=NF;i++) if ($i ~ /^(http|https|file):/) {print $i; exit}}' /etc/apt/sources.list)
  fi
  if [ -z "$uri" ]; then
    echo "ERROR: no Debian mirror found in /etc/apt/sources.list.d/debian.sources or /etc/apt/sources.list." >&2
    echo "       Download $tarball (SHA-256 $sha256) by hand and place it in $cache/." >&2
    exit 1
  fi
  apt_dir=$cache/apt
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial"
  cat > "$apt_dir/trixie-src.sources" <<SRC
Types: deb-src
URIs: $uri
Suites: trixie
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  opts=(-o "Dir::Etc::SourceList=$apt_dir/trixie-src.sources" -o Dir::Etc::SourceParts=/nonexistent
        -o "Dir::State::Lists=$apt_dir/lists" -o "Dir::Cache=$apt_dir/cache" -o APT::Sandbox::User=root)
  echo "fetching LAMMPS source $version from $uri (trixie, deb-src)" >&2
  apt_log=$cache/apt.log
  apt-get "${opts[@]}" -qq update >"$apt_log" 2>&1 || true
  # apt may fail on the small .dsc/.debian files while the tarball arrives:
  # the checksum below decides, not apt's exit code.
  (cd "$cache" && apt-get "${opts[@]}" -qq source --download-only "lammps=$version") >>"$apt_log" 2>&1 || true
  if ! verify "$cache/$tarball"; then
    cat "$apt_log" >&2
    echo "ERROR: $cache/$tarball is missing or its SHA-256 is not $sha256." >&2
    echo "       Check the network to the Debian archive, or place the file there by hand, then run again." >&2
    exit 1
  fi
fi

echo "unpacking $tarball" >&2
rm -rf "$srcdir" "$cache/unpack"
mkdir -p "$cache/unpack"
tar -C "$cache/unpack" -xf "$cache/$tarball"
top=$(find "$cache/unpack" -mindepth 1 -maxdepth 1 -type d | head -n 1)
if [ ! -f "$top/cmake/CMakeLists.txt" ]; then
  echo "ERROR: the unpacked tarball has no cmake/CMakeLists.txt; delete $cache and run again." >&2
  exit 1
fi
mv "$top" "$srcdir"
rm -rf "$cache/unpack"
echo "$sha256" > "$srcdir/.verified"
echo "$srcdir"
