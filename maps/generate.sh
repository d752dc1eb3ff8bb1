#!/usr/bin/env bash
# Regenerates the bundled SUMO networks maps/<name>/<name>.net.xml from their committed inputs
# (<name>.nod.xml, <name>.edg.xml and the netconvert options in <name>.netccfg) with Debian's
# netconvert (SUMO 1.15). The generated networks are committed too, so a fresh clone needs no
# generation step; run this after editing an input. A real-city map built from OpenStreetMap data
# (west_oakland) has a <name>/fetch_osm.sh that writes its <name>.osm input first.
#
#   maps/generate.sh            all maps
#   maps/generate.sh highway    one map
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
maps=("$@")
[ ${#maps[@]} -eq 0 ] && maps=(urban_grid arterial roundabouts highway west_oakland)
for name in "${maps[@]}"; do
  if [ ! -f "$name/$name.netccfg" ]; then
    echo "generate.sh: no map '$name' (expected $name/$name.netccfg)" >&2
    exit 2
  fi
  [ -x "$name/fetch_osm.sh" ] && "$name/fetch_osm.sh"
  (cd "$name" && netconvert -c "$name.netccfg")
  # Drop netconvert's header comment: it records the generation date and host paths.
  sed -i '/^<!-- generated on/,/-->/d' "$name/$name.net.xml"
  echo "generate.sh: $name/$name.net.xml ($(grep -c '<edge ' "$name/$name.net.xml") edges)"
done
