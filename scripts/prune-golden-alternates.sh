#!/bin/sh
# Removes the accepted alternates of golden frames (<tag>_1.png, <tag>_2.png ... beside
# <tag>.png) under DIR (default tests/golden): they belonged to the renderer that made the old
# goldens, and a regenerated <tag>.png must not be shadowed by a stale one. Prints each removed.
#   scripts/prune-golden-alternates.sh [DIR]
set -eu
dir=${1:-tests/golden}
find "$dir" -name '*_[0-9]*.png' | while IFS= read -r f; do
  base=${f%_*}
  case "${f##*_}" in
    *[!0-9.png]*) continue ;;  # the part after the last _ must be digits then .png
  esac
  if [ -e "$base.png" ]; then
    rm -f "$f"
    echo "removed stale alternate $f"
  fi
done
