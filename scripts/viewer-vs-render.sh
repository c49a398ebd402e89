#!/usr/bin/env bash
# The viewer's pass against render's frame, side by side in one run.
#   scripts/viewer-vs-render.sh [ROUNDS] [DEPTHS] [scene options...]
#   e.g. scripts/viewer-vs-render.sh 3 0,2,8,16 --width 640 --height 480
# WHITTED (default build/bin/whitted) is the build measured; BEFORE, when
# set, another whitted executable (an older checkout's, built beside this
# one) whose viewer is measured in the same rounds, for a before/after.
# Each round, per depth: `render --json` (its frame_ms: the one frame, after
# the program's warm-up), then the viewer under Xvfb with `frames N`, an
# orbit of one degree and `frames N` again (its summary's passes_ms: every
# pass's tracing time, programs warmed up apart; pass 1 is the start-up
# picture's, passes 2..N refine it, one sample a pixel like the aa 1 frame,
# pass N+1 is the first of the picture after the change), then the same
# for BEFORE, then `render` again. The scene is
# scenes/seed.json at aa 1 unless the options say otherwise. Prints, per
# depth, the medians over rounds, each ratio the median of the rounds' own
# (the viewer's pass over the mean of that round's two frames), and the
# viewer's UI refresh times, with the load average before and after (other
# jobs on the machine, and its drifting speed, move every number).
set -euo pipefail
rounds="${1:-3}"; depths="${2:-0,2,8,16}"; [ $# -gt 0 ] && shift; [ $# -gt 0 ] && shift
whitted="${WHITTED:-build/bin/whitted}"
before="${BEFORE:-}"
[ -x "$whitted" ] || { echo "viewer-vs-render: $whitted not found (build first, or set WHITTED)" >&2; exit 3; }
[ -z "$before" ] || [ -x "$before" ] || { echo "viewer-vs-render: BEFORE=$before is not an executable" >&2; exit 2; }
command -v xvfb-run >/dev/null || { echo "viewer-vs-render: xvfb-run is missing (scripts/install-deps.sh installs it)" >&2; exit 3; }
opts=("$@")
[ ${#opts[@]} -gt 0 ] || opts=(--width 640 --height 480)
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
xvfb=(xvfb-run -a -s '-screen 0 1920x1200x24')
echo "whitted: $whitted${before:+, before: $before}; scene options: ${opts[*]}; $rounds round(s)"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq "$rounds"); do
  for d in ${depths//,/ }; do
    # Fewer passes where a pass takes seconds.
    n=6; [ "$d" -ge 12 ] && n=3
    # n passes of the start-up picture, then n of a picture after a change
    # (an orbit of 1 degree: a new picture, no new program).
    printf 'frames %d\norbit 1 0\nframes %d\nquit\n' "$n" "$n" >"$tmp/script.txt"
    "$whitted" render scenes/seed.json "${opts[@]}" --depth "$d" -o "$tmp/r.png" --json --quiet >"$tmp/render-$d-$r.json"
    "${xvfb[@]}" "$whitted" view scenes/seed.json "${opts[@]}" --depth "$d" --json --script "$tmp/script.txt" \
      2>"$tmp/view.log" | grep '^{' >"$tmp/view-$d-$r.json" || { cat "$tmp/view.log" >&2; exit 1; }
    if [ -n "$before" ]; then
      "${xvfb[@]}" "$before" view scenes/seed.json "${opts[@]}" --depth "$d" --json --script "$tmp/script.txt" \
        2>"$tmp/view.log" | grep '^{' >"$tmp/before-$d-$r.json" || { cat "$tmp/view.log" >&2; exit 1; }
    fi
    # render again after the viewers: the machine's speed drifts by tens of
    # per cent over minutes, so each round's ratio is taken over the mean of
    # the frames before and after.
    "$whitted" render scenes/seed.json "${opts[@]}" --depth "$d" -o "$tmp/r.png" --json --quiet >"$tmp/render2-$d-$r.json"
  done
done
echo "load after:  $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$tmp" "$rounds" "$depths" "$before" <<'PY'
import json, statistics, sys, os
tmp, rounds, depths, before = sys.argv[1], int(sys.argv[2]), sys.argv[3].split(","), sys.argv[4]
med = statistics.median
def frame(d, r):
    return 0.5 * sum(json.load(open(f"{tmp}/{k}-{d}-{r}.json"))["frame_ms"] for k in ("render", "render2"))
def view(kind, d):
    first, rest, changed, ui = [], [], [], []
    n = 3 if int(d) >= 12 else 6
    for r in range(1, rounds + 1):
        path = f"{tmp}/{kind}-{d}-{r}.json"
        if not os.path.exists(path): return None
        j = json.load(open(path))
        # The older viewer has no passes_ms: its last pass only.
        p = j.get("passes_ms") or [j["last_pass_ms"]] * (2 * n)
        first.append(p[0]); rest.append(med(p[1:n] + p[n + 1:])); changed.append(p[n]); ui.append(j["ui_ms"])
    return first, rest, changed, ui
print(f"{'depth':>5} {'render':>9} {'view 1st':>9} {'view 2nd+':>9} {'changed':>9} {'1st/r':>6} {'2nd/r':>6} {'chg/r':>6}  UI refresh in a pass: median / p95 / max (each round)")
for d in depths:
    frames = [frame(d, r) for r in range(1, rounds + 1)]
    for kind in ["view"] + (["before"] if before else []):
        v = view(kind, d)
        if v is None: continue
        first, rest, changed, ui = v
        ratio = lambda xs: med(x / f for x, f in zip(xs, frames))
        uis = ", ".join(f"{u['median']:.0f}/{u['p95']:.0f}/{u['max']:.0f}" for u in ui)
        label = "" if kind == "view" else " (before)"
        print(f"{d:>5} {med(frames):9.1f} {med(first):9.1f} {med(rest):9.1f} {med(changed):9.1f} {ratio(first):6.2f} {ratio(rest):6.2f} {ratio(changed):6.2f}  {uis}{label}")
print("ms; render: frame_ms, each round's the mean of a frame before and one after its viewers, median over rounds; view 1st: the start-up picture's pass (the scene's aa grid, as render's frame),")
print("2nd+: the median of the refinement passes (one sample a pixel: render's frame at aa 1); changed: the first pass of the")
print("picture after a change (an orbit of 1 degree); 1st/r, 2nd/r, chg/r: over render's, the median of the rounds' ratios.")
print("An older viewer without passes_ms reports its last pass only (in every column).")
PY
