#!/usr/bin/env bash
# Times POV-Ray 3.7 and whitted on the same frame: scenes/seed.json at
# 640x480, depth 8, min_weight 1/255 (POV-Ray's adc_bailout), no AA, two
# threads for POV-Ray (+WT2); whitted on whatever GL it finds. Runs the two
# in turn, RUNS times, and prints for each the median of three times: the
# frame (POV-Ray's trace time, whitted's frame_ms), the process (the whole
# command, wall clock, from exec to exit) and the start-up (process minus
# frame: loading, parsing, context, compilation, writing the PNG); then the
# ratios and how far apart the two pictures are. Needs `apt-get install povray` (not a dependency of the build or the
# tests). Run from the repository root, under the lock other heavy jobs use:
#   flock "$LOCK" scripts/povray-compare.sh [RUNS]   (LOCK: the lock file those jobs share)
set -euo pipefail
runs="${1:-5}"
whitted="${WHITTED:-build/bin/whitted}"
command -v povray >/dev/null || { echo "povray-compare: povray not found (apt-get install -y povray)" >&2; exit 3; }
[ -x "$whitted" ] || { echo "povray-compare: $whitted not found (build first, or set WHITTED)" >&2; exit 3; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

now_ms() { echo $(( $(date +%s%N) / 1000000 )); }
echo "load before: $(uptime | sed 's/.*load average/load average/')"
for i in $(seq "$runs"); do
  # POV-Ray prints "Trace Time: ... (0.553 seconds)" on stderr; +FN File_Gamma=1: linear PNG, like whitted's.
  t0="$(now_ms)"
  povray +Iscenes/bench/seed.pov +O"$tmp/pov.png" +W640 +H480 -A +WT2 -D +FN File_Gamma=1.0 2>"$tmp/pov.log" >/dev/null
  t1="$(now_ms)"
  "$whitted" render scenes/seed.json --min-weight 0.00392 -o "$tmp/whitted.png" --json >"$tmp/whitted.json"
  t2="$(now_ms)"
  pov_frame="$(sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$tmp/pov.log")"
  whitted_frame="$(sed -n 's/.*"frame_ms":\([0-9.]*\).*/\1/p' "$tmp/whitted.json")"
  echo "$pov_frame" | awk '{ print $1 * 1000 }' >>"$tmp/pov.frame"
  echo $((t1 - t0)) >>"$tmp/pov.process"
  awk -v p=$((t1 - t0)) -v f="$pov_frame" 'BEGIN { print p - f * 1000 }' >>"$tmp/pov.startup"
  echo "$whitted_frame" >>"$tmp/whitted.frame"
  echo $((t2 - t1)) >>"$tmp/whitted.process"
  awk -v p=$((t2 - t1)) -v f="$whitted_frame" 'BEGIN { print p - f }' >>"$tmp/whitted.startup"
done
echo "load after:  $(uptime | sed 's/.*load average/load average/')"
grep -E "^(Rays|Shadow Ray Tests|Reflected Rays|Refracted Rays):" "$tmp/pov.log" | sed 's/^/povray: /' || true
runs_of() { tr '\n' ' ' <"$1" | awk '{ for (i = 1; i <= NF; ++i) printf "%.0f ", $i }'; }
for who in povray whitted; do
  f="$tmp/whitted"; [ "$who" = povray ] && f="$tmp/pov"
  printf '%-8s frame   %8.1f ms  (median of %s: %s)\n' "$who:" "$(median <"$f.frame")" "$runs" "$(runs_of "$f.frame")"
  printf '%-8s process %8.1f ms  (%s)\n' "" "$(median <"$f.process")" "$(runs_of "$f.process")"
  printf '%-8s start-up%8.1f ms  (process - frame: %s)\n' "" "$(median <"$f.startup")" "$(runs_of "$f.startup")"
done
awk -v pf="$(median <"$tmp/pov.frame")" -v wf="$(median <"$tmp/whitted.frame")" \
    -v pp="$(median <"$tmp/pov.process")" -v wp="$(median <"$tmp/whitted.process")" 'BEGIN {
  printf "ratio:   frame: whitted is %.2fx faster than POV-Ray (target: 10x)\n", pf / wf
  printf "ratio:   process: whitted is %.2fx faster than POV-Ray (target: 4x)\n", pp / wp }'
"$whitted" compare "$tmp/pov.png" "$tmp/whitted.png" | grep -E "^(mean|off > 2)" | sed 's/^/picture: POV-Ray against whitted, /'
