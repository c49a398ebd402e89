#!/usr/bin/env bash
# Times POV-Ray 3.7 and whitted on the same frame: scenes/seed.json at
# 640x480, depth 8, min_weight 1/255 (POV-Ray's adc_bailout), no AA, two
# threads for POV-Ray (+WT2); whitted on whatever GL it finds. Prints the
# median of RUNS runs of each, the ratio, and how far apart the two pictures
# are. Needs `apt-get install povray` (not a dependency of the build or the
# tests). Run from the repository root, under the lock other heavy jobs use:
#   flock /tmp/whitted-cpu.lock scripts/povray-compare.sh [RUNS]
set -euo pipefail
runs="${1:-5}"
whitted="${WHITTED:-build/bin/whitted}"
command -v povray >/dev/null || { echo "povray-compare: povray not found (apt-get install -y povray)" >&2; exit 3; }
[ -x "$whitted" ] || { echo "povray-compare: $whitted not found (build first, or set WHITTED)" >&2; exit 3; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

echo "load before: $(uptime | sed 's/.*load average/load average/')"
for i in $(seq "$runs"); do
  # POV-Ray prints "Trace Time: ... (0.553 seconds)" on stderr; +FN File_Gamma=1: linear PNG, like whitted's.
  povray +Iscenes/bench/seed.pov +O"$tmp/pov.png" +W640 +H480 -A +WT2 -D +FN File_Gamma=1.0 2>"$tmp/pov.log" >/dev/null
  sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$tmp/pov.log" >>"$tmp/pov.s"
  "$whitted" render scenes/seed.json --min-weight 0.00392 -o "$tmp/whitted.png" --json |
    sed -n 's/.*"frame_ms":\([0-9.]*\).*/\1/p' >>"$tmp/whitted.ms"
done
echo "load after:  $(uptime | sed 's/.*load average/load average/')"
pov_s="$(median <"$tmp/pov.s")"
whitted_ms="$(median <"$tmp/whitted.ms")"
grep -E "^(Rays|Shadow Ray Tests|Reflected Rays|Refracted Rays):" "$tmp/pov.log" | sed 's/^/povray: /' || true
echo "povray:  trace time, median of $runs: $pov_s s (runs: $(tr '\n' ' ' <"$tmp/pov.s"))"
echo "whitted: frame_ms, median of $runs: $whitted_ms ms (runs: $(tr '\n' ' ' <"$tmp/whitted.ms"))"
awk -v p="$pov_s" -v w="$whitted_ms" 'BEGIN { printf "ratio:   whitted is %.2fx faster than POV-Ray (target: 5x)\n", p * 1000 / w }'
"$whitted" compare "$tmp/pov.png" "$tmp/whitted.png" | grep -E "^(mean|off > 2)" | sed 's/^/picture: POV-Ray against whitted, /'
