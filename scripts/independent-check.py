#!/usr/bin/env python3
"""How far the checker can be trusted on files it was not designed for
(docs/teaching.md, "How far the checker can be trusted"): grades
tests/exercises/independent/ (written from the student's text alone, each
with the verdict its author meant in cases.json) and prints the wrong
verdicts and the first hints that do not name the faulty function.

    scripts/independent-check.py [--whitted build/bin/whitted] [--jobs 2] [--set independent2] [--regression]

Exits 1 when any verdict is wrong. Takes about 5 minutes on 2 cores.
"""
import argparse
import collections
import json
import os
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
source = os.path.dirname(here)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--whitted", default=os.path.join(source, "build", "bin", "whitted"))
    ap.add_argument("--jobs", default="2")
    ap.add_argument("--set", default="independent",
                    help="the folder under tests/exercises: independent (the first set), independent2, independent3 or independent4")
    ap.add_argument("--regression", action="store_true",
                    help="exit 1 only when a verdict differs from the one recorded: the meant one, or for a case "
                         "marked \"known_miss\" the opposite (the checker's known misjudgement, which must stay known)")
    args = ap.parse_args()
    folder = os.path.join(source, "tests", "exercises", args.set)
    with open(os.path.join(folder, "cases.json")) as f:
        cases = json.load(f)["cases"]
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "book")
        p = subprocess.run([args.whitted, "grade", folder, "--out", out, "--jobs", args.jobs, "--quiet"],
                           capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit("grade failed (status %d): %s" % (p.returncode, p.stderr))
        with open(os.path.join(out, "gradebook.json")) as f:
            rows = {r["file"]: r for r in json.load(f)["submissions"]}
    table = collections.defaultdict(collections.Counter)
    wrong, vague = [], []
    for c in cases:
        r = rows.get(c["file"])
        got = r["result"] if r else "missing"
        kind = "right" if c["verdict"] == "pass" else "wrong"
        ok = got == c["verdict"]
        table[c["exercise"]][kind, ok] += 1
        if not ok:
            wrong.append("%s: meant %s, got %s (%s) -- %s" % (c["file"], c["verdict"], got, r and r["failing"], c["mistake"]))
        elif kind == "wrong":
            names = [n.strip() for n in c["function"].replace("/", ",").split(",") if n.strip()]
            if not any(n in r["failing"] or n in r["first_hint"] for n in names):
                vague.append("%s (%s): %s: %s" % (c["file"], c["function"], r["failing"], r["first_hint"][:140]))
    print("exercise  right files (pass / fail)  wrong files (fail / pass)")
    for e in sorted(table):
        t = table[e]
        print("%8d  %10d / %-14d %10d / %d" % (e, t["right", True], t["right", False], t["wrong", True], t["wrong", False]))
    print("\nwrong verdicts (%d):" % len(wrong))
    for w in wrong:
        print("  " + w)
    print("\ncaught mistakes whose first hint does not name the function (%d):" % len(vague))
    for v in vague:
        print("  " + v)
    if not args.regression:
        return 1 if wrong else 0
    # The recorded outcome: the meant verdict, or its opposite for a known miss.
    changed = []
    for c in cases:
        r = rows.get(c["file"])
        got = r["result"] if r else "missing"
        recorded = c["verdict"] if not c.get("known_miss") else ("fail" if c["verdict"] == "pass" else "pass")
        if got != recorded:
            changed.append("%s: recorded %s%s, got %s (%s)" % (c["file"], recorded, " (a known miss)" if c.get("known_miss") else "",
                                                            got, r and r["failing"]))
    print("\nverdicts that differ from the recorded ones (%d):" % len(changed))
    for c in changed:
        print("  " + c)
    return 1 if changed else 0


if __name__ == "__main__":
    sys.exit(main())
