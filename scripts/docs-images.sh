#!/bin/bash
# Makes every picture in docs/images from the current code, each with the
# command the docs give for it. tests/docs_images_test.sh runs it into a
# temporary directory and compares the result with the committed pictures.
#
#   scripts/docs-images.sh [--out DIR] [--no-viewer] [--bench] [--browser]
#
#   --out DIR     write there instead of docs/images (same layout)
#   --no-viewer   leave out the viewer's window shots (they need Xvfb, and
#                 their panel shows measured times, so no test compares them)
#   --bench       also measure the two benchmark plots (bench-seed.svg,
#                 bench-scaling.svg): minutes of llvmpipe time, and the
#                 times differ run to run, so they are not made by default
#   --browser     also the screenshots of `whitted serve` (serve/*.png, for
#                 docs/teaching.md): headless Chromium, whose fonts and
#                 timings are its own, so they are not made by default either
#
# WHITTED (default build/bin/whitted) is the program. Run from anywhere.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$root/docs/images
viewer=1
bench=0
browser=0
while [ $# -gt 0 ]; do
    case $1 in
        --out) out=$2; shift 2 ;;
        --no-viewer) viewer=0; shift ;;
        --bench) bench=1; shift ;;
        --browser) browser=1; shift ;;
        *) echo "docs-images.sh: unknown argument $1 (give --out DIR, --no-viewer, --bench or --browser)" >&2; exit 2 ;;
    esac
done
whitted=${WHITTED:-$root/build/bin/whitted}
[ -x "$whitted" ] || { echo "docs-images.sh: no $whitted; build first (cmake --workflow --preset default)" >&2; exit 3; }
command -v oiiotool >/dev/null || { echo "docs-images.sh: needs oiiotool (openimageio-tools, scripts/install-deps.sh)" >&2; exit 3; }
scenes=$root/scenes
work=$(mktemp -d "${TMPDIR:-/tmp}/whitted-docs.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$out/course" "$out/exercises" "$out/stress"
w() { "$whitted" "$@" --quiet >/dev/null; }
small=(--width 320 --height 240)

# README.md and docs/model.md.
w render "$scenes/seed.json" -o "$out/seed.png"
w render "$scenes/courtyard.json" --width 480 --height 360 -o "$out/courtyard.png"
w render "$scenes/nested.json" --width 480 --height 360 -o "$out/nested.png"
for d in 0 1 2 8; do w render "$scenes/seed.json" --depth "$d" "${small[@]}" -o "$out/depth-$d.png"; done
# docs/teaching.md, README.md.
w sheet "$scenes/seed.json" "${small[@]}" -o "$out/sheet-seed.png"

# docs/course-mode.md: each simplification alone, all three, and the differences.
w render "$scenes/seed.json" "${small[@]}" -o "$out/course/seed-whitted.png"
w render "$scenes/seed.json" "${small[@]}" --model course -o "$out/course/seed-course.png"
for part in shadow index tir; do
    w render "$scenes/seed.json" "${small[@]}" --course-only "$part" -o "$out/course/seed-$part.png"
done
w render "$scenes/seed.json" "${small[@]}" --course-only shadow,index,tir -o "$out/course/seed-all.png"
for part in shadow index tir all; do
    "$whitted" compare "$out/course/seed-$part.png" "$out/course/seed-whitted.png" --diff "$out/course/seed-diff-$part.png" >/dev/null || true
done
w render "$scenes/nested.json" "${small[@]}" -o "$out/course/nested-whitted.png"
w render "$scenes/nested.json" "${small[@]}" --model course -o "$out/course/nested-course.png"
"$whitted" compare "$out/course/nested-course.png" "$out/course/nested-whitted.png" --diff "$out/course/nested-diff-all.png" >/dev/null || true

# docs/accuracy.md: the naive numerics on the left, the robust ones on the right.
for c in translate-1e5 ground-sphere; do
    w render "$scenes/stress/$c.json" "${small[@]}" --naive -o "$work/$c-naive.png"
    w render "$scenes/stress/$c.json" "${small[@]}" -o "$work/$c-robust.png"
    oiiotool "$work/$c-naive.png" "$work/$c-robust.png" --mosaic 2x1 -o "$out/stress/$c.png"
done

# docs/exercises.md: each exercise's stub and solution on its first view, and exercise 3's diff.
manifest=$root/shaders/exercises/exercises.json
for n in 1 2 3 4 5 6 7 8; do
    stub=$(ls "$root"/shaders/exercises/0"$n"-*.glsl)
    "$whitted" check "$n" "$stub" --exercises "$manifest" --out "$work/check-$n" >"$work/check-$n.txt" || true  # a stub fails
    view=$("$whitted" check --list --exercises "$manifest" | awk -v n="$n" '$1 == n { e = 1; next } e && $1 == "view" { sub(":", "", $2); print $2; exit }')
    cp "$work/check-$n/$view-yours.png" "$out/exercises/0$n-stub.png"
    cp "$work/check-$n/$view-solution.png" "$out/exercises/0$n-solution.png"
    [ "$n" = 3 ] && cp "$work/check-$n/$view-diff.png" "$out/exercises/03-diff.png"
done

# docs/viewer.md and docs/course-mode.md: window shots, under Xvfb.
if [ "$viewer" = 1 ]; then
    command -v xvfb-run >/dev/null || { echo "docs-images.sh: the window shots need xvfb-run (or give --no-viewer)" >&2; exit 3; }
    shot() {  # shot SCRIPT-TEXT VIEW-ARGS...
        printf '%s\n' "$1" >"$work/script.txt"
        shift
        xvfb-run -a -s "-screen 0 1280x1024x24" "$whitted" view "$@" --script "$work/script.txt" >/dev/null
    }
    shot "frames 8
inspect 170 250
frames 1
window_shot $out/viewer.png" "$scenes/seed.json"
    shot "frames 1
highlight on
window_shot $out/viewer-cut-short.png" "$scenes/seed.json" --width 320 --height 240 --depth 20 --aa 2
    shot "course all on
course tir off
measure_course
frames 1
window_shot $out/course/viewer-course.png" "$scenes/seed.json" --width 480 --height 360
fi

# README.md and docs/benchmark.md: measured, so only on request.
if [ "$bench" = 1 ]; then
    # The commands of docs/benchmark.md.
    "$whitted" bench "$scenes/seed.json" --width 320 --height 240 --depths 0,1,2,3,4,5,6,8,10,12,16 \
        --aa 1,2 --min-weights 0,1/255,1/64 --specialize on,off --frames 5 --warmup 1 --out "$work/bench" >/dev/null
    cp "$work/bench/bench.svg" "$out/bench-seed.svg"
    "$whitted" bench --spheres 1,4,16,64,256,1024,4096 --sizes 160x120,320x240 --depths 8 --aa 1 \
        --min-weights 1/255 --specialize on --bvh on,off --frames 3 --warmup 1 --out "$work/scaling" >/dev/null
    cp "$work/scaling/scaling.svg" "$out/bench-scaling.svg"
fi
# docs/teaching.md, "A class in the browser": the page of whitted serve in
# headless Chromium (puppeteer-core from the build's npm ci).
if [ "$browser" = 1 ]; then
    modules=${WHITTED_WEB_MODULES:-$(dirname "$(dirname "$whitted")")/web-npm/node_modules}
    mkdir -p "$out/serve"
    node "$root/tests/web/screenshots.mjs" --whitted "$whitted" --modules "$modules" --source "$root" --out "$out/serve"
fi
echo "docs-images.sh: wrote the pictures under $out"

