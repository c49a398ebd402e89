#!/usr/bin/env python3
"""The hostile-input suite (docs/hardening.md): generated cases, every
promise checked on each.

    run_hostile.py --whitted build/bin/whitted --source . --group render [--jobs 2] [-k NAME] [--keep] [--list]

Prints every failing case (command line, status, stderr, the promises it
broke) and a summary; exits 1 if any case failed. Cases run in a temporary
directory it creates (one subdirectory a case) and removes unless --keep.
"""
import argparse
import concurrent.futures
import os
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import cases as C  # noqa: E402
import harness  # noqa: E402
from subcommands import Ctx  # noqa: E402


def make_pool(ctx, runner, group):
    """Shared inputs that take a whitted run to make: a valid bench.json."""
    if group != "bench":
        return None
    d = os.path.join(ctx.pool, "bench-src")
    os.mkdir(d)
    import craft
    craft.write(os.path.join(d, "scene.json"), craft.scene_text())
    argv = [runner.whitted, "bench", "scene.json", "--depths", "1", "--aa", "1", "--min-weights", "0", "--specialize",
            "on", "--frames", "1", "--warmup", "0", "--width", "8", "--height", "8", "--out", "bo"]
    p = subprocess.run(argv, cwd=d, stdin=subprocess.DEVNULL, capture_output=True, timeout=120 * runner.time_scale)
    src = os.path.join(d, "bo", "bench.json")
    if p.returncode != 0 or not os.path.exists(src):
        return "could not make a valid bench.json (status %d): %s" % (p.returncode, harness.visible(p.stderr, 5))
    shutil.copy(src, os.path.join(ctx.pool, "bench-valid.json"))
    return None


def remove_tree(path):
    def fix(func, p, _):
        try:
            os.chmod(os.path.dirname(p), 0o755)
            os.chmod(p, 0o755)
        except OSError:
            pass
        try:
            if os.path.isdir(p) and not os.path.islink(p):
                shutil.rmtree(p, ignore_errors=True)
            else:
                os.unlink(p)
        except OSError:
            pass
    for root, dirs, files in os.walk(path):
        for n in dirs:
            try:
                p = os.path.join(root, n)
                if not os.path.islink(p):
                    os.chmod(p, 0o755)
            except OSError:
                pass
    shutil.rmtree(path, onerror=fix)


def report(r, runner):
    c = r.case
    out = ["FAIL %s   [%s]" % (c.name, c.cls),
           "  setup:   " + c.what,
           "  command: " + runner.display(c, r.directory).replace("{CASE_DIR}", r.directory),
           "  stdin:   " + ("/dev/null" if c.stdin == "null" else "a pipe that never sends"),
           "  result:  status %s%s in %.1f s, peak memory %.0f MiB" % (
               r.status, " (signal %d)" % r.signalled if r.signalled else "", r.seconds, r.memory_mb)]
    if r.stderr:
        out.append("  stderr:  " + harness.visible(r.stderr, 12).replace("\n", "\n           "))
    for why in r.reasons:
        out.append("  broke:   " + why)
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--whitted", required=True)
    ap.add_argument("--source", required=True, help="the repository root (read only)")
    ap.add_argument("--group", required=True, choices=C.GROUPS)
    ap.add_argument("--jobs", type=int, default=int(os.environ.get("WHITTED_HOSTILE_JOBS", "2")))
    ap.add_argument("--time-scale", type=float, default=float(os.environ.get("WHITTED_HOSTILE_TIME_SCALE", "1")),
                    help="multiply every time limit (3 under ASan)")
    ap.add_argument("--memory-mb", type=int, default=3072, help="kill a case whose processes grow past this")
    ap.add_argument("-k", dest="only", action="append", default=[], help="run only cases whose name contains this")
    ap.add_argument("--keep", action="store_true", help="keep the work directory")
    ap.add_argument("--list", action="store_true", help="list the cases and exit")
    ap.add_argument("--verbose", action="store_true", help="print every case, passed or not")
    args = ap.parse_args()

    # Children must get the default actions of the signals the signal cases send,
    # even when this runs in the background (where SIGINT is ignored) or under nohup.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    for s in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, signal.SIG_DFL)

    whitted = os.path.abspath(args.whitted)
    work = tempfile.mkdtemp(prefix="whitted-hostile-%s-" % args.group)
    os.chmod(work, stat.S_IRWXU)
    pool = os.path.join(work, "pool")
    os.mkdir(pool)
    ctx = Ctx(os.path.abspath(args.source), pool)
    runner = harness.Runner(whitted, work, args.time_scale, args.memory_mb)
    runner.env.pop("DISPLAY", None)
    runner.env.pop("WAYLAND_DISPLAY", None)
    all_cases = C.build(args.group, ctx)
    names = [c.name for c in all_cases]
    dupes = {n for n in names if names.count(n) > 1}
    if dupes:
        print("harness: duplicate case names: %s" % sorted(dupes))
        return 1
    todo = [c for c in all_cases if not args.only or any(o in c.name for o in args.only)]
    if args.list:
        for c in todo:
            print("%-70s %s" % (c.name, " ".join(harness.quote(a) for a in c.argv)))
        print("%d cases" % len(todo))
        return 0

    start = time.monotonic()
    failures, skipped, timed, by_cls = [], [], [], {}
    pool_problem = None
    try:
        pool_problem = make_pool(ctx, runner, args.group)
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as ex:
            for r in ex.map(runner.run, todo):
                c = r.case
                total, failed = by_cls.get(c.cls, (0, 0))
                by_cls[c.cls] = (total + 1, failed + (1 if r.failed else 0))
                if r.skipped:
                    skipped.append(r)
                    print("SKIP %s: %s" % (c.name, r.skipped))
                elif r.failed:
                    failures.append(r)
                    print(report(r, runner), flush=True)
                elif args.verbose:
                    print("ok   %s (%.1f s, status %s)" % (c.name, r.seconds, r.status), flush=True)
                if c.timed and not r.skipped:
                    timed.append(r)
    finally:
        if args.keep:
            print("work directory kept: %s" % work)
        else:
            remove_tree(work)
    elapsed = time.monotonic() - start
    if timed:
        print("\ntimes of the size-related cases (whatever the outcome):")
        for r in timed:
            print("  %6.1f s  %6.0f MiB  status %-4s %s" % (r.seconds, r.memory_mb, r.status, r.case.name))
    print("\nby class (cases, failed):")
    for cls in sorted(by_cls):
        print("  %-22s %4d %4d" % (cls, by_cls[cls][0], by_cls[cls][1]))
    if pool_problem:
        print("harness: " + pool_problem)
    print("\nhostile.%s: %d cases, %d failed, %d skipped, %.0f s (jobs %d, time scale %g)%s" % (
        args.group, len(todo), len(failures), len(skipped), elapsed, args.jobs, args.time_scale,
        "" if args.keep else "; rerun one with -k NAME --keep to inspect its directory"))
    return 1 if failures or pool_problem else 0


if __name__ == "__main__":
    sys.exit(main())
