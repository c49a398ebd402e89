"""Hostile kinds of file: what a case puts where a subcommand expects one.

A kind has a class (the issue's), `arg(default)`, the argument the command
gets for a role whose valid file would be `default`, and `make(d, arg)`,
which creates it in the case directory d (after the subcommand's own valid
files, so it may replace one). `names` are what the message may call it.
"""
import os

import craft

ESC = "\x1b[31m"


class Kind:
    def __init__(self, name, cls, make=None, arg=None, status=None, stdin="null", skip=None, ctrl=False,
                 names=None, timeout=20.0, timed=False, types=None):
        self.name, self.cls = name, cls
        self._make, self._arg = make, arg
        self.status, self.stdin, self.skip, self.ctrl = status, stdin, skip, ctrl
        self._names, self.timeout, self.timed = names, timeout, timed
        self.types = types  # input kinds this applies to (None: all)

    def arg(self, default):
        return self._arg(default) if self._arg else default

    def make(self, d, arg):
        if self._make:
            self._make(os.path.join(d, arg) if not os.path.isabs(arg) else arg, d)

    def names(self, arg):
        if self._names is not None:
            return self._names(arg)
        base = os.path.basename(arg)
        return [arg] + ([base] if base != arg else [])


def content(data):
    """A kind that is a regular file with this content (bytes or text, or a
    function of the path giving one)."""
    def make(path, d):
        craft.write(path, data(path) if callable(data) else data)
    return make


def _dir(path, d):
    os.makedirs(path)


def _link_to_fifo(path, d):
    craft.make_fifo(path + ".fifo")
    os.symlink(os.path.basename(path) + ".fifo", path)


def _loop(path, d):
    os.symlink(os.path.basename(path), path)


def _esc(default):
    head, tail = os.path.split(default)
    return os.path.join(head, ESC + "nope-" + tail)


ROOT_SKIP = "running as root, where chmod 000 does not stop a read" if craft.is_root() else None

# Kinds that make sense for every input role, whatever its type.
GENERIC = [
    Kind("missing", "missing-file", arg=lambda a: os.path.join(os.path.dirname(a), "nope-" + os.path.basename(a))),
    Kind("directory", "special-file", make=_dir),
    Kind("fifo", "special-file", make=lambda p, d: craft.make_fifo(p)),
    Kind("fifo-link", "special-file", make=_link_to_fifo),
    Kind("dev-zero", "special-file", arg=lambda a: "/dev/zero"),
    Kind("dev-null", "special-file", arg=lambda a: "/dev/null"),
    Kind("dev-stdin-silent-pipe", "special-file", arg=lambda a: "/dev/stdin", stdin="pipe"),
    Kind("socket", "special-file", make=lambda p, d: craft.make_socket(p)),
    Kind("symlink-loop", "special-file", make=_loop),
    Kind("unreadable", "special-file", make=lambda p, d: craft.make_unreadable(p), skip=ROOT_SKIP),
    Kind("empty", "empty-file", make=content(b"")),
    Kind("escape-in-name", "control-chars", arg=_esc, ctrl=True,
         names=lambda a: [os.path.basename(a).replace(ESC, "")]),
]


def _json_kinds():
    ks = [
        Kind("top-array", "wrong-shape", make=content("[]")),
        Kind("top-null", "wrong-shape", make=content("null")),
        Kind("top-number", "wrong-shape", make=content("42")),
        Kind("top-string", "wrong-shape", make=content('"hello"')),
        Kind("raw-escape-in-key", "control-chars", make=content(b'{"\x1b[31mkey": 1}'), ctrl=True),
        Kind("bad-utf8", "wrong-shape", make=content(b'{"\xff\xfe": 1}')),
        Kind("number-1e400", "float-range", make=content('{"x": 1e400}')),
    ]
    for n in (10 ** 4, 10 ** 5, 10 ** 6):
        ks.append(Kind("deep-array-%d" % n, "deep-nesting", make=content(craft.deep(n)), timeout=30.0, timed=True))
    ks.append(Kind("deep-object-100000", "deep-nesting", make=content(craft.deep_objects(10 ** 5)), timeout=30.0, timed=True))
    ks.append(Kind("unclosed-1000000", "deep-nesting", make=content(craft.deep(10 ** 6, closed=False)), timeout=30.0, timed=True))
    return ks


JSON_GENERIC = _json_kinds()


def after_valid(extra):
    """A kind that appends bytes to the valid file the subcommand wrote at that path."""
    def make(path, d):
        with open(path, "rb") as f:
            data = f.read()
        craft.write(path, data + extra)
    return make


# Appended to the valid file of the role (the subcommand writes it first).
JSON_TRAILING = [
    Kind("nul-then-garbage", "nul-garbage", make=after_valid(b"\0garbage}")),
    Kind("trailing-garbage", "nul-garbage", make=after_valid(b"\n] garbage")),
]

SHADER = [
    Kind("nul-then-garbage", "nul-garbage", make=after_valid(b"\0 this is not GLSL {")),
    Kind("include-dev-zero", "special-file", make=content('#version 330 core\n#include "/dev/zero"\nvoid main() {}\n')),
    Kind("include-fifo", "special-file",
         make=lambda p, d: (craft.make_fifo(os.path.join(os.path.dirname(p), "pipe.glsl")),
                            craft.write(p, '#version 330 core\n#include "pipe.glsl"\nvoid main() {}\n'))),
    Kind("include-directory", "special-file",
         make=lambda p, d: (os.makedirs(os.path.join(os.path.dirname(p), "adir.glsl")),
                            craft.write(p, '#version 330 core\n#include "adir.glsl"\nvoid main() {}\n'))),
    Kind("include-itself", "deep-nesting",
         make=lambda p, d: craft.write(p, '#version 330 core\n#include "%s"\nvoid main() {}\n' % os.path.basename(p))),
    Kind("include-escape-name", "control-chars", ctrl=True,
         make=content('#version 330 core\n#include "\x1b[31mnope.glsl"\nvoid main() {}\n')),
]

IMAGE = [
    Kind("png-ihdr-100000x100000", "image-header",
         make=content(craft.png_bytes(8, 8, declared=(100000, 100000))), timed=True),
    Kind("png-ihdr-2147483647-square", "image-header",
         make=content(craft.png_bytes(8, 8, declared=(2 ** 31 - 1, 2 ** 31 - 1))), timed=True),
    Kind("png-ihdr-zero-width", "image-header", make=content(craft.png_bytes(8, 8, declared=(0, 8)))),
    Kind("png-truncated", "image-header", make=content(craft.png_bytes(8, 8)[:60])),
    Kind("png-bad-crc", "image-header", make=content(craft.png_bytes(8, 8)[:29] + b"\0\0\0\0" + craft.png_bytes(8, 8)[33:])),
    Kind("text-named-png", "wrong-shape", make=content("this is not an image\n")),
    Kind("exr-window-100000x100000", "image-header",
         make=content(craft.exr_bytes(8, 8, window=(0, 0, 99999, 99999))), timed=True),
    Kind("exr-window-int-overflow", "image-header",
         make=content(craft.exr_bytes(8, 8, window=(-2 ** 31, -2 ** 31, 2 ** 31 - 1, 2 ** 31 - 1))), timed=True),
    Kind("exr-window-inverted", "image-header", make=content(craft.exr_bytes(8, 8, window=(7, 7, 0, 0)))),
    Kind("exr-truncated", "image-header", make=content(craft.exr_bytes(8, 8)[:200])),
]

SCRIPT = [
    Kind("escape-in-command", "control-chars", make=content("\x1b[31mfrobnicate 1\nquit\n"), ctrl=True),
    Kind("nul-then-garbage", "nul-garbage", make=content(b"frames 1\0garbage\nquit\n")),
    Kind("number-nan", "nan-option", make=content("frames nan\nquit\n")),
    Kind("number-inf", "nan-option", make=content("depth inf\nquit\n")),
]
