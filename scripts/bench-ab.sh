#!/usr/bin/env bash
# A/B timing of two shaders/ directories on the bench's seed points,
# interleaved (A B A B ...) so that the load of a shared machine falls on
# both alike: ROUNDS rounds of `whitted bench` with each, then per point the
# median over every timed frame of every round, and the ratio B / A.
#   scripts/bench-ab.sh OLD_SHADERS NEW_SHADERS [ROUNDS] [bench options...]
# e.g. git archive HEAD~1 shaders | tar -x -C /tmp/old;
#      scripts/bench-ab.sh /tmp/old/shaders shaders 4
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: scripts/bench-ab.sh OLD_SHADERS NEW_SHADERS [ROUNDS] [bench options...]" >&2; exit 2; }
a="$1"; b="$2"; rounds="${3:-4}"; shift 2; [ $# -gt 0 ] && shift
for d in "$a" "$b"; do
  [ -f "$d/whitted.frag.glsl" ] || { echo "bench-ab: $d holds no whitted.frag.glsl" >&2; exit 2; }
done
whitted="${WHITTED:-build/bin/whitted}"
[ -x "$whitted" ] || { echo "bench-ab: $whitted not found (build first, or set WHITTED)" >&2; exit 3; }
opts=("$@")
[ ${#opts[@]} -gt 0 ] || opts=(scenes/seed.json --width 320 --height 240 --depths 0,1,2,4,8 --aa 1
                               --min-weights 0,1/255 --specialize on,off --frames 5 --warmup 1)
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
echo "load before: $(uptime | sed 's/.*load average/load average/')"
for r in $(seq "$rounds"); do
  WHITTED_SHADER_DIR="$a" "$whitted" bench "${opts[@]}" --json >"$tmp/a$r.json" 2>/dev/null
  WHITTED_SHADER_DIR="$b" "$whitted" bench "${opts[@]}" --json >"$tmp/b$r.json" 2>/dev/null
done
echo "load after:  $(uptime | sed 's/.*load average/load average/')"
python3 - "$tmp" "$rounds" <<'PY'
import json, statistics, sys
tmp, rounds = sys.argv[1], int(sys.argv[2])
def frames(v):
    out = {}
    for r in range(1, rounds + 1):
        for p in json.load(open(f"{tmp}/{v}{r}.json"))["points"]:
            key = (p["scene"], p["width"], p["height"], p["depth"], p["aa"], p["min_weight"], p["specialize"])
            out.setdefault(key, []).extend(p["frames_ms"])
    return out
A, B = frames("a"), frames("b")
print(f"{'point':<44} {'A ms':>9} {'B ms':>9} {'B/A':>7}   (median of {rounds} rounds x their frames)")
for k in A:
    ma, mb = statistics.median(A[k]), statistics.median(B[k])
    name = f"{k[0]} {k[1]}x{k[2]} d{k[3]} aa{k[4]} w{k[5]:.4g}{'' if k[6] else ' generic'}"
    print(f"{name:<44} {ma:9.2f} {mb:9.2f} {mb / ma:7.3f}")
PY
