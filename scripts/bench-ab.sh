#!/usr/bin/env bash
# A/B frame timing of two tracers on the bench's seed points.
#   scripts/bench-ab.sh A B [ROUNDS] [bench options...]
# A and B are each a shaders/ directory (run by this build's whitted) or a
# whitted executable (run with the shaders/ of the tree it was built in).
# e.g. mkdir ../old && git archive HEAD~1 shaders | tar -x -C ../old;
#      scripts/bench-ab.sh ../old/shaders shaders 20
#      scripts/bench-ab.sh ../old/build/bin/whitted build/bin/whitted 40   (an older checkout built beside this one)
# Each round runs `whitted bench` once with each, in the order A B on odd
# rounds and B A on even ones, so that a drift in the machine's speed falls
# on both alike. Per point it prints the medians over every timed frame, the
# median over rounds of the paired ratio B/A (one round's B median over the
# same round's A median) and a bootstrap 95% interval of that median.
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: scripts/bench-ab.sh A B [ROUNDS] [bench options...]" >&2; exit 2; }
a="$1"; b="$2"; rounds="${3:-4}"; shift 2; [ $# -gt 0 ] && shift
whitted="${WHITTED:-build/bin/whitted}"

# Sets exe_$1 and shaders_$1 for side $1 (a or b) given as $2.
side() {
  local exe shaders
  if [ -f "$2" ] && [ -x "$2" ]; then
    exe="$2"; shaders="$(cd "$(dirname "$2")/../.." && pwd)/shaders"
    [ -f "$shaders/whitted.frag.glsl" ] || { echo "bench-ab: no shaders/ two levels above $2" >&2; exit 2; }
  elif [ -f "$2/whitted.frag.glsl" ]; then
    [ -x "$whitted" ] || { echo "bench-ab: $whitted not found (build first, or set WHITTED)" >&2; exit 3; }
    exe="$whitted"; shaders="$2"
  else
    echo "bench-ab: $2 is neither a whitted executable nor a directory holding whitted.frag.glsl" >&2; exit 2
  fi
  printf -v "exe_$1" '%s' "$exe"; printf -v "shaders_$1" '%s' "$shaders"
}
side a "$a"; side b "$b"
opts=("$@")
[ ${#opts[@]} -gt 0 ] || opts=(scenes/seed.json --width 640 --height 480 --depths 0,2,8 --aa 1
                               --min-weights 0,1/255 --specialize on,off --frames 3 --warmup 1)
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
echo "A: $exe_a with $shaders_a"
echo "B: $exe_b with $shaders_b"
echo "load before: $(uptime | sed 's/.*load average/load average/')"
for r in $(seq "$rounds"); do
  for v in $([ $((r % 2)) -eq 1 ] && echo "a b" || echo "b a"); do
    exe="exe_$v"; shaders="shaders_$v"
    WHITTED_SHADER_DIR="${!shaders}" "${!exe}" bench "${opts[@]}" --json >"$tmp/$v$r.json" 2>"$tmp/$v$r.log" || { cat "$tmp/$v$r.log" >&2; exit 1; }
  done
done
echo "load after:  $(uptime | sed 's/.*load average/load average/')"
python3 - "$tmp" "$rounds" <<'PY'
import json, random, statistics, sys
tmp, rounds = sys.argv[1], int(sys.argv[2])
def load(v):
    out = {}
    for r in range(1, rounds + 1):
        for p in json.load(open(f"{tmp}/{v}{r}.json"))["points"]:
            key = (p["scene"], p["width"], p["height"], p["depth"], p["aa"], p["min_weight"], p["specialize"])
            out.setdefault(key, []).append(p["frames_ms"])
    return out
A, B = load("a"), load("b")
rng = random.Random(1)
print(f"{'point':<40} {'A ms':>8} {'B ms':>8} {'B/A':>7}  {'95% interval':>13}   ({rounds} paired rounds)")
for k in A:
    ratios = [statistics.median(b) / statistics.median(a) for a, b in zip(A[k], B[k])]
    boot = sorted(statistics.median(rng.choices(ratios, k=len(ratios))) for _ in range(2000))
    ma = statistics.median(x for f in A[k] for x in f)
    mb = statistics.median(x for f in B[k] for x in f)
    name = f"{k[0].rsplit('/', 1)[-1]} {k[1]}x{k[2]} d{k[3]} w{k[5]:.4g}{'' if k[6] else ' generic'}"
    print(f"{name:<40} {ma:8.2f} {mb:8.2f} {statistics.median(ratios):7.3f}  {boot[50]:.3f}-{boot[1949]:.3f}")
PY
