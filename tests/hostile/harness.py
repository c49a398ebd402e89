"""Runs one hostile case and checks every promise of docs/hardening.md on it.

A case runs `whitted` in a fresh directory of its own, which its setup fills
with the inputs. The directory is listed and hashed before and after, so a
modified input, a file left behind on failure, a temporary file, or a
symlink replaced by a regular file all show up, whatever the command.
"""
import hashlib
import os
import re
import shlex
import signal
import stat
import subprocess
import threading
import time
from dataclasses import dataclass, field
from typing import Callable, List, Optional, Sequence

from craft import file_kind

TEMP_RE = re.compile(r"^\..*\.tmp")
SANITIZER_RE = re.compile(rb"ERROR: (Address|Leak|Memory|Thread)Sanitizer|runtime error:|SUMMARY: UndefinedBehaviorSanitizer")
STDERR_CAP = 1 << 20


@dataclass
class Case:
    name: str                       # unique, "subcommand/role/kind"
    cls: str                        # the class, for the summary
    argv: List[str]                 # after `whitted`
    what: str                       # the setup, in words (printed on failure)
    setup: Callable[[str], None] = lambda d: None
    expect: Sequence[int] = (1,)    # allowed exit statuses
    names: Sequence[str] = ()       # on failure stderr must contain one of these
    outputs: Sequence[str] = ()     # files the command may write when it succeeds
    output_dirs: Sequence[str] = ()  # directories whose new content is allowed on success
    keep_links: Sequence[str] = ()  # symlinks that must still be symlinks afterwards
    extra_inputs: Sequence[str] = ()  # absolute paths outside the case directory to hash
    stdin: str = "null"             # "null" or "pipe" (a pipe that never sends)
    timeout: float = 20.0           # seconds, before the time scale
    signal: Optional[tuple] = None  # (signum, "delay", seconds) or (signum, "tempfile", dir)
    xvfb: bool = False
    ctrl: bool = False              # the input holds control characters: check stdout too
    timed: bool = False             # print the run time even when it passes
    progress_re: Optional[str] = None  # stderr lines that are progress, not the message
    report_on_stdout: bool = False  # `check`: a shader that fails is reported in the stdout report
    check: Optional[Callable] = None   # extra check(result) -> [reasons]
    skip: Optional[str] = None      # a reason to skip (printed, counted)


@dataclass
class Result:
    case: Case
    status: Optional[int] = None    # exit status, or 128 + signal for a signal death
    signalled: Optional[int] = None
    seconds: float = 0.0
    stdout: bytes = b""
    stderr: bytes = b""
    timed_out: bool = False
    memory_mb: float = 0.0
    memory_killed: bool = False
    signal_sent: bool = False
    reasons: List[str] = field(default_factory=list)
    directory: str = ""
    skipped: Optional[str] = None

    @property
    def failed(self):
        return bool(self.reasons)


def _hash(path):
    h = hashlib.sha256()
    try:
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
        return h.hexdigest()
    except OSError:
        st = os.lstat(path)
        return "unreadable:%d:%d" % (st.st_size, st.st_mtime_ns)


def snapshot(root):
    """rel path -> (kind, detail): content hash for files, target for links."""
    out = {}
    for dirpath, dirnames, filenames in os.walk(root):
        for name in dirnames + filenames:
            p = os.path.join(dirpath, name)
            rel = os.path.relpath(p, root)
            kind = file_kind(p)
            if kind == "file":
                out[rel] = (kind, _hash(p))
            elif kind == "symlink":
                out[rel] = (kind, os.readlink(p))
            else:
                out[rel] = (kind, "")
    return out


def _session_processes(sid):
    """(pid, rss in MiB) of every live process in session sid."""
    page = os.sysconf("SC_PAGE_SIZE")
    procs = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as f:
                s = f.read()
        except OSError:
            continue
        rest = s[s.rfind(")") + 2:].split()
        if len(rest) > 21 and int(rest[3]) == sid and rest[0] != "Z":
            procs.append((int(entry), int(rest[21]) * page / (1 << 20)))
    return procs


def _comm(pid):
    try:
        with open("/proc/%d/comm" % pid) as f:
            return f.read().strip()
    except OSError:
        return ""


def _reader(stream, sink):
    total = 0
    while True:
        block = stream.read(65536)
        if not block:
            break
        total += len(block)
        if len(sink[0]) < STDERR_CAP:
            sink[0] += block
    sink[1] = total


def quote(arg):
    """Shell quoting that keeps control characters visible: $'\\x1b'."""
    if any(ord(c) < 0x20 or ord(c) == 0x7F for c in arg):
        return "$'" + "".join("\\x%02x" % ord(c) if ord(c) < 0x20 or ord(c) == 0x7F else
                              ("\\'" if c == "'" else "\\\\" if c == "\\" else c) for c in arg) + "'"
    return shlex.quote(arg)


def visible(data, limit=30):
    """Bytes as text with control characters escaped, at most `limit` lines."""
    text = data.decode("utf-8", "backslashreplace")
    text = "".join(c if c == "\n" or (ord(c) >= 0x20 and ord(c) != 0x7F) else "\\x%02x" % ord(c) for c in text)
    lines = text.splitlines()
    if len(lines) > limit:
        lines = lines[:limit] + ["... (%d more lines)" % (len(lines) - limit)]
    return "\n".join(l if len(l) < 400 else l[:400] + "... (%d chars)" % len(l) for l in lines)


def control_bytes(data):
    return sorted({b for b in data if (b < 0x20 and b != 0x0A) or b == 0x7F})


def lsan_tracer_crashed(result):
    err = result.stderr or b""
    return b"Tracer caught signal" in err and b"LeakSanitizer has encountered a fatal error" in err


class Runner:
    def __init__(self, whitted, work, time_scale=1.0, memory_mb=3072):
        self.whitted = whitted
        self.work = work
        self.time_scale = time_scale
        self.memory_mb = memory_mb
        self.env = dict(os.environ)
        self._lock = threading.Lock()
        self._n = 0

    def command(self, case, directory):
        argv = [self.whitted] + [a.replace("{CASE_DIR}", directory) for a in case.argv]
        return (["xvfb-run", "-a"] + argv) if case.xvfb else argv

    def display(self, case, directory):
        return "cd %s && %s" % (shlex.quote(directory), " ".join(quote(a) for a in
                                                              (["xvfb-run", "-a", "whitted"] if case.xvfb else ["whitted"]) + list(case.argv)))

    def run(self, case):
        r = self._run_once(case)
        # xvfb-run exits 5 when it cannot remove its own temporary directory
        # (seen under load, with whitted's status and message as they should
        # be): that is the wrapper's failure, not whitted's, so run it again.
        if case.xvfb and not r.skipped and r.status == 5:
            r = self._run_once(case)
        # Under the asan preset LeakSanitizer's own stop-the-world tracer
        # sometimes crashes at exit (google/sanitizers#1353): a sanitizer
        # failure after whitted's work, not whitted's; run it again once.
        elif not r.skipped and lsan_tracer_crashed(r):
            r = self._run_once(case)
        return r

    def _run_once(self, case):
        with self._lock:
            self._n += 1
            n = self._n
        d = os.path.join(self.work, "%04d" % n)
        os.mkdir(d)
        r = Result(case, directory=d)
        if case.skip:
            r.skipped = case.skip
            return r
        try:
            case.setup(d)
            before = snapshot(d)
            extra_before = {p: _hash(p) for p in case.extra_inputs}
            self._execute(case, d, r)
            after = snapshot(d)
            extra_after = {p: _hash(p) for p in case.extra_inputs}
            self._check(case, r, before, after, extra_before, extra_after)
        except Exception as e:  # the harness must report, never crash
            import traceback
            r.reasons.append("harness error: %s\n%s" % (e, traceback.format_exc()))
        return r

    def _execute(self, case, d, r):
        limit = case.timeout * self.time_scale
        stdin = subprocess.DEVNULL if case.stdin == "null" else subprocess.PIPE
        start = time.monotonic()
        p = subprocess.Popen(self.command(case, d), cwd=d, stdin=stdin, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, start_new_session=True, env=self.env)
        out, err = [b"", 0], [b"", 0]
        threads = [threading.Thread(target=_reader, args=(p.stdout, out), daemon=True),
                   threading.Thread(target=_reader, args=(p.stderr, err), daemon=True)]
        for t in threads:
            t.start()
        sig = case.signal
        watch = os.path.join(d, sig[2]) if sig and sig[1] == "tempfile" else None
        step = 0.005 if watch else 0.05
        last_mem = 0.0
        while p.poll() is None:
            now = time.monotonic() - start
            if now > limit:
                r.timed_out = True
                break
            if now - last_mem >= 0.1:
                last_mem = now
                mem = sum(rss for _, rss in _session_processes(p.pid))
                r.memory_mb = max(r.memory_mb, mem)
                if mem > self.memory_mb:
                    r.memory_killed = True
                    break
            if sig and not r.signal_sent:
                fire = False
                if sig[1] == "delay":
                    fire = now >= sig[2]
                else:
                    try:
                        fire = any(TEMP_RE.match(n) for n in os.listdir(watch))
                    except OSError:
                        pass
                if fire:
                    try:
                        os.kill(p.pid, sig[0])
                        r.signal_sent = True
                    except ProcessLookupError:
                        pass
            time.sleep(step)
        if r.timed_out or r.memory_killed:
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        rc = p.wait()
        r.seconds = time.monotonic() - start
        # Anything of the session still running is a leftover (e.g. a child of
        # `check`); the X server that xvfb-run stops without waiting is not.
        deadline = time.monotonic() + 3
        while True:
            left = [pid for pid, _ in _session_processes(p.pid)
                    if not (case.xvfb and _comm(pid) in ("Xvfb", "xauth", "xvfb-run"))]
            if not left or time.monotonic() > deadline:
                break
            time.sleep(0.05)
        if left and not (r.timed_out or r.memory_killed):
            r.reasons.append("left %d process(es) running after it exited: %s" % (len(left), left))
        if left or _session_processes(p.pid):
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        for t in threads:
            t.join(5)
        if p.stdin:
            p.stdin.close()
        r.stdout, r.stderr = out[0], err[0]
        if rc < 0:
            r.signalled = -rc
            r.status = 128 - rc
        else:
            r.status = rc
        if err[1] > 64 * 1024:
            r.reasons.append("stderr is %d bytes long (a message, not a dump, is promised)" % err[1])

    def _check(self, case, r, before, after, extra_before, extra_after):
        why = r.reasons
        if r.timed_out:
            why.append("hang: still running after %.0f s, killed" % (case.timeout * self.time_scale))
        if r.memory_killed:
            why.append("memory: the process group grew past %d MiB, killed" % self.memory_mb)
        sent = case.signal[0] if case.signal else None
        if case.signal and not r.signal_sent and not (r.timed_out or r.memory_killed):
            what = ("its temporary file in %s never appeared" % case.signal[2]) if case.signal[1] == "tempfile" else "it ended first"
            why.append("harness: signal %d was never sent: %s (status %s); the case could not test the "
                       "interrupted write" % (sent, what, r.status))
        if r.signalled and not (r.timed_out or r.memory_killed):
            if r.signal_sent and r.signalled == sent:
                pass  # died by the signal it was sent: the conventional 128 + signal
            else:
                why.append("died of signal %d (%s)%s" % (r.signalled, signal.Signals(r.signalled).name,
                                                         " after being sent %d" % sent if r.signal_sent else ""))
        if SANITIZER_RE.search(r.stderr):
            why.append("sanitizer report on stderr")
        alive = not (r.timed_out or r.memory_killed)
        expect = set(case.expect)
        if r.signal_sent:
            expect = {128 + sent}
        if alive and r.status not in expect and not (r.signalled and not r.signal_sent):
            why.append("status %s, expected %s" % (r.status, " or ".join(map(str, sorted(expect)))))
        err_text = r.stderr.decode("utf-8", "backslashreplace")
        if b"internal error" in r.stderr:
            why.append("stderr says 'internal error' (reserved for bugs)")
        bad = control_bytes(r.stderr)
        if bad:
            why.append("raw control characters in stderr: %s" % ", ".join("0x%02x" % b for b in bad))
        if case.ctrl:
            bad = control_bytes(r.stdout.replace(b"\t", b""))
            if bad:
                why.append("raw control characters in stdout: %s" % ", ".join("0x%02x" % b for b in bad))
        failed_status = alive and r.status not in (0, None) and not r.signal_sent and not r.signalled
        if failed_status:
            lines = [l for l in err_text.splitlines() if l.strip()]
            if case.progress_re:
                lines = [l for l in lines if not re.match(case.progress_re, l)]
            out_text = r.stdout.decode("utf-8", "backslashreplace")
            if not lines and case.report_on_stdout and r.status == 1 and "FAIL" in out_text:
                # check's verdict: the report on stdout is the message
                if case.names and not any(n in out_text for n in case.names):
                    why.append("report names none of: %s" % ", ".join(repr(n) for n in case.names))
                bad = control_bytes(r.stdout.replace(b"\t", b""))
                if bad and not case.ctrl:
                    why.append("raw control characters in the stdout report: %s" % ", ".join("0x%02x" % b for b in bad))
                lines = None
            if lines is None:
                pass
            elif not lines:
                why.append("no message on stderr")
            elif not lines[0].startswith("whitted: "):
                why.append("message does not start with 'whitted: ': %r" % visible(lines[0].encode(), 1))
            if case.names and lines and not any(n in err_text for n in case.names):
                why.append("message names none of: %s" % ", ".join(repr(n) for n in case.names))
        # Files: inputs untouched, nothing left on failure, links kept.
        ok = alive and r.status == 0
        outputs = set(os.path.normpath(o) for o in case.outputs)
        out_dirs = [os.path.normpath(o) for o in case.output_dirs]

        def in_out_dir(rel):
            return any(rel == o or rel.startswith(o + os.sep) for o in out_dirs)

        for rel, info in before.items():
            now = after.get(rel)
            declared = rel in outputs or in_out_dir(rel)
            if now == info:
                continue
            if declared and ok:
                continue
            if rel in case.keep_links:
                continue  # reported below
            if now is None:
                why.append("removed %s (%s before)" % (rel, info[0]))
            elif declared:
                why.append("changed %s although the command failed" % rel)
            else:
                why.append("modified input %s (%s -> %s)" % (rel, info[0], now[0]))
        for rel, info in after.items():
            if rel in before:
                continue
            base = os.path.basename(rel)
            if TEMP_RE.match(base):
                why.append("temporary file left behind: %s" % rel)
            elif not ok:
                if info[0] != "dir":
                    why.append("file written although the command failed: %s" % rel)
            elif not (rel in outputs or in_out_dir(rel)):
                if info[0] != "dir":
                    why.append("unexpected file written: %s" % rel)
        for link in case.keep_links:
            b, a = before.get(link), after.get(link)
            if a is None or a[0] != "symlink":
                why.append("symlink %s was replaced by %s" % (link, a[0] if a else "nothing"))
            elif a != b:
                why.append("symlink %s now points elsewhere (%s)" % (link, a[1]))
            elif ok and not re.search(r"link", err_text, re.I):
                why.append("wrote through symlink %s without saying so" % link)
        for p, h in extra_before.items():
            if extra_after.get(p) != h:
                why.append("modified input %s" % p)
        if case.check and alive:
            why.extend(case.check(r))
