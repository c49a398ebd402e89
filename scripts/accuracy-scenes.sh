#!/usr/bin/env bash
# The shader against the CPU reference on every scene in scenes/ (top level,
# exercises/, bench/), each at its own size and depth: the share of pixels
# with a channel more than 2 levels off, pixel by pixel ("strict"), and the
# share outside the reference's 3x3 neighbourhood. With BASELINE set to
# another shaders/ directory (e.g. one exported from an older commit with
# `git archive OLD shaders | tar -x -C ../old`) it renders with those
# shaders too, against the same reference images, so the two columns differ
# only by the shader (docs/accuracy.md). Run from the repository root:
#   [BASELINE=../old/shaders] scripts/accuracy-scenes.sh
set -euo pipefail
whitted="${WHITTED:-build/bin/whitted}"
[ -x "$whitted" ] || { echo "accuracy-scenes: $whitted not found (build first, or set WHITTED)" >&2; exit 3; }
if [ -n "${BASELINE:-}" ] && [ ! -f "$BASELINE/whitted.frag.glsl" ]; then
  echo "accuracy-scenes: BASELINE=$BASELINE holds no whitted.frag.glsl" >&2; exit 2
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

field() { sed -n "s/.*\"$1\":\([0-9.e+-]*\).*/\1/p"; }
pct() { awk -v v="$1" 'BEGIN { printf "%.3f%%", v * 100 }'; }

if [ -n "${BASELINE:-}" ]; then
  printf '%-28s %8s %14s %14s %14s %14s\n' scene pixels "strict before" "strict after" "3x3 before" "3x3 after"
else
  printf '%-28s %8s %14s %14s\n' scene pixels strict "3x3"
fi
for scene in scenes/*.json scenes/exercises/*.json scenes/bench/*.json; do
  name="${scene#scenes/}"
  "$whitted" reference "$scene" -o "$tmp/ref.png" >/dev/null
  "$whitted" render "$scene" -o "$tmp/gl.png" >/dev/null
  after="$("$whitted" compare "$tmp/gl.png" "$tmp/ref.png" --json || true)"
  px="$(($(echo "$after" | field width) * $(echo "$after" | field height)))"
  if [ -n "${BASELINE:-}" ]; then
    WHITTED_SHADER_DIR="$BASELINE" "$whitted" render "$scene" -o "$tmp/base.png" >/dev/null
    before="$("$whitted" compare "$tmp/base.png" "$tmp/ref.png" --json || true)"
    printf '%-28s %8s %14s %14s %14s %14s\n' "$name" "$px" \
      "$(pct "$(echo "$before" | field over_2)")" "$(pct "$(echo "$after" | field over_2)")" \
      "$(pct "$(echo "$before" | field outside_neighbourhood)")" "$(pct "$(echo "$after" | field outside_neighbourhood)")"
  else
    printf '%-28s %8s %14s %14s\n' "$name" "$px" "$(pct "$(echo "$after" | field over_2)")" \
      "$(pct "$(echo "$after" | field outside_neighbourhood)")"
  fi
done
