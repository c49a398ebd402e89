#!/usr/bin/env bash
# whitted against POV-Ray 3.7 as an independent peer, on exact twins
# (scenes/bench/*-twin.pov, whose conventions are listed in them and in
# docs/accuracy.md): at 320x240 and each depth, POV-Ray's picture against
# whitted's CPU reference and against the shader (`whitted render`), and the
# shader against the reference. "differ" counts pixels with any channel off
# by a level or more (OpenImageIO's idiff), "> 2" the share off by more than
# 2 levels (whitted compare, pixel by pixel).
# POV-Ray is not a dependency of the build or of any test:
#   apt-get install -y povray        (idiff: apt-get install -y openimageio-tools)
# Run from the repository root:  scripts/povray-twins.sh [DEPTHS]  (default "0 1 2 3 4 8")
set -euo pipefail
depths="${1:-0 1 2 3 4 8}"
whitted="${WHITTED:-build/bin/whitted}"
command -v povray >/dev/null || { echo "povray-twins: povray not found (apt-get install -y povray)" >&2; exit 3; }
command -v idiff >/dev/null || { echo "povray-twins: idiff not found (apt-get install -y openimageio-tools)" >&2; exit 3; }
[ -x "$whitted" ] || { echo "povray-twins: $whitted not found (build first, or set WHITTED)" >&2; exit 3; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# Pixels of A and B that differ by a level or more.
differ() {
  local n
  n="$({ idiff -fail 0.001 "$1" "$2" 2>/dev/null || true; } | sed -n 's/^ *\([0-9]*\) pixels .* over 0.001.*/\1/p' | head -1)"
  echo "${n:-0}"
}
over2() { "$whitted" compare "$1" "$2" --json | sed -n 's/.*"over_2":\([0-9.e+-]*\).*/\1/p' | awk '{ printf "%.3f%%", $1 * 100 }'; }

printf '%-6s %5s | %-22s | %-22s | %-22s\n' twin depth "POV-Ray vs reference" "POV-Ray vs render" "render vs reference"
printf '%-6s %5s | %10s %11s | %10s %11s | %10s %11s\n' "" "" differ "> 2" differ "> 2" differ "> 2"
for twin in seed shell; do
  scene="scenes/bench/$twin.json"; [ "$twin" = seed ] && scene=scenes/seed.json
  for d in $depths; do
    povray +I"scenes/bench/$twin-twin.pov" +O"$tmp/pov.png" +W320 +H240 Declare=DEPTH="$d" -A -D +FN File_Gamma=1.0 \
      >/dev/null 2>"$tmp/pov.log" || { cat "$tmp/pov.log" >&2; exit 1; }
    "$whitted" reference "$scene" --width 320 --height 240 --depth "$d" --min-weight 0 --aa 1 -o "$tmp/ref.png" >/dev/null
    "$whitted" render "$scene" --width 320 --height 240 --depth "$d" --min-weight 0 --aa 1 -o "$tmp/gl.png" >/dev/null
    printf '%-6s %5s | %10s %11s | %10s %11s | %10s %11s\n' "$twin" "$d" \
      "$(differ "$tmp/pov.png" "$tmp/ref.png")" "$(over2 "$tmp/pov.png" "$tmp/ref.png")" \
      "$(differ "$tmp/pov.png" "$tmp/gl.png")" "$(over2 "$tmp/gl.png" "$tmp/pov.png")" \
      "$(differ "$tmp/gl.png" "$tmp/ref.png")" "$(over2 "$tmp/gl.png" "$tmp/ref.png")"
  done
done
