#!/usr/bin/env bash
# Shared set-up for scripts/run and scripts/test: installs missing Debian packages, fetches the
# sample data (checking its digests) and builds the given CMake preset. Idempotent.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

log() { printf '[setup] %s\n' "$*" >&2; }

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

install_packages() {
  local missing=()
  while read -r pkg; do
    [ -z "$pkg" ] && continue
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed'; then
      missing+=("$pkg")
    fi
  done < "$ROOT/scripts/packages.txt"
  if [ ${#missing[@]} -gt 0 ]; then
    log "installing: ${missing[*]}"
    as_root apt-get update -q
    DEBIAN_FRONTEND=noninteractive as_root apt-get install -y --no-install-recommends "${missing[@]}"
  fi
}

# sha256 of every sample file, as shipped in Debian 12's packages.
SAMPLE_DIGESTS="
09134fa4018a65c39941e0b7b46e4534a87c9cd1e0567c9e8a69066aa72105f7  mesa/streets.shp
afa7dab201fadeb45db4cfc50d1daf8e8a72dabda9df75f18f31a76fccd8e47a  mesa/streets.shx
af3c81a215a814b8ddc46052d6c2de9f50d87503f4510a5224d50b7be94c9235  mesa/streets.dbf
2d396c6bec051a38c870b072f54f97bac7e760f68cb2160260ad3bf0d3545ca8  mesa/streets.prj
0478ec215cf2fe0edc668fa932ab2fd1aa8bdd830ed78b86e7f7df4ba50721cc  mesa/crimes.shp
cc519ce4952dffc8e540d41d1b0d132d8a9b80201a95115b3d285c2f67cd70b7  mesa/crimes.shx
026d48de7b39f93c401320cd4e93f2e38aee99e087c34bca9531985bd3914b1a  mesa/crimes.dbf
2d396c6bec051a38c870b072f54f97bac7e760f68cb2160260ad3bf0d3545ca8  mesa/crimes.prj
50b56966fce27730e4f7997ea27d6b852faa1c3ea3ce586555da06a2786e8ba2  mesa/schools.shp
65492726ce68894f41fab48d0df7ac08f49328c16961be078a866a53d205b91e  mesa/schools.shx
16b2fa85a590738f8011692cd31af6a9b03378034c5d52c4a83ffac1e636aba5  mesa/schools.dbf
2d396c6bec051a38c870b072f54f97bac7e760f68cb2160260ad3bf0d3545ca8  mesa/schools.prj
b319e1b2a76bb7ff8e0fa9d5ebfb51b0d5e5a3d3182654d7366641b648bf50eb  mesa/copyright
92efe9ed4f803961e1b552d0e769fc10703814efa827e9a6fb013004e00bbeae  oakland/West-Oakland.osm.bz2
"

samples_ok() {
  (cd "$ROOT/data/samples" 2>/dev/null && printf '%s' "$SAMPLE_DIGESTS" | sed '/^$/d' | sha256sum --quiet -c - >/dev/null 2>&1)
}

fetch_samples() {
  if samples_ok; then return; fi
  log "fetching sample data from Debian packages"
  local scratch; scratch="$(mktemp -d)"
  chmod 777 "$scratch"
  (cd "$scratch" && apt-get download python3-libpysal python-osmnx-doc >/dev/null 2>&1) || {
    as_root apt-get update -q
    (cd "$scratch" && apt-get download python3-libpysal python-osmnx-doc)
  }
  dpkg-deb -x "$scratch"/python3-libpysal_*.deb "$scratch/x"
  dpkg-deb -x "$scratch"/python-osmnx-doc_*.deb "$scratch/x"
  local staging="$ROOT/data/samples.tmp"
  rm -rf "$staging"; mkdir -p "$staging/mesa" "$staging/oakland"
  local geo="$scratch/x/usr/lib/python3/dist-packages/libpysal/examples/geodanet"
  for f in streets crimes schools; do
    # schools.prj is a link to crimes.prj in the package: -L copies the file.
    for e in shp shx dbf prj; do cp -L "$geo/$f.$e" "$staging/mesa/"; done
  done
  cp "$scratch/x/usr/share/doc/python3-libpysal/copyright" "$staging/mesa/copyright"
  cp "$scratch/x/usr/share/doc/python-osmnx-doc/examples/tests/input_data/West-Oakland.osm.bz2" "$staging/oakland/"
  cp "$scratch/x/usr/share/doc/python-osmnx-doc/copyright" "$staging/oakland/copyright"
  if ! (cd "$staging" && printf '%s' "$SAMPLE_DIGESTS" | sed '/^$/d' | sha256sum --quiet -c -); then
    log "sample data digests do not match the expected Debian 12 files"; rm -rf "$staging" "$scratch"; exit 1
  fi
  rm -rf "$ROOT/data/samples"; mv "$staging" "$ROOT/data/samples"
  rm -rf "$scratch"
}

build_preset() {
  local preset="$1"
  cmake --preset "$preset" -S "$ROOT" >/dev/null
  cmake --build --preset "$preset" -j"$(nproc)"
}

setup_all() {
  install_packages
  fetch_samples
  build_preset "${1:-release}"
}
