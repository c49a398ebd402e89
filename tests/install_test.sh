#!/bin/bash
# cmake --install into a temporary prefix, then the installed whitted (and
# the build tree's) run from a directory that is neither: render, a stress
# case, a check and a tiny bench must find their shaders, scenes, suite
# and exercises by themselves. Usage: install_test.sh CMAKE BUILD_DIR WHITTED
set -u
cmake=$1 build=$2 built=$3
tmp=$(mktemp -d "${TMPDIR:-/tmp}/whitted-install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
# Runs a command in $tmp/elsewhere, which holds nothing of whitted's.
run() {
    local what=$1
    shift
    # Once more when only LeakSanitizer's own tracer crashed at exit (asan
    # preset, google/sanitizers#1353; run_whitted.hpp does the same).
    if ! (cd "$tmp/elsewhere" && "$@") >"$tmp/out" 2>"$tmp/err" &&
        ! { grep -q "LeakSanitizer has encountered a fatal error" "$tmp/err" &&
            (cd "$tmp/elsewhere" && "$@") >"$tmp/out" 2>"$tmp/err"; }; then
        fail "$what exited $? ($*): $(head -c 2000 "$tmp/err")"
        return 1
    fi
}

"$cmake" --install "$build" --prefix "$prefix" >"$tmp/install.log" || { cat "$tmp/install.log"; exit 1; }
mkdir -p "$tmp/elsewhere"
for f in bin/whitted lib/libwhitted_oiio.so share/whitted/shaders/whitted.frag.glsl share/whitted/shaders/lib \
    share/whitted/shaders/exercises/exercises.json share/whitted/scenes/seed.json share/whitted/scenes/stress/suite.json \
    share/whitted/scenes/exercises share/whitted/scenes/panoramas; do
    [ -e "$prefix/$f" ] || fail "not installed: $f"
done

for whitted in "$prefix/bin/whitted" "$built"; do
    run "render ($whitted)" "$whitted" render "$prefix/share/whitted/scenes/courtyard.json" --width 16 --height 12 -o frame.png &&
        [ -s "$tmp/elsewhere/frame.png" ] || fail "render wrote no frame.png"
    rm -f "$tmp/elsewhere/frame.png"
    run "stress --case ($whitted)" "$whitted" stress --case scale-1 && grep -q "scale-1 .* pass" "$tmp/out" ||
        fail "stress --case scale-1 did not pass: $(cat "$tmp/out")"
    run "bench ($whitted)" "$whitted" bench --depths 0 --aa 1 --min-weights 0 --specialize on --width 8 --height 6 \
        --frames 1 --warmup 0 && grep -q "^seed " "$tmp/out" && grep -q "^courtyard " "$tmp/out" &&
        grep -q "^nested " "$tmp/out" || fail "bench with the default scenes: $(cat "$tmp/out")"
done

# The installed program uses the installed data, not the source tree's.
run "check --list" "$prefix/bin/whitted" check --list &&
    grep -q "share/whitted/shaders/exercises/01-ray-casting.glsl" "$tmp/out" || fail "check --list: $(cat "$tmp/out")"
solution=$prefix/share/whitted/shaders/exercises/solutions/01-ray-casting.glsl
run "check" "$prefix/bin/whitted" check 1 "$solution" --out "$tmp/elsewhere/check" && grep -q "PASS" "$tmp/out" ||
    fail "check 1 of the solution: $(cat "$tmp/out")"
# WHITTED_SHADER_DIR moves the build tree's program onto the installed data too.
run "WHITTED_SHADER_DIR" env WHITTED_SHADER_DIR="$prefix/share/whitted/shaders" "$built" check --list &&
    grep -q "share/whitted/shaders/exercises" "$tmp/out" || fail "WHITTED_SHADER_DIR is not followed: $(cat "$tmp/out")"

# An installation that lost its shader library is the machine's fault (3),
# named as such, whatever the command: never the user's input (1).
mv "$prefix/share/whitted/shaders/lib" "$prefix/share/whitted/shaders/lib.moved"
for args in "render $prefix/share/whitted/scenes/seed.json -o broken.png" "check 1 $solution --json" "exercise 1 copy"; do
    # shellcheck disable=SC2086
    (cd "$tmp/elsewhere" && "$prefix/bin/whitted" $args) >"$tmp/out" 2>"$tmp/err"
    status=$?
    [ "$status" -eq 3 ] && grep -q "installation is incomplete" "$tmp/err" ||
        fail "whitted $args without shaders/lib: status $status (want 3): $(head -c 600 "$tmp/err")"
done
mv "$prefix/share/whitted/shaders/lib.moved" "$prefix/share/whitted/shaders/lib"

[ "$failures" -eq 0 ] && echo "install: every check passed"
exit $((failures > 0))
