#!/usr/bin/env python3
"""The project's mutation check of the shaders (issue 27).

For each single-edit mutant of tests/shader_mutants.json: copy shaders/ to a
temporary folder, apply the edit (it must apply exactly once: an edit that no
longer applies is an error, not a skip), and run the GL tests against the
copy through WHITTED_SHADER_DIR. A mutant is

  killed    when a test fails (or runs past its time limit),
  survived  when every test passes,
  invalid   when the mutated tracer does not compile (`whitted render`
            says "does not compile" for the seed scene): a broken edit, not
            a change of behaviour.

The tests are the test binaries and gtest filters listed under "tests" in the
mutant list, in that order: every suite that judges what the shaders compute
(pictures against the CPU reference, bits against other programs, ray
counts, the exercises' probes, the viewer's programs), none of those that
judge only the host (command line, files, grading). CTest's stress.* cases
run as one `whitted stress`. A mutant's tests stop at the first failure.

Every mutant marked "equivalent" must survive (its reason says why it
cannot change a picture); every other one must be killed. Exit status: 0
when both hold, 1 when not, 2 on an error (an edit that does not apply, a
shaders/lib file without a mutant, the unmutated copy failing its tests).

  scripts/mutate-shaders.py                  # every mutant (about an hour on 2 cores)
  scripts/mutate-shaders.py --fast           # the ten marked "fast"
  scripts/mutate-shaders.py --only trace-entering-le --keep-going
  scripts/mutate-shaders.py --check          # only that every edit applies exactly once
"""
import argparse
import datetime
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load(path):
    with open(path, encoding="utf-8") as f:
        doc = json.load(f)
    ids = [m["id"] for m in doc["mutants"]]
    dupes = sorted({i for i in ids if ids.count(i) > 1})
    if dupes:
        raise SystemExit("error: duplicate mutant ids: " + ", ".join(dupes))
    return doc


def check_edits(mutants, shaders):
    """Every edit applies exactly once; every file of shaders/lib has a mutant."""
    errors = []
    for m in mutants:
        path = os.path.join(shaders, m["file"])
        if not os.path.isfile(path):
            errors.append(f"{m['id']}: {m['file']} does not exist")
            continue
        with open(path, encoding="utf-8") as f:
            n = f.read().count(m["from"])
        if n != 1:
            errors.append(f"{m['id']}: the 'from' text occurs {n} times in {m['file']}, not once")
        if m["from"] == m["to"]:
            errors.append(f"{m['id']}: 'from' and 'to' are the same")
    covered = {m["file"] for m in mutants}
    for name in sorted(os.listdir(os.path.join(shaders, "lib"))):
        if name.endswith(".glsl") and "lib/" + name not in covered:
            errors.append(f"lib/{name} has no mutant")
    return errors


def mutated_copy(shaders, mutant, into):
    dst = os.path.join(into, "shaders")
    shutil.copytree(shaders, dst)
    # The exercises' manifest names its scenes as ../../scenes/: they go beside the copy.
    shutil.copytree(os.path.join(ROOT, "scenes"), os.path.join(into, "scenes"))
    if mutant is not None:
        path = os.path.join(dst, mutant["file"])
        with open(path, encoding="utf-8") as f:
            text = f.read()
        assert text.count(mutant["from"]) == 1
        with open(path, "w", encoding="utf-8") as f:
            f.write(text.replace(mutant["from"], mutant["to"]))
    return dst


def run(argv, env, log, timeout):
    """Runs one test command; returns 'pass', 'fail' or 'timeout'."""
    with open(log, "w", encoding="utf-8") as out:
        try:
            r = subprocess.run(argv, cwd=ROOT, env=env, stdout=out, stderr=subprocess.STDOUT, timeout=timeout)
        except subprocess.TimeoutExpired:
            return "timeout"
    # A filter that matches nothing passes in gtest: the list is stale, not the mutant dead.
    with open(log, encoding="utf-8", errors="replace") as f:
        if "[==========] 0 tests from 0 test suites ran" in f.read():
            raise SystemExit(f"ERROR {' '.join(argv[1:]) or argv[0]} runs no test: update the \"tests\" of the mutant list")
    return "pass" if r.returncode == 0 else "fail"


def first_failure_line(log):
    try:
        with open(log, encoding="utf-8", errors="replace") as f:
            for line in f:
                if "Failure" in line or "FAIL" in line or "error" in line.lower():
                    return line.strip()[:160]
    except OSError:
        pass
    return ""


def judge(mutant, args, tests, shaders, work, logs):
    """Runs the tests on one mutant (None: the unmutated copy)."""
    name = mutant["id"] if mutant else "baseline"
    tmp = tempfile.mkdtemp(prefix="mutant-", dir=work)
    try:
        env = dict(os.environ, WHITTED_SHADER_DIR=mutated_copy(shaders, mutant, tmp))
        os.makedirs(os.path.join(logs, name), exist_ok=True)
        # Invalid: the tracer itself no longer compiles.
        probe = os.path.join(logs, name, "compile.log")
        r = subprocess.run([os.path.join(args.build, "bin", "whitted"), "render", "scenes/seed.json", "--width", "8",
                            "--height", "8", "-o", os.path.join(tmp, "probe.png")],
                           cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=300)
        with open(probe, "w", encoding="utf-8") as f:
            f.write(r.stdout)
        if r.returncode != 0 and "does not compile" in r.stdout:
            return {"status": "invalid", "by": "compile", "detail": first_failure_line(probe)}
        failed = []
        for t in tests:
            argv = [os.path.join(args.build, t["argv"][0])] + t["argv"][1:]
            log = os.path.join(logs, name, t["name"] + ".log")
            outcome = run(argv, env, log, args.timeout)
            if outcome != "pass":
                failed.append({"test": t["name"], "outcome": outcome, "detail": first_failure_line(log)})
                if not args.keep_going:
                    break
        if failed:
            return {"status": "killed", "by": ",".join(f["test"] + ("(timeout)" if f["outcome"] == "timeout" else "") for f in failed),
                    "detail": failed[0]["detail"]}
        return {"status": "survived", "by": "", "detail": ""}
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog=__doc__[__doc__.index("\n\n") + 2:])
    p.add_argument("--build", default=os.path.join(ROOT, "build"), help="the build folder (default: build/)")
    p.add_argument("--mutants", default=os.path.join(ROOT, "tests", "shader_mutants.json"))
    p.add_argument("--fast", action="store_true", help="only the mutants marked fast")
    p.add_argument("--only", nargs="+", metavar="ID", help="only these mutants")
    p.add_argument("--tests", help="comma-separated names of the test commands to run (default: all)")
    p.add_argument("--keep-going", action="store_true", help="run every test on a mutant, not only up to the first failure")
    p.add_argument("--no-baseline", action="store_true", help="skip the run on the unmutated copy")
    p.add_argument("--check", action="store_true", help="only check that every edit applies exactly once")
    p.add_argument("--timeout", type=int, default=900, help="seconds a test command may run (past it: killed)")
    p.add_argument("--logs", help="keep each test's output here (default: a temporary folder, removed)")
    p.add_argument("--json", help="write the results here as JSON")
    args = p.parse_args()
    args.build = os.path.abspath(args.build)

    doc = load(args.mutants)
    shaders = os.path.join(ROOT, "shaders")
    errors = check_edits(doc["mutants"], shaders)
    if errors:
        for e in errors:
            print("ERROR " + e)
        print(f"{len(errors)} error(s): fix tests/shader_mutants.json to match shaders/ (an edit that no longer applies is not skipped)")
        return 2
    mutants = doc["mutants"]
    if args.fast:
        mutants = [m for m in mutants if m.get("fast")]
    if args.only:
        unknown = set(args.only) - {m["id"] for m in mutants}
        if unknown:
            print("ERROR unknown mutant(s): " + ", ".join(sorted(unknown)))
            return 2
        mutants = [m for m in mutants if m["id"] in args.only]
    if args.check:
        print(f"{len(doc['mutants'])} mutants, each applies exactly once; every file of shaders/lib has one")
        return 0
    tests = doc["tests"]
    if args.tests:
        names = args.tests.split(",")
        tests = [t for t in tests if t["name"] in names]
        if len(tests) != len(names):
            print("ERROR unknown test name in --tests; known: " + ", ".join(t["name"] for t in doc["tests"]))
            return 2
    for t in tests:
        if not os.path.isfile(os.path.join(args.build, t["argv"][0])):
            print(f"ERROR {t['argv'][0]} is not built in {args.build}")
            return 2

    started = datetime.datetime.now().astimezone()
    load_before = os.getloadavg()
    t0 = time.monotonic()
    work = tempfile.mkdtemp(prefix="whitted-mutants-")
    logs = os.path.abspath(args.logs) if args.logs else os.path.join(work, "logs")
    # One shader cache for the run: a mutant's programs are compiled once
    # across its test binaries, and nothing lands in the user's cache.
    os.environ["MESA_SHADER_CACHE_DIR"] = os.path.join(work, "mesa-cache")
    print(f"{len(mutants)} mutants, tests: {', '.join(t['name'] for t in tests)}; started {started:%Y-%m-%d %H:%M %Z}, "
          f"load {load_before[0]:.2f}", flush=True)
    results = []
    try:
        if not args.no_baseline:
            b0 = time.monotonic()
            base = judge(None, args, tests, shaders, work, logs)
            print(f"baseline (unmutated copy): {base['status']} in {time.monotonic() - b0:.0f} s {base['by']}", flush=True)
            if base["status"] != "survived":
                print("ERROR the unmutated shaders fail the tests: " + base["detail"])
                return 2
        for i, m in enumerate(mutants, 1):
            m0 = time.monotonic()
            r = judge(m, args, tests, shaders, work, logs)
            r.update(id=m["id"], file=m["file"], equivalent=bool(m.get("equivalent")), seconds=round(time.monotonic() - m0, 1))
            results.append(r)
            note = ""
            if r["equivalent"]:
                note = "  (equivalent, as expected)" if r["status"] == "survived" else "  (marked equivalent: the claim is WRONG)"
            elif r["status"] == "survived":
                note = "  <- SURVIVED: add or sharpen a test"
            by = f" by {r['by']}" if r["by"] else ""
            print(f"[{i:3d}/{len(mutants)}] {r['status']:8s} {m['id']:40s} {m['file']:22s} {r['seconds']:6.0f} s{by}{note}", flush=True)
    finally:
        if not args.logs:
            shutil.rmtree(work, ignore_errors=True)
        else:
            shutil.rmtree(os.path.join(work, "mesa-cache"), ignore_errors=True)
    elapsed = time.monotonic() - t0
    load_after = os.getloadavg()
    count = {s: sum(r["status"] == s for r in results) for s in ("killed", "survived", "invalid")}
    eq_survived = sum(r["status"] == "survived" and r["equivalent"] for r in results)
    bad = [r for r in results if (r["status"] == "survived") != r["equivalent"] or r["status"] == "invalid"]
    print(f"\nkilled {count['killed']}, survived {count['survived']} ({eq_survived} of them equivalent), invalid {count['invalid']} "
          f"of {len(results)} mutants in {elapsed / 60:.1f} min; load average {load_before[0]:.2f} at the start, "
          f"{load_after[0]:.2f} at the end (1 min), {load_after[2]:.2f} (15 min); {os.cpu_count()} CPUs")
    for r in bad:
        print(f"  not as expected: {r['id']}: {r['status']}" + (" (marked equivalent)" if r["equivalent"] else ""))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump({"started": started.isoformat(timespec="seconds"), "minutes": round(elapsed / 60, 1),
                       "load_start": load_before, "load_end": load_after, "cpus": os.cpu_count(),
                       "machine": platform.platform(), "tests": [t["name"] for t in tests], "counts": count,
                       "equivalent_survived": eq_survived, "results": results}, f, indent=1)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
