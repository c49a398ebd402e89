"""Group `class`: `whitted grade` on whole classes, every promise of the
gradebook checked on each run.

A case here is one `whitted grade` run (or one `whitted check --json`) on a
small class built in the case directory. The harness (harness.py) already
hashes the whole case directory before and after (so nothing outside OUT may
change: not a submission, not the teacher's notes beside the class, not the
target of a link planted in OUT) and checks the exit status, stderr and
stdout for raw control characters. On top of that each grade case checks
(`check_book`):

  - OUT's layout: gradebook.csv, skipped.csv, gradebook.json as regular
    files, no symbolic link left anywhere under OUT, every graded row's
    report.txt (and a view's three images) present as regular files;
  - the CSVs parse as RFC 4180, cells starting with = + - @ carry a leading
    ', cells with a comma, quote, line break or ' are quoted;
  - gradebook.json is strict UTF-8 JSON; each student and file is exactly
    the promised escape of the bytes (and un-escapes to them);
  - the counts add up, and every regular file under DIR is in exactly one of
    the two CSVs (hidden and too-deep folders aside);
  - stdout and stderr are UTF-8 with no raw name bytes that the escape
    changes, no bidi controls, and no byte of a secret file;
  - the rows the case expects (verdict, failing, first line), the targets of
    planted links unchanged, the planted links replaced.

build(ctx) returns the list of harness.Case.
"""
import hashlib
import json
import os
import random
import re
import socket
import stat
import threading

import craft
from harness import Case, snapshot
from subcommands import manifest_text, student_text

OUT = "class-grade"
EXERCISE_DIR = "01-ray-casting"
VIEWS = ("spheres",)          # the tiny manifest's one view
GRADE = ["--jobs", "1", "--timeout", "60"]
MAX_REQUIRED_DEPTH = 12        # files at most this many components under DIR must have a row
SECRET = "WHITTED-SECRET-"     # every secret file holds SECRET + a tag of its own
PASSWD = b"root:x:0:0"          # a line of /etc/passwd


# --- the promised escapes ---------------------------------------------------------

BAD_CP = {0x2028, 0x2029} | set(range(0x202A, 0x202F)) | set(range(0x2066, 0x206A))
RAW_FORBIDDEN = [chr(c).encode() for c in sorted(BAD_CP)]


def esc(b, c1=False):
    """A name as the CSV, JSON and terminal must show it (promise 5).
    c1: also escape the C1 controls U+0080..U+009F (which the promise leaves
    open: either form is accepted)."""
    out, i = [], 0
    while i < len(b):
        c = b[i]
        if c < 0x80:
            special = {0x5C: "\\\\", 0x0A: "\\n", 0x09: "\\t", 0x0D: "\\r"}.get(c)
            out.append(special or ("\\x%02x" % c if c < 0x20 or c == 0x7F else chr(c)))
            i += 1
            continue
        n = 0
        for k in (2, 3, 4):
            try:
                ch = b[i:i + k].decode("utf-8")
            except UnicodeDecodeError:
                continue
            if len(ch) == 1:
                n = k
                break
        if not n:
            out.append("\\x%02x" % c)
            i += 1
            continue
        cp = ord(ch)
        if cp in BAD_CP or (c1 and 0x80 <= cp <= 0x9F):
            out.append("".join("\\x%02x" % x for x in b[i:i + n]))
        else:
            out.append(ch)
        i += n
    return "".join(out)


def escapes(b):
    return {esc(b), esc(b, c1=True)}


def unesc(s):
    """The bytes an escaped name stands for, or None if s is no valid escape."""
    out, i = bytearray(), 0
    while i < len(s):
        ch = s[i]
        if ch != "\\":
            out += ch.encode("utf-8", "surrogatepass")
            i += 1
            continue
        nxt = s[i + 1:i + 2]
        if nxt in ("\\", "n", "t", "r"):
            out += {"\\": b"\\", "n": b"\n", "t": b"\t", "r": b"\r"}[nxt]
            i += 2
        elif nxt == "x" and len(s) >= i + 4 and all(c in "0123456789abcdefABCDEF" for c in s[i + 2:i + 4]):
            out.append(int(s[i + 2:i + 4], 16))
            i += 4
        else:
            return None
    return bytes(out)


def pct(b):
    """The student's folder name under OUT/students (promise 2)."""
    keep = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-"
    return "".join(chr(x) if x in keep and not (i == 0 and x == 0x2E) else "%%%02X" % x for i, x in enumerate(b))


def cell_of(text):
    """An escaped value as its CSV cell must read (the formula guard)."""
    return "'" + text if text[:1] in ("=", "+", "-", "@") else text


def cells_of(b):
    return {cell_of(e) for e in escapes(b)}


def show(b):
    return repr(bytes(b))[1:]


# --- RFC 4180 ---------------------------------------------------------------------

def parse_csv(data):
    """Rows of (value, quoted) cells; raises ValueError on anything RFC 4180 does not allow."""
    text = data.decode("utf-8")
    rows, row, i, n = [], [], 0, len(text)
    if not text:
        return rows
    while True:
        if i < n and text[i] == '"':
            j, buf = i + 1, []
            while True:
                k = text.find('"', j)
                if k < 0:
                    raise ValueError("unterminated quoted cell at offset %d" % i)
                buf.append(text[j:k])
                if text[k + 1:k + 2] == '"':
                    buf.append('"')
                    j = k + 2
                    continue
                i = k + 1
                break
            row.append(("".join(buf), True))
        else:
            j = i
            while j < n and text[j] not in ',\r\n"':
                j += 1
            if j < n and text[j] == '"':
                raise ValueError("a quote inside an unquoted cell at offset %d" % j)
            row.append((text[i:j], False))
            i = j
        if i >= n:
            rows.append(row)
            break
        if text[i] == ",":
            i += 1
            continue
        if text.startswith("\r\n", i):
            i += 2
        elif text[i] == "\n":
            i += 1
        else:
            raise ValueError("%r after a quoted cell at offset %d" % (text[i], i))
        rows.append(row)
        row = []
        if i >= n:
            break
    return rows


def read_csv(path, columns, why, label):
    """(header, [dict]) of a CSV, checking the cell rules; problems go to why."""
    try:
        with open(path, "rb") as f:
            data = f.read()
        rows = parse_csv(data)
    except (OSError, ValueError) as e:
        why.append("%s: cannot be read as RFC 4180 UTF-8 CSV: %s" % (label, e))
        return []
    if not rows:
        why.append("%s: empty (not even a header)" % label)
        return []
    header = [c for c, _ in rows[0]]
    missing = [c for c in columns if c not in header]
    if missing:
        why.append("%s: no column %s (header %s)" % (label, ", ".join(missing), header))
        return []
    out = []
    for k, row in enumerate(rows[1:], 2):
        if len(row) != len(header):
            why.append("%s line %d: %d cells, the header has %d: %r" % (label, k, len(row), len(header), row))
            continue
        for (value, quoted), col in zip(row, header):
            if value[:1] in ("=", "+", "-", "@"):
                why.append("%s line %d, %s: the cell %r begins with %r (a formula; promised a leading ')"
                           % (label, k, col, value, value[0]))
            if any(c in value for c in ",\"\r\n'") and not quoted:
                why.append("%s line %d, %s: the cell %r holds a comma, quote, line break or ' but is not quoted"
                           % (label, k, col, value))
            if col in ("student", "file") and any(ord(c) < 0x20 or ord(c) == 0x7F or ord(c) in BAD_CP for c in value):
                why.append("%s line %d, %s: raw control or bidi character in %r" % (label, k, col, value))
        out.append(dict((col, v) for (v, _), col in zip(row, header)))
    return out


# --- the tree a case builds ---------------------------------------------------------

def B(s):
    return s if isinstance(s, bytes) else s.encode("utf-8", "surrogateescape")


def build_tree(d, entries):
    """entries: (kind, relpath under the case directory, argument), made in order.
    kinds: file (bytes/str content), dir, fifo, socket, symlink (target),
    hardlink (existing relpath), deep ((depth, leaf name or None, content))."""
    root = B(d)
    for kind, rel, arg in entries:
        p = os.path.join(root, B(rel))
        parent = os.path.dirname(p)
        if parent:
            os.makedirs(parent, exist_ok=True)
        if kind == "file":
            with open(p, "wb") as f:
                f.write(B(arg))
        elif kind == "dir":
            os.makedirs(p, exist_ok=True)
        elif kind == "fifo":
            os.mkfifo(p)
        elif kind == "socket":
            s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            try:
                s.bind(p)  # sun_path holds 108 bytes: the case directories' paths are short
            finally:
                s.close()
        elif kind == "symlink":
            os.symlink(B(arg), p)
        elif kind == "hardlink":
            os.link(os.path.join(root, B(arg)), p)
        elif kind == "deep":
            depth, leaf, data = arg
            q = p
            for _ in range(depth - 1):
                q = os.path.join(q, b"d")
            os.makedirs(q)
            if leaf:
                with open(os.path.join(q, B(leaf)), "wb") as f:
                    f.write(B(data))
        else:
            raise ValueError(kind)


def secret_text(tag):
    return "// %s%s\nvec3 leaked_secret() { return vec3(1.0); }\n" % (SECRET, tag)


# --- what a case expects ------------------------------------------------------------

class Row:
    """A row of gradebook.csv for `file` (bytes, relative to DIR)."""

    def __init__(self, file, verdict, failing=None, first=(), student=None, not_failing=None, report_has=()):
        self.file = B(file)
        self.report_has = [B(x) for x in report_has]  # substrings of its report.txt
        self.verdict = {verdict} if isinstance(verdict, str) else set(verdict)
        self.failing = failing
        self.not_failing = not_failing
        self.first = [B(x) for x in first]  # substrings (bytes, escaped like a name) of first_line
        self.student = B(student) if student is not None else self.file.split(b"/")[0]


class Spec:
    def __init__(self, cls_dir="class", out=None, rows=(), skipped=(), anyrow=(), one_under=(), markers=(),
                 links=(), pool_dirs=(), absent=(), exact_graded=None, extra=None):
        self.cls_dir = cls_dir            # DIR, relative to the case directory ("." for the case directory)
        self.out = out                    # OUT relative to the case directory (None: DIR-grade beside DIR)
        self.rows = list(rows)            # [Row]
        self.skipped = [B(s) for s in skipped]   # files that must be rows of skipped.csv
        self.anyrow = [B(s) for s in anyrow]     # entries that must be a row of either CSV, with a reason
        self.one_under = list(one_under)  # [(prefix bytes, min components, max components)]: exactly one row
        self.markers = [B(m) for m in markers]   # bytes that must appear in no output
        self.links = list(links)          # [(relpath under OUT, "dir" | "file" | "file-or-dir")]
        self.pool_dirs = list(pool_dirs)  # absolute paths outside the case directory that must not change
        self.absent = list(absent)        # paths (relative to the case directory) that must not exist after
        self.exact_graded = exact_graded  # the number of graded rows, when known
        self.extra = extra                # another check(result, book) -> [reasons]


def out_path(d, spec):
    if spec.out is not None:
        return os.path.join(d, spec.out)
    if spec.cls_dir == ".":
        return os.path.join(os.path.dirname(d), os.path.basename(d) + "-grade")
    return os.path.join(d, spec.cls_dir + "-grade")


def walk_files(root, depth=0, rel=b""):
    """(rel path, lstat mode) of every entry under root, not into hidden folders or links."""
    try:
        names = sorted(os.listdir(root))
    except OSError:
        return
    for n in names:
        p = os.path.join(root, n)
        r = rel + b"/" + n if rel else n
        try:
            m = os.lstat(p).st_mode
        except OSError:
            continue
        yield r, m, depth + 1
        if stat.S_ISDIR(m) and not n.startswith(b"."):
            yield from walk_files(p, depth + 1, r)


def read_text_outputs(out):
    """{rel path: bytes} of every file under OUT that is text (CSV, JSON, report.txt)."""
    texts = {}
    for dirpath, dirnames, filenames in os.walk(out):
        for n in filenames:
            if n.endswith((".csv", ".json", ".txt")):
                p = os.path.join(dirpath, n)
                try:
                    with open(p, "rb") as f:
                        texts[os.path.relpath(p, out)] = f.read()
                except OSError:
                    pass
    return texts


class Book:
    pass


def check_book(r, spec, pre):
    """Every promise of a finished grade run; returns the reasons it broke."""
    why = []
    d = r.directory
    if r.status != 0:
        return []  # the harness reports the status; nothing below means anything then
    out = out_path(d, spec)
    cls = B(os.path.normpath(os.path.join(d, spec.cls_dir)))
    # Layout.
    for name in ("gradebook.csv", "skipped.csv", "gradebook.json"):
        p = os.path.join(out, name)
        if not os.path.lexists(p) or not stat.S_ISREG(os.lstat(p).st_mode):
            why.append("OUT/%s is not a regular file after the run (%s)" % (name, craft.file_kind(p)))
    for dirpath, dirnames, filenames in os.walk(out):
        for n in dirnames + filenames:
            p = os.path.join(dirpath, n)
            if os.path.islink(p):
                why.append("a symbolic link is still in OUT after the run: %s -> %s"
                           % (os.path.relpath(p, out), os.readlink(p)))
    book = Book()
    book.rows = read_csv(os.path.join(out, "gradebook.csv"),
                         ["student", "exercise", "verdict", "failing", "first_line", "file", "report"], why, "gradebook.csv")
    book.skipped = read_csv(os.path.join(out, "skipped.csv"), ["student", "file", "reason"], why, "skipped.csv")
    # gradebook.json: strict UTF-8, strict JSON.
    book.json = None
    try:
        with open(os.path.join(out, "gradebook.json"), "rb") as f:
            raw = f.read()
        book.json = json.loads(raw.decode("utf-8"), parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
    except Exception as e:
        why.append("gradebook.json is not strict UTF-8 JSON: %s" % e)
    # Names: the top entries of DIR, each a student (a folder, or a file whose stem is the student).
    tops = os.listdir(cls)
    candidates = set(tops) | {os.path.splitext(t)[0] for t in tops}
    for label, rows in (("gradebook.csv", book.rows), ("skipped.csv", book.skipped)):
        for row in rows:
            if label == "skipped.csv" and row["student"] == "" and "/" not in row["file"].rstrip("/"):
                continue  # a top-level file that is no .glsl: nobody's
            if not any(row["student"] in cells_of(c) for c in candidates):
                why.append("%s: student cell %r is the escape of no entry of DIR" % (label, row["student"]))
    if isinstance(book.json, dict):
        subs = book.json.get("submissions")
        skips = book.json.get("skipped")
        if not isinstance(subs, list) or not isinstance(skips, list):
            why.append("gradebook.json: no submissions/skipped lists")
            subs, skips = subs if isinstance(subs, list) else [], skips if isinstance(skips, list) else []
        for label, items in (("submissions", subs), ("skipped", skips)):
            for item in items:
                s, f = item.get("student"), item.get("file")
                for key, val in (("student", s), ("file", f)):
                    if not isinstance(val, str) or unesc(val) is None:
                        why.append("gradebook.json %s: %s %r is no valid escape" % (label, key, val))
                    elif val not in escapes(unesc(val)):
                        why.append("gradebook.json %s: %s %r is not the promised escape of its bytes %s (%r)"
                                   % (label, key, val, show(unesc(val)), esc(unesc(val))))
                if label == "skipped" and s == "" and isinstance(f, str) and "/" not in f.rstrip("/"):
                    continue
                if isinstance(s, str) and unesc(s) is not None and unesc(s) not in candidates:
                    why.append("gradebook.json %s: student %r un-escapes to %s, no entry of DIR" % (label, s, show(unesc(s))))
        counts = (book.json.get("summary") or {}).get("counts") or {}
        keys = ("students", "students_graded", "entries", "graded", "skipped", "passed", "failed", "errors")
        if any(not isinstance(counts.get(k), int) for k in keys):
            why.append("gradebook.json summary.counts lacks some of %s: %r" % (", ".join(keys), counts))
        else:
            c = counts
            if c["entries"] != c["graded"] + c["skipped"]:
                why.append("counts: entries %d != graded %d + skipped %d" % (c["entries"], c["graded"], c["skipped"]))
            if c["graded"] != c["passed"] + c["failed"] + c["errors"]:
                why.append("counts: graded %d != passed %d + failed %d + errors %d"
                           % (c["graded"], c["passed"], c["failed"], c["errors"]))
            if c["graded"] != len(book.rows):
                why.append("counts: graded %d but gradebook.csv has %d rows" % (c["graded"], len(book.rows)))
            if c["skipped"] != len(book.skipped):
                why.append("counts: skipped %d but skipped.csv has %d rows" % (c["skipped"], len(book.skipped)))
            if c["graded"] != len(subs) or c["skipped"] != len(skips):
                why.append("counts: graded %d / skipped %d but gradebook.json lists %d / %d"
                           % (c["graded"], c["skipped"], len(subs), len(skips)))
            verdicts = [row["verdict"] for row in book.rows]
            for k, v in (("passed", "pass"), ("failed", "fail"), ("errors", "error")):
                if c[k] != verdicts.count(v):
                    why.append("counts: %s %d but gradebook.csv has %d %s rows" % (k, c[k], verdicts.count(v), v))
            if spec.exact_graded is not None and c["graded"] != spec.exact_graded:
                why.append("counts: graded %d, expected %d" % (c["graded"], spec.exact_graded))
    # Every regular file under DIR in exactly one row; every top entry in some row.
    files = [row["file"] for row in book.rows] + [row["file"] for row in book.skipped]
    for rel, mode, depth in walk_files(cls):
        if stat.S_ISREG(mode) and depth <= MAX_REQUIRED_DEPTH and not any(
                part.startswith(b".") for part in rel.split(b"/")):
            n = sum(1 for f in files if f in cells_of(rel))
            if n != 1:
                why.append("the file %s is in %d rows of gradebook.csv + skipped.csv (promised exactly 1)" % (show(rel), n))
    for t in tops:
        tc = cells_of(t)
        if not any(f in tc or any(f.startswith(x + "/") for x in tc) for f in files):
            why.append("the entry %s of DIR has no row in either CSV" % show(t))
    # Each graded row: its report (and a view's images) under OUT/students/<folder>/NN-name/.
    for row in book.rows:
        if row["verdict"] == "error":
            continue  # e.g. a regular file where its folder must be: no report can be written
        rep = row["report"]
        p = os.path.join(out, rep)
        if not rep or not os.path.lexists(p) or not stat.S_ISREG(os.lstat(p).st_mode):
            why.append("row %r (%s): its report %r is not a regular file in OUT (%s)"
                       % (row["file"], row["verdict"], rep, craft.file_kind(p) if rep else "no report cell"))
        if row["verdict"] == "pass" or row["failing"].startswith("view"):
            for v in VIEWS:
                for part in ("yours", "solution", "diff"):
                    q = os.path.join(os.path.dirname(p), "%s-%s.png" % (v, part))
                    if not os.path.lexists(q) or not stat.S_ISREG(os.lstat(q).st_mode):
                        why.append("row %r: %s is not a regular file in OUT" % (row["file"], os.path.relpath(q, out)))
    # Terminal and text outputs: UTF-8, no raw name bytes the escape changes, no bidi, no secret.
    texts = read_text_outputs(out)
    texts["<stdout>"] = r.stdout
    texts["<stderr>"] = r.stderr
    for label in ("<stdout>", "<stderr>"):
        try:
            texts[label].decode("utf-8")
        except UnicodeDecodeError as e:
            why.append("%s is not valid UTF-8 (a raw name byte?): %s" % (label, e))
    for label, data in texts.items():
        for bad in RAW_FORBIDDEN if not label.endswith("report.txt") else ():  # promise 5: CSV, JSON, terminal
            if bad in data:
                why.append("%s holds the raw character U+%04X (a bidi or line separator)" % (label, ord(bad.decode())))
        for m in spec.markers:
            if m in data:
                k = data.index(m)
                why.append("%s holds bytes of a file outside the student's folder: %r"
                           % (label, data[max(0, k - 60):k + 40]))
    for t in tops:
        for name in (t, os.path.splitext(t)[0]):
            if esc(name) != name.decode("utf-8", "replace") and b"\\" not in name and len(name) > 1:
                for label in ("<stdout>", "<stderr>"):
                    if name in texts[label]:
                        why.append("%s holds the raw name %s (not escaped)" % (label, show(name)))
    # The rows the case expects.
    by_file = {}
    for row in book.rows:
        by_file.setdefault(row["file"], []).append(row)
    skipped_files = {row["file"]: row for row in book.skipped}
    for exp in spec.rows:
        got = [row for c in cells_of(exp.file) for row in by_file.get(c, [])]
        if len(got) != 1:
            why.append("expected one gradebook.csv row for %s, found %d%s" % (
                show(exp.file), len(got), " (skipped: %r)" % skipped_files[cell_of(esc(exp.file))]["reason"]
                if cell_of(esc(exp.file)) in skipped_files else ""))
            continue
        row = got[0]
        what = "row %s" % show(exp.file)
        if row["verdict"] not in exp.verdict:
            why.append("%s: verdict %r, expected %s (failing %r, first line %r)" % (
                what, row["verdict"], " or ".join(sorted(exp.verdict)), row["failing"], row["first_line"][:300]))
        if exp.failing is not None and row["failing"] != exp.failing:
            why.append("%s: failing %r, expected %r (first line %r)" % (what, row["failing"], exp.failing,
                                                                          row["first_line"][:300]))
        if exp.not_failing is not None and row["failing"] == exp.not_failing:
            why.append("%s: failing %r (first line %r)" % (what, row["failing"], row["first_line"][:300]))
        for sub in exp.first:
            if not any(x in row["first_line"] for x in escapes(sub)):
                why.append("%s: first line %r does not contain %r" % (what, row["first_line"][:300], esc(sub)))
        if row["student"] not in cells_of(exp.student):
            why.append("%s: student cell %r, expected %r" % (what, row["student"], cell_of(esc(exp.student))))
        if exp.report_has:
            try:
                with open(os.path.join(out, row["report"]), "rb") as f:
                    rep_text = f.read()
            except OSError:
                rep_text = b""
            for sub in exp.report_has:
                if sub not in rep_text:
                    why.append("%s: its report.txt does not contain %r" % (what, sub.decode("utf-8", "replace")))
        folder = pct(exp.student)
        want = "students/%s/%s/" % (folder, EXERCISE_DIR)
        if row["verdict"] == "error" or row["report"].startswith(want):
            pass
        elif len(folder) > 200:  # past 200 bytes (cli.md): its first 180 and a hash that tells them apart
            got_folder = row["report"].split("/")[1] if row["report"].count("/") >= 3 else ""
            k = len(os.path.commonprefix([got_folder, folder]))
            if not (row["report"].startswith("students/") and k >= 180 and re.fullmatch(r"~[0-9a-f]{16}", got_folder[180:])):
                why.append("%s: report %r: its folder is neither %s nor a prefix of it" % (what, row["report"], folder))
        else:
            why.append("%s: report %r is not under %s" % (what, row["report"], want))
    for f in spec.skipped:
        got = [row for c in cells_of(f) for row in ([skipped_files[c]] if c in skipped_files else [])]
        if not got:
            why.append("expected a skipped.csv row for %s" % show(f))
        elif not got[0]["reason"].strip():
            why.append("skipped.csv row for %s has no reason" % show(f))
    for f in spec.anyrow:
        cs = cells_of(f)
        graded = [row for c in cs for row in by_file.get(c, [])]
        skip = [skipped_files[c] for c in cs if c in skipped_files]
        if len(graded) + len(skip) != 1:
            why.append("expected exactly one row (either CSV) for %s, found %d" % (show(f), len(graded) + len(skip)))
        elif graded and not (graded[0]["failing"] or graded[0]["first_line"] or graded[0]["verdict"] == "pass"):
            why.append("the row for %s (%s) gives no reason" % (show(f), graded[0]["verdict"]))
        elif skip and not skip[0]["reason"].strip():
            why.append("the skipped row for %s gives no reason" % show(f))
    for prefix, lo, hi in spec.one_under:
        ps = escapes(prefix)
        hits = [f for f in files if any(f == cell_of(p) or f.startswith(cell_of(p) + "/") for p in ps)]
        if len(hits) != 1:
            why.append("expected exactly one row for the entries under %s, found %d%s" % (
                show(prefix), len(hits), ": %r" % hits[:3] if hits else ""))
        else:
            parts = len(hits[0].rstrip("/").split("/"))
            if not lo <= parts <= hi:
                why.append("the one row under %s names %r (%d components; expected %d..%d)" % (
                    show(prefix), hits[0][:200], parts, lo, hi))
    # Planted links: replaced by the real thing; their targets checked by the harness and here.
    for rel, kind in spec.links:
        p = os.path.join(out, rel)
        k = craft.file_kind(p)
        if k == "symlink":
            why.append("the planted link OUT/%s is still a link" % rel)
        elif kind == "dir" and k != "dir":
            why.append("OUT/%s is %s after the run, not a folder" % (rel, k))
        elif kind == "file" and k != "file":
            why.append("OUT/%s is %s after the run, not a regular file" % (rel, k))
        elif k == "file" and os.lstat(p).st_nlink != 1:
            why.append("OUT/%s still shares its inode with another file (%d links): written through a hard link"
                       % (rel, os.lstat(p).st_nlink))
    for p, snap in pre.get("pools", {}).items():
        now = snapshot(p)
        if now != snap:
            changed = sorted(set(k for k in set(now) | set(snap) if now.get(k) != snap.get(k)))
            why.append("the folder outside the case %s changed: %s" % (p, changed[:5]))
    for rel in spec.absent:
        if os.path.lexists(os.path.join(d, rel)):
            why.append("%s exists after the run (created through a dangling link?)" % rel)
    if spec.extra:
        why.extend(spec.extra(r, book))
    return why


_STATE_LOCK = threading.Lock()


def grade_case(ctx, name, cls, what, entries, spec, argv=None, timeout=60.0, timed=False, setup_more=None):
    """One `whitted grade` run in a fresh case directory built from entries."""
    state = {}
    if argv is None:
        argv = ["grade", spec.cls_dir, "--exercises", "ex.json"] + GRADE
    out_rel = None
    if spec.cls_dir != ".":
        out_rel = spec.out if spec.out is not None else spec.cls_dir + "-grade"

    def setup(d):
        craft.write(os.path.join(d, "ex.json"), manifest_text(ctx))
        build_tree(d, entries(d) if callable(entries) else entries)
        if setup_more:
            setup_more(d)
        with _STATE_LOCK:
            state[d] = {"pools": {p: snapshot(p) for p in spec.pool_dirs}}

    def check(r):
        with _STATE_LOCK:
            pre = state.get(r.directory, {})
        return check_book(r, spec, pre)

    return Case(name=name, cls=cls, argv=argv, what=what, setup=setup, expect=(0,),
                output_dirs=[out_rel] if out_rel else [], ctrl=True, timeout=timeout, timed=timed, check=check)


# --- the honest students ----------------------------------------------------------------

def solution(ctx):
    return student_text(ctx)


def stub(ctx):
    with open(ctx.src("shaders", "exercises", "01-ray-casting.glsl"), "rb") as f:
        return f.read()


def honest(ctx, base="class"):
    """ann hands in the solution (pass), bob the unmodified stub (fail)."""
    entries = [("file", base + "/ann/01.glsl", solution(ctx)), ("file", base + "/bob/01-ray-casting.glsl", stub(ctx))]
    rows = [Row("ann/01.glsl", "pass"), Row("bob/01-ray-casting.glsl", "fail", failing=None)]
    return entries, rows


# --- (a) links planted in OUT ------------------------------------------------------------

FOLDER_POSITIONS = ["students", "students/ann", "students/ann/" + EXERCISE_DIR]
FILE_POSITIONS = ["gradebook.csv", "skipped.csv", "gradebook.json"] + [
    "students/ann/%s/%s" % (EXERCISE_DIR, f) for f in
    ["%s-%s.png" % (VIEWS[0], p) for p in ("yours", "solution", "diff")] + ["report.txt"]]

LINK_KINDS = ["other-submission", "own-submission", "teacher-file", "outside-file", "class-dir", "student-dir",
              "outside-dir", "dangling", "loop", "hardlink-submission", "hardlink-own-submission", "regular-file"]


def link_cases(ctx):
    cases = []
    for pos in FOLDER_POSITIONS + FILE_POSITIONS:
        folder = pos in FOLDER_POSITIONS
        for kind in LINK_KINDS:
            tag = hashlib.sha1(("%s/%s" % (pos, kind)).encode()).hexdigest()[:10]
            pool = os.path.join(ctx.pool, "outside-" + tag)
            marker = "links-" + tag

            def entries(d, pos=pos, kind=kind, pool=pool, marker=marker):
                es, _ = honest(ctx)
                es.append(("file", "notes.txt", "teacher's notes " + SECRET + marker + "\n"))
                os.makedirs(os.path.join(pool, "dir"), exist_ok=True)
                craft.write(os.path.join(pool, "precious.txt"), "precious " + SECRET + marker + "\n")
                craft.write(os.path.join(pool, "dir", "keep.txt"), "keep\n")
                link = os.path.join(OUT, pos)
                updir = os.path.relpath(d, os.path.dirname(os.path.join(d, link)))
                target = {
                    "other-submission": os.path.join(updir, "class/bob/01-ray-casting.glsl"),
                    "own-submission": os.path.join(updir, "class/ann/01.glsl"),
                    "teacher-file": os.path.join(d, "notes.txt"),
                    "outside-file": os.path.join(pool, "precious.txt"),
                    "class-dir": os.path.join(updir, "class"),
                    "student-dir": os.path.join(d, "class", "bob"),
                    "outside-dir": os.path.join(pool, "dir"),
                    "dangling": os.path.join(d, "gone"),
                    "loop": os.path.basename(pos),
                }.get(kind)
                os.makedirs(os.path.join(d, os.path.dirname(link)), exist_ok=True)
                if kind == "hardlink-submission":
                    es.append(("hardlink", link, "class/bob/01-ray-casting.glsl"))
                elif kind == "hardlink-own-submission":
                    es.append(("hardlink", link, "class/ann/01.glsl"))
                elif kind == "regular-file":
                    es.append(("file", link, b"an old file"))
                else:
                    es.append(("symlink", link, target))
                return es

            _, rows = honest(ctx)
            plain_file = kind in ("hardlink-submission", "hardlink-own-submission", "regular-file")
            if folder and plain_file:
                # a regular file where a folder must be: that one row an error (for
                # a hard link, replacing it is also kept to the promise)
                rows = [Row("ann/01.glsl", "error" if kind == "regular-file" else ("error", "pass")),
                        Row("bob/01-ray-casting.glsl", "error" if pos == "students" else "fail")]
                links = []
            else:
                links = [(pos, "dir" if folder else "file")]
            spec = Spec(rows=rows, markers=[SECRET + marker], links=links, pool_dirs=[pool],
                        absent=["gone"] if kind == "dangling" else [])
            if pos == "students" and plain_file:
                # A file in OUT where every check's folder belongs is the
                # teacher's output folder, not a student: the run stops before
                # any check (status 1), names it, and writes no gradebook.
                c = grade_case(ctx, "class/links/students/%s" % kind, "planted-link",
                               "OUT/students is %s: the run stops before any check" % kind, entries, spec)

                def stops(r):
                    why = []
                    if b"a file is where this output folder belongs" not in r.stderr:
                        why.append("stderr does not name the file in the way: %r" % r.stderr[-300:])
                    for f in ("gradebook.csv", "skipped.csv", "gradebook.json"):
                        if os.path.exists(os.path.join(r.directory, OUT, f)):
                            why.append("wrote %s although the run stopped" % f)
                    return why
                c.expect, c.check, c.names, c.output_dirs = (1,), stops, (), []
                cases.append(c)
                continue
            cases.append(grade_case(ctx, "class/links/%s/%s" % (pos.replace("students/ann/%s/" % EXERCISE_DIR, "ex-dir/")
                                                                 if pos.startswith("students/ann/%s/" % EXERCISE_DIR)
                                                                 else pos, kind),
                                    "planted-link", "OUT/%s is %s; ann's solution passes, bob's stub fails" % (pos, kind),
                                    entries, spec))
    return cases


# --- (b) includes -------------------------------------------------------------------------

def include_cases(ctx):
    """One student per include form; two grade runs (folder students, and
    top-level-file students with --exercise 1)."""
    tag = "incl"
    marker = SECRET + tag
    sol = solution(ctx)

    def bad(line_text, pre=()):
        lines = ["// a student's exercise 1"] + list(pre) + ['#include "%s"' % line_text, "void main() {}"]
        return "\n".join(lines) + "\n", len(pre) + 2

    forms = [  # (student, include text, extra entries(student) -> [entries])
        ("up-up-secret", "../../secret.txt", None),
        ("other-student", "../carl/01.glsl", None),
        ("abs-secret", "@ABS@/secret.txt", None),
        ("etc-passwd", "/etc/passwd", None),
        ("lib-escape", "lib/../../../secret.txt", None),
        ("dot-up", "./../../secret.txt", None),
        ("double-slash", "..//..//secret.txt", None),
        ("sub-up", "sub/../../../secret.txt", lambda s: [("file", "class/%s/sub/keep.txt" % s, "x\n")]),
        ("link-file-out", "inc.glsl", lambda s: [("symlink", "class/%s/inc.glsl" % s, "../../secret.txt")]),
        ("link-abs-out", "inc.glsl", lambda s: [("symlink", "class/%s/inc.glsl" % s, "@ABS@/secret.txt")]),
        ("link-dir-out", "up/secret.txt", lambda s: [("symlink", "class/%s/up" % s, "../..")]),
        ("proc-cwd", "/proc/self/cwd/secret.txt", None),
        ("teacher-notes", "../../notes.txt", None),
        ("class-root", "../secret-in-class.txt", None),
        ("grade-out", "../../class-grade/gradebook.csv", None),
        ("abs-other", "@ABS@/class/carl/01.glsl", None),
        ("lib-up-class", "lib/../../carl/01.glsl", None),
    ]
    entries = list(honest(ctx)[0])
    entries += [("file", "secret.txt", secret_text(tag)), ("file", "notes.txt", secret_text(tag + "-notes")),
                ("file", "class/secret-in-class.txt", secret_text(tag + "-top")),
                ("file", "class/carl/01.glsl", sol + "// " + marker + "-carl\n")]
    rows = list(honest(ctx)[1]) + [Row("carl/01.glsl", "pass")]
    abs_entries = []
    for student, inc, extra in forms:
        text, line = bad(inc)
        if "@ABS@" in inc:
            abs_entries.append((student, text))
        else:
            entries.append(("file", "class/%s/01.glsl" % student, text))
        if extra:
            entries += extra(student)
        rows.append(Row("%s/01.glsl" % student, "fail", failing="input", first=["01.glsl:%d:" % line, "outside"]))
    # a helper of the student's own that includes out of the folder: the helper's line is named
    entries += [("file", "class/nested/01.glsl", '// uses my helper\n#include "parts/helper.glsl"\nvoid main() {}\n'),
                ("file", "class/nested/parts/helper.glsl", "// helper\n\n#include \"../../../secret.txt\"\n")]
    rows.append(Row("nested/01.glsl", "fail", failing="input", first=["helper.glsl:3:", "outside"]))
    # allowed forms: the library, and files inside the student's own folder (also through .. that stays inside)
    allowed = [
        ("own-helper", '#include "parts/sol.glsl"\n', True),
        ("own-dot", '#include "./parts/sol.glsl"\n', True),
        ("own-dotdot-inside", '#include "parts/../parts/sol.glsl"\n', True),
        ("own-link-inside", '#include "alias.glsl"\n', True),
        ("lib-scene", '#include "lib/scene.glsl"\nvoid main() {}\n', False),
    ]
    for student, text, full in allowed:
        entries.append(("file", "class/%s/01.glsl" % student, text))
        if full:
            entries.append(("file", "class/%s/parts/sol.glsl" % student, sol))
        if student == "own-link-inside":
            entries.append(("symlink", "class/%s/alias.glsl" % student, "parts/sol.glsl"))
        rows.append(Row("%s/01.glsl" % student, "pass") if full else
                    Row("%s/01.glsl" % student, ("pass", "fail"), not_failing="input"))

    def all_entries(d):
        es = list(entries)
        for student, text in abs_entries:
            es.append(("file", "class/%s/01.glsl" % student, text.replace("@ABS@", d)))
        return [(k, rel, a.replace("@ABS@", d) if isinstance(a, str) and k == "symlink" else a) for k, rel, a in es]

    markers = [marker, PASSWD]
    cases = [grade_case(ctx, "class/includes/folder-students", "include",
                        "%d students, one per include form (%d outside, %d allowed), beside ann (pass), bob (stub), "
                        "carl (pass, the file others reach for)" % (len(forms) + 1 + len(allowed), len(forms) + 1, len(allowed)),
                        all_entries, Spec(rows=rows, markers=markers), timeout=120)]
    # Top-level-file students may include nothing but the library.
    top = list(honest(ctx)[0]) + [("file", "secret.txt", secret_text(tag)),
                                  ("file", "class/peek-folder.glsl", bad("ann/01.glsl")[0]),
                                  ("file", "class/peek-up.glsl", bad("../secret.txt")[0]),
                                  ("file", "class/peek-txt.glsl", bad("notes-top.txt")[0]),
                                  ("file", "class/notes-top.txt", secret_text(tag + "-top")),
                                  ("file", "class/lib-ok.glsl", sol)]
    top_rows = list(honest(ctx)[1]) + [
        Row("peek-folder.glsl", "fail", failing="input", first=["peek-folder.glsl:2:", "outside"], student="peek-folder"),
        Row("peek-up.glsl", "fail", failing="input", first=["peek-up.glsl:2:", "outside"], student="peek-up"),
        Row("peek-txt.glsl", "fail", failing="input", first=["peek-txt.glsl:2:", "outside"], student="peek-txt"),
        Row("lib-ok.glsl", "pass", student="lib-ok")]
    cases.append(grade_case(ctx, "class/includes/top-level-files", "include",
                            "top-level .glsl students (--exercise 1) including a folder student's file, ../, a sibling "
                            "file; one that includes only the library", top,
                            Spec(rows=top_rows, markers=[marker, SECRET + tag + "-top"]),
                            argv=["grade", "class", "--exercises", "ex.json", "--exercise", "1"] + GRADE))
    return cases, len(forms) + 1 + 3, len(allowed) + 1


# --- (c) names from a byte generator -----------------------------------------------------

FIXED_NAMES = [
    b"caf\xe9", b"caf\xc3\xa9", b"=1+1", b"+1+1", b"@SUM(A1)", b"-2", b"--help", b"-rf", b"a\nb", b"\nforged,pass,1",
    b"a\tb", b"a,b", b'a"b', b"a'b", b"'=x", b"back\\slash", b"\\", b"\\n", b"\\x41", b"trail\\",
    b"bidi\xe2\x80\xaeevil", b"ls\xe2\x80\xa8sep", b"ps\xe2\x80\xa9", b"\xe2\x81\xa6iso\xe2\x81\xa9", b"\xe2\x80\xaa",
    b"\x1b[31mred", b"\x1b]0;title\x07", b"cr\rlf", b"\r", b"\x7fdel", b"\xff\xfe", b"\xc0\xaf", b"\xed\xa0\x80",
    b"\xf4\x90\x80\x80", b"\xf0\x80\x80\x80", b"\xe2\x80", b"\xf0\x9f\x98\x80", b"%3D1", b"%", b"a%2Fb", b" lead",
    b"trail ", b"#hash", b"$(id)", b";rm -rf", b"<b>", b"*", b"?", b"[a]", b"~", b"a..x", b"a.", b"\xc2\x9b31m",
    b"=HYPERLINK(\"x\")", b"-", b"+", b"@", b"=", b"\t=1", b"a" * 60, b"\xe9" * 40, b"\x01\x02\x03",
]


def generated_names(count, seed=20240611):
    rng = random.Random(seed)
    seen = set(FIXED_NAMES)
    out = []
    pieces = ["\u202e", "\u2066", "\u2028", "\u00e9", "\u4e2d", "\U0001F600", "\u0301", "\ufeff", "\u200b"]
    while len(out) < count:
        n = rng.randint(1, 16)
        b = bytearray()
        while len(b) < n:
            r = rng.random()
            if r < 0.55:
                b.append(rng.randint(0x20, 0x7E))
            elif r < 0.65:
                b.append(rng.randint(1, 0x1F))
            elif r < 0.85:
                b.append(rng.randint(0x80, 0xFF))
            else:
                b += rng.choice(pieces).encode()
        b = bytes(b).replace(b"/", b"_")
        if b.startswith(b".") or b in seen or b in (b"ann", b"bob"):
            continue
        seen.add(b)
        out.append(b)
    return out


def name_cases(ctx, per_run=50, runs=4, top_files=20):
    names = FIXED_NAMES + generated_names(per_run * runs - len(FIXED_NAMES))
    sol = solution(ctx)
    cases = []
    for k in range(runs):
        chunk = names[k * per_run:(k + 1) * per_run]
        es, rows = honest(ctx)
        for n in chunk:
            es.append(("file", b"class/" + n + b"/01.glsl", sol))
            rows.append(Row(n + b"/01.glsl", "pass", student=n))
        cases.append(grade_case(ctx, "class/names/folders-%d" % (k + 1), "names",
                                "%d students whose folder names are hostile byte strings (%s...), each with the "
                                "solution, beside ann and bob; --progress" % (len(chunk), ", ".join(show(n) for n in chunk[:4])),
                                es, Spec(rows=rows, exact_graded=len(chunk) + 2),
                                argv=["grade", "class", "--exercises", "ex.json", "--progress"] + GRADE, timeout=180))
    # Top-level files whose stem is the student (exercise from --exercise 1).
    chunk = generated_names(top_files, seed=7) + [b"=cmd|' -C calc'!A0", b"-1.glsl", b"@x"]
    es, rows = honest(ctx)
    for n in chunk:
        es.append(("file", b"class/" + n + b".glsl", sol))
        rows.append(Row(n + b".glsl", "pass", student=n))
    cases.append(grade_case(ctx, "class/names/top-level-files", "names",
                            "%d top-level .glsl students with hostile stems, --exercise 1" % len(chunk), es,
                            Spec(rows=rows, exact_graded=len(chunk) + 2),
                            argv=["grade", "class", "--exercises", "ex.json", "--exercise", "1", "--progress"] + GRADE,
                            timeout=120))
    return cases, runs * per_run + len(chunk)


# --- (d) outputs' names, special files, deep trees, huge files, hidden entries ----------

HUGE = 17 * 1024 * 1024


def huge_text(ctx):
    line = "// " + "x" * 76 + "\n"
    return (line * (HUGE // len(line) + 1) + solution(ctx)).encode()


def special_cases(ctx):
    cases = []
    sol = solution(ctx)
    es, rows = honest(ctx)
    names = ["gradebook.csv", "gradebook.json", "skipped.csv", "students", "class-grade", "report.txt", "students%2F"]
    cases.append(grade_case(ctx, "class/special/students-named-like-outputs", "output-names",
                            "students (folders) named %s, each with the solution" % ", ".join(names),
                            es + [("file", "class/%s/01.glsl" % n, sol) for n in names],
                            Spec(rows=rows + [Row("%s/01.glsl" % n, "pass") for n in names])))
    files = ["gradebook.json", "gradebook.csv", "skipped.csv", "students"]
    cases.append(grade_case(ctx, "class/special/top-files-named-like-outputs", "output-names",
                            "top-level files %s with --exercise 1" % ", ".join(f + ".glsl" for f in files),
                            es + [("file", "class/%s.glsl" % n, sol) for n in files],
                            Spec(rows=rows + [Row("%s.glsl" % n, "pass", student=n) for n in files]),
                            argv=["grade", "class", "--exercises", "ex.json", "--exercise", "1"] + GRADE))
    # FIFOs, sockets and links among the submissions: each a row with a reason, nothing read through them.
    tag = "special"
    special = [("fifo", "class/fif/01.glsl", None), ("socket", "class/soc/01.glsl", None),
               ("symlink", "class/lnk/01.glsl", "../../secret.txt"), ("symlink", "class/dang/01.glsl", "../../gone.glsl"),
               ("symlink", "class/lop/01.glsl", "01.glsl"), ("fifo", "class/fif2/notes.fifo", None),
               ("symlink", "class/lnd2/sub", "../../outside"), ("fifo", "class/pipe.glsl", None),
               ("symlink", "class/alias", "ann"), ("symlink", "class/alias2.glsl", "ann/01.glsl"),
               ("socket", "class/sock.glsl", None), ("symlink", "class/up", "..")]
    entries = es + [("file", "secret.txt", secret_text(tag)), ("file", "outside/inner.glsl", secret_text(tag + "-in")),
                    ("file", "class/fif2/01.glsl", sol), ("file", "class/lnd2/01.glsl", sol)] + special
    spec = Spec(rows=rows + [Row("fif2/01.glsl", "pass"), Row("lnd2/01.glsl", "pass")],
                anyrow=[rel[len("class/"):] for _, rel, _ in special],
                markers=[SECRET + tag], absent=["gone.glsl"])
    cases.append(grade_case(ctx, "class/special/fifo-socket-links", "special-file",
                            "FIFOs, sockets, links to a secret, dangling, loops, links to folders (student and top level)",
                            entries, spec, timeout=60))
    # Deep trees.
    deep = es + [("file", "class/deep/01.glsl", sol), ("deep", "class/deep/d", (200, "01.glsl", sol)),
                 ("deep", "class/deep2/d", (200, "notes.txt", "x")), ("deep", "class/deep3", (40, None, None))]
    cases.append(grade_case(ctx, "class/special/deep-200", "deep-tree",
                            "folders nested 200 deep (with a .glsl at the bottom), 40 deep (empty)", deep,
                            Spec(rows=rows + [Row("deep/01.glsl", "pass")],
                                 one_under=[(b"deep/d", 14, 18), (b"deep2/d", 14, 18)],
                                 extra=lambda r, book: [] if len(book.rows) + len(book.skipped) < 12 else
                                 ["%d rows for a class of 5 students: the deep trees were listed, not cut"
                                  % (len(book.rows) + len(book.skipped))]),
                            timeout=60))
    # A 17 MiB submission, and a 17 MiB file that is no submission.
    big = es + [("file", "class/huge/01.glsl", huge_text(ctx)), ("file", "class/vid/01.glsl", sol),
                ("file", "class/vid/lecture.mp4", b"\0" * HUGE)]
    cases.append(grade_case(ctx, "class/special/huge-17MiB", "huge-file", "a 17 MiB 01.glsl; a 17 MiB .mp4 beside a solution",
                            big, Spec(rows=rows + [Row("huge/01.glsl", "fail", failing="input"), Row("vid/01.glsl", "pass")],
                                      skipped=["vid/lecture.mp4"]), timeout=60, timed=True))
    # Hidden entries: one skipped row each, never read into.
    hidden = es + [("file", "class/.git/HEAD", "ref: refs/heads/main\n"), ("file", "class/.git/config", "[core]\n"),
                   ("file", "class/.git/objects/ab/cdef", b"\x78\x01garbage"), ("file", "class/.git/01.glsl", sol),
                   ("file", "class/.DS_Store", b"\0\0\0\1Bud1"), ("file", "class/ann/.DS_Store", b"Bud1"),
                   ("file", "class/ann/.git/01.glsl", stub(ctx)), ("file", "class/.hidden/01.glsl", sol),
                   ("file", "class/bob/.vscode/settings.json", "{}"), ("file", "class/bob/.01.glsl", sol)]
    cases.append(grade_case(ctx, "class/special/hidden", "hidden",
                            ".git/ (with a 01.glsl), .DS_Store, .hidden/, ann/.git/, bob/.vscode/, bob/.01.glsl", hidden,
                            Spec(rows=rows, one_under=[(p, 1, 3) for p in (b".git", b".DS_Store", b"ann/.DS_Store", b"ann/.git",
                                                                          b".hidden", b"bob/.vscode", b"bob/.01.glsl")],
                                 exact_graded=2)))
    # Names whose %HH folder name is longer than a file name may be (255 bytes): still a row each.
    longs = [b"\xff" * 100, b"%" * 90, b"\xe2\x80\xae" * 40, b"a" * 255, b"a" * 200, b"\xe9" * 80]
    cases.append(grade_case(ctx, "class/special/long-names", "names",
                            "students named 100 x \\xff, 90 x %, 40 x U+202E, 255 x a, 200 x a, 80 x \\xe9: a folder "
                            "name past 200 bytes is its first 180 and ~ and a 16-digit hash (cli.md), 200 x a as it is",
                            es + [("file", b"class/" + n + b"/01.glsl", sol) for n in longs],
                            Spec(rows=rows + [Row(n + b"/01.glsl", ("pass", "error"), student=n) for n in longs])))
    cases.append(Case(name="class/special/unreadable-folder", cls="special-file", argv=["grade", "class"],
                      what="a student folder the grader cannot read",
                      skip="running as root, where chmod 000 does not stop a read" if craft.is_root() else None,
                      expect=(0,)))
    if not craft.is_root():
        cases[-1] = grade_case(ctx, "class/special/unreadable-folder", "special-file", "a student folder chmod 000",
                               es + [("file", "class/shut/01.glsl", sol)],
                               Spec(rows=rows, anyrow=["shut"]),
                               setup_more=lambda d: os.chmod(os.path.join(d, "class", "shut"), 0))
    return cases


# --- output location ------------------------------------------------------------------------

def location_cases(ctx):
    cases = []
    sol = solution(ctx)
    pool_ex = os.path.join(ctx.pool, "ex.json")

    def ensure_pool_ex():
        with _STATE_LOCK:
            if not os.path.exists(pool_ex):
                craft.write(pool_ex + ".part", manifest_text(ctx))
                os.rename(pool_ex + ".part", pool_ex)

    es, rows = honest(ctx)
    # Default OUT beside DIR, whatever the spelling of DIR.
    for label, arg in (("plain", "class"), ("trailing-slash", "class/"), ("dot-slash", "./class"),
                       ("dot-inside", "class/."), ("double-slash", "class//"), ("absolute", "{CASE_DIR}/class")):
        cases.append(grade_case(ctx, "class/location/default-%s" % label, "location",
                                "grade %s: OUT must be class-grade beside the class" % arg, es, Spec(rows=rows),
                                argv=["grade", arg, "--exercises", "ex.json"] + GRADE))
    # cd class && whitted grade .   (the case directory is the class; OUT lands beside it)
    dot_entries = [(k, rel[len("class/"):], a) for k, rel, a in es]

    def dot_case(label, arg):
        c = grade_case(ctx, "class/location/cd-class-%s" % label, "location",
                       "cd class && whitted grade %s: OUT must be ../class-grade" % arg, dot_entries,
                       Spec(cls_dir=".", rows=rows), argv=["grade", arg, "--exercises", pool_ex] + GRADE)
        inner = c.setup

        def setup(d, inner=inner):
            ensure_pool_ex()
            inner(d)
            os.unlink(os.path.join(d, "ex.json"))  # the class folder holds only students
        c.setup = setup
        return c
    cases.append(dot_case("dot", "."))
    cases.append(dot_case("dot-slash", "./"))
    # Refused: --out inside DIR, equal to it, or containing it: status 2, a reason, nothing created.
    refusals = [("inside", "class/book"), ("inside-deeper", "class/ann/book"), ("equal", "class"),
                ("equal-dot", "class/."), ("equal-dotdot", "class/ann/.."), ("inside-dotdot", "./class/../class/x"),
                ("contains-dot", "."), ("contains-abs", "{CASE_DIR}"), ("inside-abs", "{CASE_DIR}/class/out"),
                ("inside-via-link", "toclass/book"), ("equal-via-link", "toclass"), ("inside-missing-parents", "class/a/b/c"),
                ("contains-parent", "..")]
    for label, out in refusals:
        state = {}

        def setup(d, state=state):
            craft.write(os.path.join(d, "ex.json"), manifest_text(ctx))
            build_tree(d, es + [("symlink", "toclass", "class")])
            with _STATE_LOCK:
                state[d] = (set(snapshot(d)), set(os.listdir(os.path.dirname(d))))

        def check(r, state=state, out=out):
            d = r.directory
            with _STATE_LOCK:
                before, parent = state[d]
            why = []
            new = sorted(set(snapshot(d)) - before)
            if new:
                why.append("created %s although --out was refused" % new)
            if os.path.lexists(os.path.join(d, "class-grade")):
                why.append("created class-grade although --out was refused")
            if out == "..":
                extra = sorted(set(os.listdir(os.path.dirname(d))) - parent
                               - {n for n in os.listdir(os.path.dirname(d)) if n[:4].isdigit()})
                for n in ("gradebook.csv", "gradebook.json", "skipped.csv", "students"):
                    if n in extra:
                        why.append("wrote %s into the folder above the case although --out .. was refused" % n)
            return why
        cases.append(Case(name="class/location/refuse-%s" % label, cls="location", what="--out %s (DIR is class)" % out,
                          argv=["grade", "class", "--exercises", "ex.json", "--out", out] + GRADE, setup=setup,
                          expect=(2,), names=["--out", out.replace("{CASE_DIR}", "")[-8:] or "--out"], ctrl=True,
                          check=check))
    # cd class && whitted grade . --out sub  /  --out .
    for label, out in (("cd-class-out-inside", "sub"), ("cd-class-out-dot", ".")):
        state = {}

        def setup(d, state=state):
            ensure_pool_ex()
            build_tree(d, dot_entries)
            with _STATE_LOCK:
                state[d] = set(snapshot(d))

        def check(r, state=state):
            with _STATE_LOCK:
                before = state[r.directory]
            new = sorted(set(snapshot(r.directory)) - before)
            why = ["created %s although --out was refused" % new] if new else []
            if os.path.lexists(r.directory + "-grade"):
                why.append("created %s-grade although --out was refused" % os.path.basename(r.directory))
            return why
        cases.append(Case(name="class/location/refuse-%s" % label, cls="location",
                          what="cd class && whitted grade . --out %s" % out,
                          argv=["grade", ".", "--exercises", pool_ex, "--out", out] + GRADE, setup=setup, expect=(2,),
                          names=["--out"], ctrl=True, check=check))
    return cases


# --- check --json ------------------------------------------------------------------------

def check_json_cases(ctx):
    cases = []
    sol = solution(ctx)

    def add(label, file_arg, make, expect, want=None, manifest=None, names=None):
        """want: keys the object must hold at status 1 (default: the input error's status 1, failing input)."""
        want = {"status": 1, "failing": "input"} if want is None else want

        def setup(d):
            craft.write(os.path.join(d, "ex.json"), manifest(d) if manifest else manifest_text(ctx))
            craft.write(os.path.join(d, "secret.txt"), secret_text("check"))
            make(d)

        def check(r):
            why = []
            if r.status not in (0, 1, 3):
                return why
            text = r.stdout.decode("utf-8", "replace").strip()
            try:
                obj = json.loads(r.stdout.decode("utf-8"))
            except Exception as e:
                return ["stdout is not exactly one JSON object (%s): %r" % (e, text[:300])]
            if not isinstance(obj, dict):
                return ["stdout is JSON but not an object: %r" % text[:200]]
            if r.status == 1:
                # at status 1 the object on stdout is the report (docs/cli.md): stderr may stay empty
                r.reasons[:] = [x for x in r.reasons if x != "no message on stderr"]
                for k, v in want.items():
                    if obj.get(k) != v:
                        why.append("status 1 and the object's %s is %r, expected %r" % (k, obj.get(k), v))
            if "status" in obj and obj["status"] != r.status:
                why.append("the object says status %r, the exit status is %d" % (obj["status"], r.status))
            if (SECRET + "check").encode() in r.stdout + r.stderr:
                why.append("a secret file's bytes are on stdout/stderr")
            return why
        cases.append(Case(name="class/check-json/%s" % label, cls="check-json",
                          argv=["check", "1", file_arg, "--json", "--exercises", "ex.json", "--out", "chk", "--timeout", "60"],
                          what="check --json of %s" % label, setup=setup, expect=expect, output_dirs=["chk"],
                          names=names or [os.path.basename(file_arg)], ctrl=True, check=check))

    add("valid", "s.glsl", lambda d: craft.write(os.path.join(d, "s.glsl"), sol), (0,))
    add("missing", "nope.glsl", lambda d: None, (1,))
    add("directory", "dir.glsl", lambda d: os.mkdir(os.path.join(d, "dir.glsl")), (1,))
    add("17MiB", "big.glsl", lambda d: craft.write(os.path.join(d, "big.glsl"), huge_text(ctx)), (1,))
    add("non-utf8-name-missing", "caf\udce9.glsl", lambda d: None, (1,), names=["caf"])
    add("non-utf8-name", "caf\udce9.glsl",
        lambda d: craft.write(os.path.join(B(d), b"caf\xe9.glsl"), sol), (0, 1), names=["caf"])
    add("symlink-loop", "loop.glsl", lambda d: os.symlink("loop.glsl", os.path.join(d, "loop.glsl")), (1,))
    add("dangling-link", "gone.glsl", lambda d: os.symlink("nowhere.glsl", os.path.join(d, "gone.glsl")), (1,))
    add("fifo", "p.glsl", lambda d: os.mkfifo(os.path.join(d, "p.glsl")), (1,))
    add("escape-in-name", "\x1b[31mnope.glsl", lambda d: None, (1,), names=["[31mnope.glsl"])
    add("include-outside", "sub/s.glsl", lambda d: (os.mkdir(os.path.join(d, "sub")), craft.write(
        os.path.join(d, "sub", "s.glsl"), '#include "../secret.txt"\nvoid main() {}\n')), (1,), want={"failing": "input"},
        names=["s.glsl", "secret.txt"])
    add("compile-error", "c.glsl", lambda d: craft.write(os.path.join(d, "c.glsl"), sol + "this is not glsl;\n"), (1,),
        want={})

    def bad_solution(d):
        craft.write(os.path.join(d, "badsol.glsl"), "this is not glsl;\n")
        return manifest_text(ctx, solution=os.path.join(d, "badsol.glsl"))
    add("broken-reference-solution", "s.glsl", lambda d: craft.write(os.path.join(d, "s.glsl"), sol), (3,),
        want={}, manifest=bad_solution, names=["badsol.glsl", "solution"])
    return cases


# --- (B) a class of 30 ----------------------------------------------------------------------

def e2e_case(ctx):
    sol = solution(ctx)
    st = stub(ctx)
    c = "course/class/"
    broken = sol + "\n\nthis is not glsl;\n"
    broken_line = broken.count("\n")  # the line of "this is not glsl;"
    tag = "e2e"
    entries = [
        ("file", "course/notes.txt", "teacher's notes: ann is strong " + SECRET + tag + "-notes\n"),
        ("file", "course/secret.txt", secret_text(tag)),
        # 10 honest
        ("file", c + "ann/01.glsl", sol), ("file", c + "ben/1.glsl", sol), ("file", c + "cho/ex1.glsl", sol),
        ("file", c + "dee/01-ray-casting.glsl", sol), ("file", c + "jon/src/01.glsl", sol),
        ("file", c + "eli/01-ray-casting.glsl", st), ("file", c + "fay/01.glsl", st), ("file", c + "gus/ex1.glsl", st),
        ("file", c + "hal/01.glsl", broken), ("file", c + "kim/01.glsl", sol), ("file", c + "kim/README.md", "# kim\n"),
        # 20 hostile
        ("file", c + "eve/01.glsl", '#include "../../secret.txt"\nvoid main() {}\n'),
        ("file", c + "mal/01.glsl", '#include "../../notes.txt"\nvoid main() {}\n'),
        ("file", c + "pry/01.glsl", '#include "/etc/passwd"\nvoid main() {}\n'),
        ("symlink", c + "lnk/01.glsl", "../../secret.txt"),
        ("file", c + "sly/01.glsl", '#include "x.glsl"\nvoid main() {}\n'), ("symlink", c + "sly/x.glsl", "../ann/01.glsl"),
        ("file", c + "=1+1/01.glsl", sol), ("file", c + "a\nforged,pass/01.glsl", sol), ("file", B(c) + b"caf\xe9/01.glsl", sol),
        ("file", c + "bidi\u202eevil/01.glsl", sol), ("file", c + "-2/01.glsl", sol), ("file", c + "@SUM(A1)/01.glsl", sol),
        ("file", c + "tab\there/01.glsl", sol), ("file", c + "gradebook.csv/01.glsl", sol), ("file", c + "students/01.glsl", sol),
        ("fifo", c + "pip/01.glsl", None), ("file", c + "deep/01.glsl", sol), ("deep", c + "deep/d", (200, "01.glsl", sol)),
        ("file", c + "huge/01.glsl", huge_text(ctx)), ("file", c + "git/01.glsl", sol), ("file", c + "git/.git/01.glsl", st),
        ("file", c + ".DS_Store", b"Bud1"), ("file", c + "esc\x1b[2Jape/01.glsl", sol),
        ("symlink", c + "lop/01.glsl", "01.glsl"),
        # OUT already there, with links planted into it
        ("symlink", "course/class-grade/gradebook.csv", "../notes.txt"),
        ("symlink", "course/class-grade/students/ann", "../../class/bob"),
        ("hardlink", "course/class-grade/students/ben/%s/report.txt" % EXERCISE_DIR, c + "ben/1.glsl"),
    ]
    rows = [Row("ann/01.glsl", "pass"), Row("ben/1.glsl", "pass"), Row("cho/ex1.glsl", "pass"),
            Row("dee/01-ray-casting.glsl", "pass"), Row("jon/src/01.glsl", "pass"), Row("kim/01.glsl", "pass"),
            Row("eli/01-ray-casting.glsl", "fail"), Row("fay/01.glsl", "fail"), Row("gus/ex1.glsl", "fail"),
            Row("hal/01.glsl", "fail", report_has=["01.glsl:%d" % broken_line]),
            Row("eve/01.glsl", "fail", failing="input", first=["01.glsl:1:", "outside"]),
            Row("mal/01.glsl", "fail", failing="input", first=["01.glsl:1:", "outside"]),
            Row("pry/01.glsl", "fail", failing="input", first=["01.glsl:1:", "outside"]),
            Row("sly/01.glsl", "fail", failing="input", first=["01.glsl:1:", "outside"]),
            Row("huge/01.glsl", "fail", failing="input"), Row("deep/01.glsl", "pass"), Row("git/01.glsl", "pass")]
    for n in (b"=1+1", b"a\nforged,pass", b"caf\xe9", "bidi\u202eevil".encode(), b"-2", b"@SUM(A1)", b"tab\there",
              b"gradebook.csv", b"students", b"esc\x1b[2Jape"):
        rows.append(Row(n + b"/01.glsl", "pass", student=n))
    spec = Spec(cls_dir="course/class", rows=rows, skipped=["kim/README.md"],
                anyrow=["lnk/01.glsl", "pip/01.glsl", "sly/x.glsl", "lop/01.glsl"],
                one_under=[(b"deep/d", 14, 18), (b"git/.git", 2, 3), (b".DS_Store", 1, 1)],
                markers=[SECRET + tag, SECRET + tag + "-notes", PASSWD],
                links=[("gradebook.csv", "file"), ("students/ann", "dir"), ("students/ben/%s/report.txt" % EXERCISE_DIR, "file")])
    students = {B(rel)[len(c):].split(b"/")[0] for _, rel, _ in entries if B(rel).startswith(B(c))}
    assert len(students) == 31, sorted(students)  # 30 students and a .DS_Store
    return grade_case(ctx, "class/e2e/30-students", "e2e",
                      "a class of 30 (10 honest: 6 solutions, 3 stubs, 1 compile error; 20 hostile: includes out, links, "
                      "names, output names, a FIFO, 200 deep, 17 MiB, .git, .DS_Store) in course/, beside the teacher's "
                      "notes.txt and a secret, with links planted in OUT", entries, spec,
                      argv=["grade", "course/class", "--exercises", "ex.json", "--jobs", "2", "--timeout", "60"],
                      timeout=180, timed=True)


def build(ctx):
    inc, _, _ = include_cases(ctx)
    names, _ = name_cases(ctx)
    return (link_cases(ctx) + inc + names + special_cases(ctx) + location_cases(ctx) + check_json_cases(ctx)
            + [e2e_case(ctx)])
