#!/usr/bin/env bash
# render_hashes.sh TEXEL SOURCE_DIR HASHES [--write]
# Renders the built-in demo and every scene of scenes/, scenes/bench/ and labs/*/scenes/ with the
# reference at 320x180 and compares each PNG's SHA-256 with HASHES (a refactoring changes no
# image: the list was written by the commit a refactoring started from). --write rewrites the
# list instead; do that only for a change that is meant to change images, and say so.
set -euo pipefail
texel="$1" source="$2" hashes="$3" mode="${4:-check}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$source"
{
  "$texel" render -o "$work/demo.png" --width 320 --height 180 > /dev/null
  echo "$(sha256sum < "$work/demo.png" | cut -d' ' -f1)  (built-in demo)"
  for scene in scenes/*.json scenes/bench/*.json labs/*/scenes/*.json; do
    "$texel" render "$scene" -o "$work/out.png" --width 320 --height 180 > /dev/null
    echo "$(sha256sum < "$work/out.png" | cut -d' ' -f1)  $scene"
  done
} > "$work/now.txt"
if [ "$mode" = "--write" ]; then
  cp "$work/now.txt" "$hashes"
  echo "render_hashes: wrote $(wc -l < "$hashes") hashes to $hashes"
  exit 0
fi
if ! diff -u "$hashes" "$work/now.txt"; then
  echo "render_hashes: the images above differ from $hashes ('-' expected, '+' now)" >&2
  exit 1
fi
echo "render_hashes: all $(wc -l < "$hashes") images are byte-identical to $hashes"
