#!/usr/bin/env python3
"""How specific each probe case is: grades the project's plausible mistakes
(tests/exercises/submissions, independent, independent2 and independent3, each file's
meant verdict from submissions.json or cases.json) and counts, for every
probe case, how many of the wrong files fail it. Writes
shaders/exercises/probes/case-counts.json, from which `whitted check` takes
its first hint: of the failing cases of the first failing function, the one
that the fewest mistakes fail (docs/teaching.md, "Hints and the order the
checker picks them").

    scripts/rank-probe-cases.py [--whitted build/bin/whitted] [--jobs 2]

Rerun it when probe cases change: the test exercise.CaseCounts fails while
the counts no longer match the probe files. Takes about 4 minutes on 2 cores.
"""
import argparse
import collections
import json
import os
import re
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
source = os.path.dirname(here)
exercises_dir = os.path.join(source, "shaders", "exercises")


def read_commented_json(path):
    with open(path) as f:
        return json.loads(re.sub(r"^\s*//.*$", "", f.read(), flags=re.M))


def meant_verdicts():
    """{(set, file): verdict} for every file of the three sets."""
    out = {}
    for s in read_commented_json(os.path.join(source, "tests", "exercises", "submissions.json"))["submissions"]:
        out["submissions", s["file"]] = s["verdict"]
    for name in ("independent", "independent2", "independent3"):
        for c in read_commented_json(os.path.join(source, "tests", "exercises", name, "cases.json"))["cases"]:
            out[name, c["file"]] = c["verdict"]
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--whitted", default=os.path.join(source, "build", "bin", "whitted"))
    ap.add_argument("--jobs", default="2")
    args = ap.parse_args()
    probe_file = {e["number"]: os.path.basename(e["probes"])
                  for e in read_commented_json(os.path.join(exercises_dir, "exercises.json"))["exercises"] if "probes" in e}
    meant = meant_verdicts()
    counts = {}   # probe file -> [[count per case] per function entry]
    mistakes = 0
    with tempfile.TemporaryDirectory() as tmp:
        for name in ("submissions", "independent", "independent2", "independent3"):
            out = os.path.join(tmp, name)
            folder = os.path.join(source, "tests", "exercises", name)
            p = subprocess.run([args.whitted, "grade", folder, "--out", out, "--jobs", args.jobs, "--quiet"],
                               capture_output=True, text=True)
            if p.returncode != 0:
                sys.exit("grade %s failed (status %d): %s" % (name, p.returncode, p.stderr))
            with open(os.path.join(out, "gradebook.json")) as f:
                rows = json.load(f)["submissions"]
            for r in rows:
                if meant.get((name, r["file"])) != "fail" or not isinstance(r.get("check"), dict):
                    continue
                mistakes += 1
                entries = counts.setdefault(probe_file[r["exercise"]], [])
                for k, p in enumerate(r["check"].get("probes", [])):
                    while len(entries) <= k:
                        entries.append([])
                    if len(entries[k]) < p["cases"]:
                        entries[k] += [0] * (p["cases"] - len(entries[k]))
                    for failure in p["failures"]:
                        entries[k][failure["case"]] += 1
    with open(os.path.join(exercises_dir, "probes", "case-counts.json"), "w") as f:
        json.dump({"written_by": "scripts/rank-probe-cases.py",
                   "what": "per probe file, per function entry, how many of the recorded wrong files fail each case",
                   "mistakes": mistakes, "files": counts}, f, indent=1)
        f.write("\n")
    print("%d mistakes counted over %d probe files" % (mistakes, len(counts)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
