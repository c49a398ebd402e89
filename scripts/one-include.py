#!/usr/bin/env python3
"""Converts exercise files written against the old form, which listed the
tracer's library files one by one (#include "lib/scene.glsl", ...), to the
one-include form (docs/exercises.md): the exercise's #define lines where the
first include was, no other include, and one #include "whitted.frag.glsl" at
the end. Only the include lines change; every other line stays as it is.

    scripts/one-include.py EXERCISE FILE...     (EXERCISE: 1 to 8; rewrites the files)

Exercise 8's old files wrote main() only: they bring WHITTED_OWN_MAIN, and the
tracer's sample_position() is used."""
import re
import sys

INTRO = ["// The tracer (shaders/whitted.frag.glsl) takes these stages from this file",
         "// instead of its own; keep these lines as they are."]
OWN = {
    1: ["WHITTED_HEADLIGHT", "WHITTED_OWN_CAMERA", "WHITTED_OWN_SPHERE", "WHITTED_OWN_CLOSEST_HIT"],
    2: ["WHITTED_OWN_SHADE"],
    3: ["WHITTED_OWN_SHADOW"],
    4: ["WHITTED_OWN_CHECKER", "WHITTED_OWN_ENVIRONMENT"],
    5: ["WHITTED_OWN_TRACE"],
    6: ["WHITTED_OWN_REFRACTION"],
    7: ["WHITTED_OWN_SHELL"],
    8: ["WHITTED_OWN_MAIN"],
}
INCLUDE = re.compile(r"^\s*#\s*include\b")


def convert(text, exercise):
    lines = text.rstrip("\n").split("\n")
    if not any(INCLUDE.match(l) for l in lines):
        raise ValueError("no #include lines")
    out, placed, removed = [], False, False
    for line in lines:
        if INCLUDE.match(line):
            if not placed:
                out += INTRO + ["#define " + m for m in OWN[exercise]]
                placed = True
            removed = True
            continue
        # A removed include between two blank lines would leave two: keep one.
        if line == "" and removed and out and out[-1] == "":
            continue
        out.append(line)
        removed = removed and line == ""
    return "\n".join(out).rstrip("\n") + "\n\n#include \"whitted.frag.glsl\"\n"


def main(argv):
    if len(argv) < 3 or argv[1] not in {str(n) for n in OWN}:
        sys.stderr.write(__doc__)
        return 2
    for path in argv[2:]:
        with open(path) as f:
            text = f.read()
        with open(path, "w") as f:
            f.write(convert(text, int(argv[1])))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
