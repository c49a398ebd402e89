#!/usr/bin/env bash
# Runs the scene fuzzer for a fixed time budget (docs/hardening.md):
#   tests/fuzz/run.sh SECONDS
# Builds nothing: build it first with
#   cmake --preset fuzz && cmake --build --preset fuzz
# The seed corpus (tests/fuzz/corpus) is copied into a temporary directory, so
# the repository is never written to. Exits non-zero on any finding (crash,
# sanitizer report, leak, timeout, out-of-memory); the reproducing inputs are
# printed and kept in $FUZZ_ARTIFACTS (default: a directory named on stderr).
# Environment: FUZZER (the binary; default build-fuzz/bin/scene_fuzzer),
# FUZZ_ARTIFACTS (where findings are copied), FUZZ_ARGS (extra libFuzzer flags).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
if [ "$#" -ne 1 ] || ! [[ "$1" =~ ^[0-9]+$ ]] || [ "$1" -lt 1 ]; then
  echo "usage: $0 SECONDS" >&2
  exit 2
fi
seconds="$1"
fuzzer="${FUZZER:-$root/build-fuzz/bin/scene_fuzzer}"
if [ ! -x "$fuzzer" ]; then
  echo "$0: $fuzzer not found; build it: cmake --preset fuzz && cmake --build --preset fuzz" >&2
  exit 2
fi

work="$(mktemp -d "${TMPDIR:-/tmp}/whitted-fuzz-run.XXXXXX")"
trap 'rm -rf "$work"' EXIT
mkdir "$work/corpus" "$work/artifacts"
cp "$here"/corpus/* "$work/corpus/"

# Leaks count as findings; UBSan reports are fatal (the build also has
# -fno-sanitize-recover=undefined).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

status=0
# Run inside the work directory, so nothing the fuzzer writes lands elsewhere.
(cd "$work" && "$fuzzer" corpus \
   -dict="$here/scene.dict" \
   -max_total_time="$seconds" -max_len=4096 -timeout=5 -rss_limit_mb=2048 \
   -artifact_prefix="$work/artifacts/" -print_final_stats=1 ${FUZZ_ARGS:-}) || status=$?

findings=("$work"/artifacts/*)
if [ "$status" -ne 0 ] || [ -e "${findings[0]}" ]; then
  echo "$0: the fuzzer reported a finding (exit status $status)" >&2
  if [ -e "${findings[0]}" ]; then
    keep="${FUZZ_ARTIFACTS:-$(mktemp -d "${TMPDIR:-/tmp}/whitted-fuzz-findings.XXXXXX")}"
    mkdir -p "$keep"
    cp "${findings[@]}" "$keep/"
    for f in "${findings[@]}"; do
      echo "--- $(basename "$f") ($(wc -c <"$f") bytes), base64:" >&2
      head -c 4096 "$f" | base64 >&2
    done
    echo "$0: reproducers kept in $keep; replay one with: $fuzzer FILE" >&2
  fi
  exit 1
fi
echo "$0: no findings in ${seconds}s"
