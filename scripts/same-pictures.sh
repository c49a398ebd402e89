#!/usr/bin/env bash
# Are two builds' pictures the same bits? Renders every scene of scenes/ with
# both executables (GLSL tracer: specialised, generic, --bvh on, depth 0, the
# course model; CPU reference; one explained pixel) and compares the files byte
# for byte. For refactors that must not change a picture (issue 25, item 9).
#
#   scripts/same-pictures.sh OLD_WHITTED NEW_WHITTED [WIDTHxHEIGHT]
#
# Exit 0 when every output is identical, 1 when one differs (each is named).
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { echo "usage: $0 OLD_WHITTED NEW_WHITTED [WIDTHxHEIGHT]" >&2; exit 2; }
old=$1 new=$2 size=${3:-96x72}
w=${size%x*} h=${size#*x}
for b in "$old" "$new"; do [ -x "$b" ] || { echo "same-pictures: $b is not an executable" >&2; exit 2; }; done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

scenes=$(find scenes -name '*.json' ! -name 'suite.json' ! -path '*/probes/*' | sort)
variants=(
  "render|"
  "render|--no-specialize"
  "render|--bvh on"
  "render|--depth 0"
  "render|--model course --depth 4"
  "render|--no-shallow-cells --aa 2"
  "reference|"
)
differ=0 count=0 failed=0
for scene in $scenes; do
  for v in "${variants[@]}"; do
    cmd=${v%%|*} opts=${v#*|}
    name=$(echo "$scene $cmd $opts" | tr -c 'A-Za-z0-9' '_')
    # shellcheck disable=SC2086
    "$old" "$cmd" "$scene" --width "$w" --height "$h" $opts -o "$tmp/$name.old.png" >"$tmp/$name.old.txt" 2>&1 && so=0 || so=$?
    # shellcheck disable=SC2086
    "$new" "$cmd" "$scene" --width "$w" --height "$h" $opts -o "$tmp/$name.new.png" >"$tmp/$name.new.txt" 2>&1 && sn=0 || sn=$?
    count=$((count + 1))
    [ "$so" = 0 ] || failed=$((failed + 1))
    if [ "$so" != "$sn" ]; then
      echo "DIFFERS  $cmd $scene $opts: exit $so before, $sn now"; differ=$((differ + 1)); continue
    fi
    if [ -f "$tmp/$name.old.png" ] || [ -f "$tmp/$name.new.png" ]; then
      if ! cmp -s "$tmp/$name.old.png" "$tmp/$name.new.png"; then
        echo "DIFFERS  $cmd $scene $opts: the images"; differ=$((differ + 1))
      fi
    fi
  done
  # One pixel's ray tree, from the image's centre (the inspector's optics).
  count=$((count + 1))
  "$old" explain "$scene" --width "$w" --height "$h" --pixel $((w / 2)),$((h / 3)) >"$tmp/e.old" 2>&1 || true
  "$new" explain "$scene" --width "$w" --height "$h" --pixel $((w / 2)),$((h / 3)) >"$tmp/e.new" 2>&1 || true
  cmp -s "$tmp/e.old" "$tmp/e.new" || { echo "DIFFERS  explain $scene"; diff "$tmp/e.old" "$tmp/e.new" | head -6; differ=$((differ + 1)); }
done
echo "same-pictures: $count outputs, $differ differ, $failed refused by both with the same status ($size)"
[ "$differ" = 0 ]
