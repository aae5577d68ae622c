#!/usr/bin/env bash
# Fetches photographs for the walls behind generated heads (bu-generate --backgrounds)
# from Debian's python3-skimage into DIR (default ~/.cache/gazed/backgrounds), download
# only, nothing installed. Idempotent. Two sets, so one can stay held out:
#   dev:      coffee (skin-toned), motorcycle_left (a cluttered garage), grass
#   held-out: chelsea (a ginger cat, skin-toned fur), ihc (brown tissue stain), gravel, rocket
# libdlib-data's examples add two street scenes already on the machine (see headpose/README.md).
set -euo pipefail

dir=${1:-${XDG_CACHE_HOME:-$HOME/.cache}/gazed/backgrounds}
photos=(coffee.png motorcycle_left.png grass.png chelsea.png ihc.png gravel.png rocket.jpg)
mkdir -p "$dir"
missing=()
for p in "${photos[@]}"; do [ -f "$dir/$p" ] || missing+=("./usr/lib/python3/dist-packages/skimage/data/$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  chmod 777 "$work"  # apt-get download fetches as user _apt
  echo "fetch-backgrounds: ${#missing[@]} photos from Debian's python3-skimage"
  (cd "$work" && apt-get download -q python3-skimage >/dev/null)
  dpkg-deb --fsys-tarfile "$work"/python3-skimage_*.deb | tar -x -C "$work" "${missing[@]}"
  mv "$work"/usr/lib/python3/dist-packages/skimage/data/* "$dir/"
fi
echo "fetch-backgrounds: photos in $dir"
