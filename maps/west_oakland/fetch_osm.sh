#!/usr/bin/env bash
# Writes maps/west_oakland/west_oakland.osm, the netconvert input of the bundled map west_oakland:
# OpenStreetMap data of West Oakland, California, (c) OpenStreetMap contributors, ODbL 1.0
# (https://www.openstreetmap.org/copyright), as Debian's python-osmnx-doc package ships it
# (examples/tests/input_data/West-Oakland.osm.bz2, an osmnx test extract). Downloads the .deb
# with apt-get (no root needed) unless it is installed; checks the file's SHA-256, so the
# committed network is reproducible. maps/generate.sh calls this.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
readonly osm_sha256=28a757ccf9d938429da32966f330166ba3e6321dd52a1bfaf683984945994c71
readonly member=usr/share/doc/python-osmnx-doc/examples/tests/input_data/West-Oakland.osm.bz2
if [ -f west_oakland.osm ] && echo "$osm_sha256  west_oakland.osm" | sha256sum -c --quiet 2>/dev/null; then
  exit 0
fi
if [ -f "/$member" ]; then
  bz="/$member"
else
  tmp=$(mktemp -d)
  chmod 777 "$tmp"  # apt-get then downloads as its unprivileged user _apt
  trap 'rm -rf "$tmp"' EXIT
  (cd "$tmp" && apt-get download python-osmnx-doc >/dev/null && dpkg-deb -x python-osmnx-doc_*.deb x)
  bz="$tmp/x/$member"
fi
bzcat "$bz" >west_oakland.osm.tmp
if ! echo "$osm_sha256  west_oakland.osm.tmp" | sha256sum -c --quiet; then
  echo "fetch_osm.sh: West-Oakland.osm from python-osmnx-doc is not the expected file" >&2
  rm -f west_oakland.osm.tmp
  exit 1
fi
mv west_oakland.osm.tmp west_oakland.osm
