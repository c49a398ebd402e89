#!/bin/bash
# The committed pictures are what the code makes: scripts/docs-images.sh
# into a temporary directory, then `whitted compare` of each against
# docs/images. Same renderer, same bits; the tolerance (0.05% of the pixels
# off by more than 2 levels, a mean of 0.01 levels) leaves room for another
# llvmpipe's last bits, not for a change to the tracer (the error-bound
# offset moved 0.3% of seed.png's pixels). The window shots (their panel
# shows measured times) and the benchmark plots (measurements) are listed
# and made by the script, but not compared; nor are the browser's screenshots
# (scripts/docs-images.sh --browser: Chromium's fonts and timings are its own). Usage: docs_images_test.sh SOURCE WHITTED
set -u
source=$1 whitted=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/whitted-docs-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
not_compared="viewer.png viewer-cut-short.png course/viewer-course.png bench-seed.svg bench-scaling.svg serve/exercise.png serve/check.png serve/gradebook.png"
make() { WHITTED=$whitted "$source/scripts/docs-images.sh" --no-viewer --out "$tmp/made" >"$tmp/log" 2>&1; }
# Once more when only LeakSanitizer's own tracer crashed at exit (asan preset, google/sanitizers#1353).
make || { grep -q "LeakSanitizer has encountered a fatal error" "$tmp/log" && make; } || { cat "$tmp/log"; exit 1; }
failures=0
cd "$source/docs/images"
for f in $(find . -type f | sed 's|^\./||' | sort); do
    case " $not_compared " in *" $f "*) continue ;; esac
    if [ ! -f "$tmp/made/$f" ]; then
        echo "FAIL: docs/images/$f is made by no command of scripts/docs-images.sh"
        failures=$((failures + 1))
        continue
    fi
    if ! "$whitted" compare "$tmp/made/$f" "$f" --max-over-2 0.0005 --max-mean 0.01 >"$tmp/compare" 2>&1; then
        echo "FAIL: docs/images/$f differs from what the code makes (run scripts/docs-images.sh):"
        cat "$tmp/compare"
        failures=$((failures + 1))
    fi
done
for f in $(cd "$tmp/made" && find . -type f | sed 's|^\./||' | sort); do
    [ -f "$f" ] || { echo "FAIL: scripts/docs-images.sh makes $f, which docs/images lacks"; failures=$((failures + 1)); }
done
[ "$failures" -eq 0 ] && echo "docs images: every picture is what the code makes"
exit $((failures > 0))
