"""The generated cases, by group: subcommand x file-argument role x hostile kind,
output roles x ways of naming an input, options x hostile values, signals.

Each group is one CTest test (hostile.GROUP). Nothing here runs whitted:
build(group, ctx) returns the list of harness.Case.
"""
import json
import os
import shutil
import signal
import threading

import craft
import kinds as K
from harness import Case
from subcommands import all_subcommands, copy_shaders, student_text, write_scene

GROUPS = ["cli", "render", "reference", "explain", "compare", "sheet", "stress", "check", "bench", "view",
          "grade", "exercise", "scale", "signals", "class"]
GL_GROUPS = {"render", "sheet", "stress", "check", "bench", "view", "grade", "scale", "signals", "class"}

EXT = {"scene": ".json", "suite": ".json", "manifest": ".json", "bench": ".json", "shader": ".glsl",
       "student": ".glsl", "script": ".txt", "image": ".png"}


# --- valid files, by type -----------------------------------------------------

def make_valid(ctx, d, kind, rel):
    """A valid file of `kind` at d/rel (for output cases that rename an input)."""
    p = os.path.join(d, rel)
    os.makedirs(os.path.dirname(p), exist_ok=True)
    if kind == "scene":
        craft.write(p, craft.scene_text())
    elif kind == "image":
        craft.write(p, craft.png_bytes(8, 8))
    elif kind == "shader":
        copy_shaders(ctx, d)
        shutil.copy(ctx.src("shaders", "whitted.frag.glsl"), p)
    elif kind == "student":
        craft.write(p, student_text(ctx))
    elif kind == "script":
        craft.write(p, "frames 1\nquit\n")
    else:
        raise ValueError(kind)


OUTPUT_FILES = ("out.png", "sheet.png", "shot.png", "diff.png")
OUTPUT_DIRS = ("chk", "bo", "imgs")


def outputs_of(argv):
    """The default outputs a valid run of argv writes: (files, directories)."""
    return [a for a in argv if a in OUTPUT_FILES], [a for a in argv if a in OUTPUT_DIRS]


def file_names(arg, nested):
    base = os.path.basename(arg)
    return [base] if nested else ([arg, base] if base and base != arg else [arg])


_POOL_LOCK = threading.Lock()


def in_pool(ctx, name, maker):
    """A shared file of the pool, made once (the pool is per run)."""
    p = os.path.join(ctx.pool, name)
    with _POOL_LOCK:
        if not os.path.exists(p):
            craft.write(p + ".part", maker())
            os.rename(p + ".part", p)
    return p


# --- input roles x hostile kinds ----------------------------------------------

def input_case(sub, role, kind, group, view_xvfb=False):
    arg = kind.arg(role.default)
    if role.kind in EXT and kind.name == "missing" and not arg.endswith(EXT[role.kind]):
        arg += EXT[role.kind]
    paths = {role.name: arg}
    argv = sub.setup(None, paths)

    def setup(d, sub=sub, paths=paths, kind=kind, arg=arg, role=role):
        sub.setup(d, paths)
        if role.kind == "shader" or role.kind == "student":
            os.makedirs(os.path.join(d, os.path.dirname(arg)) if not os.path.isabs(arg) else d, exist_ok=True)
        if kind.name in ("nul-then-garbage", "trailing-garbage"):
            make_valid_for(sub.ctx, d, role, arg)
        kind.make(d, arg)

    names = kind.names(arg) if not role.nested else [os.path.basename(arg).replace(K.ESC, "")]
    if kind.name == "escape-in-name":
        names = [os.path.basename(arg).replace(K.ESC, "")]
    xvfb = sub.xvfb and view_xvfb
    files, dirs = outputs_of(argv)
    return Case(outputs=files, output_dirs=dirs, name="%s/%s/%s" % (group, role.name, kind.name), cls=kind.cls, argv=argv,
                what="%s given %s: %s" % (role.name, "(inside another input)" if role.nested else "on the command line",
                                         describe(kind, arg)),
                setup=setup, expect=kind.status or role.status, names=names, stdin=kind.stdin,
                timeout=kind.timeout + (10 if xvfb else 0), skip=kind.skip, ctrl=kind.ctrl, timed=kind.timed,
                xvfb=xvfb, progress_re=sub.progress_re, report_on_stdout=sub.report_on_stdout)


def make_valid_for(ctx, d, role, arg):
    if role.kind in ("suite", "manifest", "bench"):
        # the subcommand did not write it (its role is hostile): write the valid one here
        from subcommands import manifest_text, suite_text
        p = os.path.join(d, arg)
        if role.kind == "suite":
            craft.write(p, suite_text())
            write_scene(d, "tiny.json")
        elif role.kind == "manifest":
            craft.write(p, manifest_text(ctx))
        else:
            shutil.copy(os.path.join(ctx.pool, "bench-valid.json"), p)
    else:
        make_valid(ctx, d, role.kind, arg)


def describe(kind, arg):
    return "%s (%s)" % (kind.name.replace("-", " "), K.ESC.join(arg.split(K.ESC)).encode("unicode_escape").decode())


def typed_kinds(role):
    if role.kind in ("scene", "suite", "manifest", "bench"):
        return K.JSON_GENERIC + K.JSON_TRAILING
    if role.kind in ("shader", "student"):
        return K.SHADER
    if role.kind == "image":
        return K.IMAGE
    if role.kind == "script":
        return K.SCRIPT
    return []


def exr_arg(kind):
    if kind.name.startswith("exr-"):
        kind._arg = lambda a: os.path.splitext(a)[0] + ".exr"
    return kind


for _k in K.IMAGE:
    exr_arg(_k)


# --- scene content --------------------------------------------------------------

FLOAT_KEYS = [
    ("materials.mirror.kd", ("materials", "mirror", "kd")),
    ("materials.mirror.ka", ("materials", "mirror", "ka")),
    ("materials.mirror.ks", ("materials", "mirror", "ks")),
    ("materials.mirror.kr", ("materials", "mirror", "kr")),
    ("materials.mirror.shininess", ("materials", "mirror", "shininess")),
    ("materials.glass.kt", ("materials", "glass", "kt")),
    ("materials.glass.ior", ("materials", "glass", "ior")),
    ("spheres[0].radius", ("spheres", 0, "radius")),
    ("spheres[0].center", ("spheres", 0, "center", 0)),
    ("lights[0].position", ("lights", 0, "position", 1)),
    ("lights[0].color", ("lights", 0, "color")),
    ("background", ("background",)),
    ("ambient", ("ambient",)),
    ("camera.position", ("camera", "position", 0)),
    ("camera.look_at", ("camera", "look_at", 2)),
    ("camera.up", ("camera", "up")),
    ("checkerboard.height", ("checkerboard", "height")),
    ("checkerboard.size", ("checkerboard", "size")),
    ("checkerboard.extent", ("checkerboard", "extent")),
    ("trace.min_weight", ("trace", "min_weight")),
]


def scene_with_number(path, literal):
    s = json.loads(craft.scene_text())
    node = s
    for k in path[:-1]:
        node = node[k]
    if path[-1] == "up":
        node["up"] = ["@@", 1, 0]
    else:
        node[path[-1]] = "@@"
    return json.dumps(s, indent=1).replace('"@@"', literal)


# explain shares reference's loader and tracer: a few keys suffice there.
EXPLAIN_KEYS = ("materials.mirror.kd", "spheres[0].radius", "lights[0].color", "camera.position", "checkerboard.size")


def scene_content_cases(sub, group, strict_float):
    """Scene files whose content is hostile, given as sub's scene."""
    out = []

    def case(kind, cls, text, expect=(1,), names=("scene.json",), ctrl=False, timeout=20.0, timed=False):
        argv = sub.setup(None, {"scene": "scene.json"})

        def setup(d, text=text):
            sub.setup(d, {"scene": "scene.json"})
            craft.write(os.path.join(d, "scene.json"), text)
        files, dirs = outputs_of(argv)
        out.append(Case(outputs=files, output_dirs=dirs, name="%s/scene/%s" % (group, kind), cls=cls, argv=argv, what="scene.json: " + kind.replace("-", " "),
                        setup=setup, expect=expect, names=list(names), ctrl=ctrl, timeout=timeout, timed=timed,
                        progress_re=sub.progress_re, report_on_stdout=sub.report_on_stdout))

    for key, path in FLOAT_KEYS:
        if group == "explain" and key not in EXPLAIN_KEYS:
            continue
        # 3.5e38: just above FLT_MAX (3.4028235e38), for the colours, a radius and a position
        for literal in ("1e39", "1e-400") + (("3.5e38",) if key in ("materials.mirror.kd", "spheres[0].radius",
                                                                     "camera.position") else ()):
            if literal == "1e-400":
                expect = (1,)  # underflows to 0 in double: silently another scene
            elif key == "camera.up":
                expect = (0, 1)  # only its direction is used, on the host in double (docs/scene-format.md)
            else:
                expect = (1,) if strict_float else (0, 1)  # the CPU tracers compute in double
            case("%s=%s" % (key, literal), "float-range", scene_with_number(path, literal), expect,
                 names=(key,))
    case("kd=1e999", "float-range", scene_with_number(FLOAT_KEYS[0][1], "1e999"), names=("materials.mirror.kd",))
    case("width=1e400", "float-range", craft.scene_text(image={"width": "@@", "height": 8}).replace('"@@"', "1e400"),
         names=("image.width",))
    # Control characters, raw and escaped.
    base = craft.scene_text()
    case("escaped-escape-in-unknown-key", "control-chars", base[:-1] + ', "\\u001b[31mcolour": 1}',
         names=("[31mcolour",), ctrl=True)
    case("escaped-osc-in-material-key", "control-chars",
         base.replace('"shininess": 50', '"shininess": 50, "\\u001b]0;pwned\\u0007": 1'), names=("materials.mirror",), ctrl=True)
    case("escaped-clear-in-material-name", "control-chars",
         base.replace('"material": "glass"', '"material": "\\u001b[2Jglass"'), names=("spheres[1].material",), ctrl=True)
    case("escaped-nul-in-key", "control-chars", base[:-1] + ', "\\u0000x": 1}', ctrl=True)
    case("escaped-cr-in-key", "control-chars", base[:-1] + ', "\\rcamera": 1}', ctrl=True)
    case("raw-escape-in-string", "control-chars", base.replace('"glass"', '"gl\x1b[31mass"', 1), ctrl=True)
    # Wrong shapes of the sections.
    for key, value in (("camera", "[]"), ("spheres", "{}"), ("lights", '"x"'), ("materials", "[]"),
                       ("checkerboard", '{"materials": ["red"]}'), ("image", "[8, 8]"), ("trace", "null")):
        case("wrong-shape-%s" % key, "wrong-shape", craft.scene_text(**{key: "@@"}).replace('"@@"', value), names=(key,))
    case("missing-camera", "wrong-shape", craft.scene_text(camera=None), names=("camera",))
    # Counts: many keys and too many materials.
    case("materials-100000", "huge-keys", craft.many_materials(10 ** 5), expect=(0, 1), names=("materials",), timed=True,
         timeout=30)
    case("duplicate-keys-100000", "huge-keys", craft.many_duplicate_keys(10 ** 5), names=("ambient",), timed=True, timeout=30)
    case("unknown-keys-100000", "huge-keys", craft.many_unknown_keys(10 ** 5), names=("zz0",), timed=True, timeout=30)
    if strict_float:  # the GL's limits: the message must blame the materials, not the spheres
        case("materials-5000-used-by-1-sphere", "counts", craft.many_materials(5000), names=(": materials",))
    return out


# --- outputs ------------------------------------------------------------------

def output_cases(sub, group, out_role, xvfb):
    """Ways of writing where the command must not, or must say so."""
    cases = []
    role = sub.role(out_role)
    main = sub.inputs[0]
    ext = ".png"

    def add(kind, cls, paths, what, pre, expect, names=(), outputs=(), keep_links=(), output_dirs=(), ctrl=False,
            timeout=20.0):
        argv = sub.setup(None, paths)

        def setup(d, paths=paths, pre=pre):
            sub.setup(d, paths)
            pre(d)
        cases.append(Case(name="%s/%s/%s" % (group, out_role, kind), cls=cls, argv=argv, what=what, setup=setup,
                          expect=expect, names=list(names), outputs=outputs, keep_links=keep_links,
                          output_dirs=output_dirs, ctrl=ctrl, xvfb=xvfb, timeout=timeout + (10 if xvfb else 0),
                          progress_re=sub.progress_re, report_on_stdout=sub.report_on_stdout))

    if role.kind == "file":
        s = "s" + ext  # an input whose name is a valid output name

        def valid_main(d, rel=s):
            make_valid(sub.ctx, d, main.kind, rel)

        for kind, out in (("same-path", s), ("dot-slash", "./" + s), ("dot-dot", "sub/../" + s)):
            add("names-input-" + kind, "output-names-input", {main.name: s, out_role: out},
                "%s is %s, and %s names it as %s" % (main.name, s, out_role, out),
                lambda d, f=valid_main: (f(d), os.makedirs(os.path.join(d, "sub"), exist_ok=True)), (1, 2), names=(s,))
        add("names-input-absolute", "output-names-input", {main.name: s, out_role: "@ABS@/" + s},
            "%s is %s, and %s names it by its absolute path" % (main.name, s, out_role), valid_main, (1, 2), names=(s,))
        add("names-input-hard-link", "output-names-input", {main.name: s, out_role: "h" + ext},
            "%s is %s, and %s is h%s, a hard link to it" % (main.name, s, out_role, ext),
            lambda d: (valid_main(d), os.link(os.path.join(d, s), os.path.join(d, "h" + ext))), (1, 2),
            names=("h" + ext, s))
        add("names-input-symlink", "output-names-input", {main.name: s, out_role: "l" + ext},
            "%s is %s, and %s is l%s, a symlink to it" % (main.name, s, out_role, ext),
            lambda d: (valid_main(d), os.symlink(s, os.path.join(d, "l" + ext))), (1, 2), names=("l" + ext, s),
            keep_links=("l" + ext,))
        if any(r.name == "panorama" for r in sub.inputs):
            add("names-panorama", "output-names-input", {"panorama": "sky.png", out_role: "sky.png"},
                "the scene's panorama is sky.png and %s names it" % out_role,
                lambda d: make_valid(sub.ctx, d, "image", "sky.png"), (1, 2), names=("sky.png",))
        if any(r.name == "shader" for r in sub.inputs):
            add("names-shader", "output-names-input", {"shader": "sh/frag.png", out_role: "sh/frag.png"},
                "--shader is sh/frag.png (a shader with an image's name) and %s names it" % out_role,
                lambda d: make_valid(sub.ctx, d, "shader", "sh/frag.png"), (1, 2), names=("frag.png",))
        if sub.name == "compare":
            for other in ("b.png", "./b.png"):
                add("names-B" + ("-dot-slash" if other.startswith("./") else ""), "output-names-input", {out_role: other},
                    "--diff names image B as %s" % other, lambda d: None, (1, 2), names=("b.png",))
        if sub.name == "view":
            add("script-screenshot-names-scene", "output-names-input", {"scene": s, "--script": "cmds.txt"},
                "the script's screenshot command names the scene %s" % s,
                lambda d: (valid_main(d), craft.write(os.path.join(d, "cmds.txt"), "frames 1\nscreenshot %s\nquit\n" % s)),
                (1, 2), names=(s,))
        # Symlinked outputs: refuse, or write through and say so; the link stays.
        add("symlink-to-other-file", "symlink-output", {out_role: "out" + ext},
            "%s is out%s, a symlink to other%s (a regular file that is no input)" % (out_role, ext, ext),
            lambda d: (craft.write(os.path.join(d, "other" + ext), b"precious"), os.symlink("other" + ext, os.path.join(d, "out" + ext))),
            (0, 1, 2), names=("out" + ext,), outputs=("other" + ext,), keep_links=("out" + ext,))
        add("dangling-symlink", "symlink-output", {out_role: "out" + ext},
            "%s is out%s, a symlink to gone%s, which does not exist" % (out_role, ext, ext),
            lambda d: os.symlink("gone" + ext, os.path.join(d, "out" + ext)), (0, 1, 2), names=("out" + ext,),
            outputs=("gone" + ext,), keep_links=("out" + ext,))
        # Unwritable places, found before the work.
        add("missing-directory", "unwritable-output", {out_role: "nodir/out" + ext}, "%s is in a directory that does not exist" % out_role,
            lambda d: None, (1,), names=("nodir",))
        add("under-a-file", "unwritable-output", {out_role: "file.txt/out" + ext}, "%s is under a regular file" % out_role,
            lambda d: craft.write(os.path.join(d, "file.txt"), "x"), (1,), names=("file.txt",))
        add("is-a-directory", "unwritable-output", {out_role: "out" + ext}, "%s is an existing directory" % out_role,
            lambda d: os.mkdir(os.path.join(d, "out" + ext)), (1, 2, 3), names=("out" + ext,))
        add("is-a-fifo", "special-file", {out_role: "out" + ext}, "%s is a FIFO nobody reads" % out_role,
            lambda d: craft.make_fifo(os.path.join(d, "out" + ext)), (0, 1, 2, 3), names=("out" + ext,),
            outputs=("out" + ext,))
        add("escape-in-name-bad-extension", "control-chars", {out_role: K.ESC + "out.jpg"},
            "%s has an escape sequence in its name and a .jpg extension" % out_role, lambda d: None, (2,),
            names=("[31mout.jpg",), ctrl=True)
        add("escape-in-name", "control-chars", {out_role: K.ESC + "out.png"},
            "%s has an escape sequence in its (valid) name: the stdout summary must not echo it raw" % out_role,
            lambda d: None, (0,), outputs=(K.ESC + "out.png",), ctrl=True)
        add("existing-regular-file", "baseline", {out_role: "out" + ext}, "%s exists (a regular file, no input): replaced" % out_role,
            lambda d: craft.write(os.path.join(d, "out" + ext), b"old"), (0,), outputs=("out" + ext,))
        if sub.name in ("render", "reference"):
            add("under-a-file-16384-frame", "unwritable-output",
                {out_role: "file.txt/out" + ext},
                "%s is under a regular file and the frame is 16384 x 16384: must fail before rendering" % out_role,
                lambda d: craft.write(os.path.join(d, "file.txt"), "x"), (1,), names=("file.txt",))
            cases[-1].argv = [a if a != "8" else "16384" for a in cases[-1].argv]
    else:
        inside = {"stress": "tiny-gl.png", "check": "spheres-yours.png", "bench": "bench.json", "grade": "gradebook.csv",
                  "exercise": "student.glsl"}[sub.name]
        add("is-a-file", "output-dir-is-file", {out_role: "d.txt"}, "%s is a regular file" % out_role,
            lambda d: craft.write(os.path.join(d, "d.txt"), "x"), (1, 2), names=("d.txt",))
        add("is-a-fifo", "output-dir-is-file", {out_role: "d.fifo"}, "%s is a FIFO" % out_role,
            lambda d: craft.make_fifo(os.path.join(d, "d.fifo")), (1, 2), names=("d.fifo",))
        add("under-a-file", "output-dir-is-file", {out_role: "d.txt/sub"}, "%s is under a regular file" % out_role,
            lambda d: craft.write(os.path.join(d, "d.txt"), "x"), (1, 2, 3), names=("d.txt",))
        add("is-dev-null", "output-dir-is-file", {out_role: "/dev/null"}, "%s is /dev/null" % out_role,
            lambda d: None, (1, 2), names=("/dev/null",))
        if sub.name in ("check", "grade", "bench"):
            # An output folder is walked with openat (core/output_tree): a
            # link planted in it is replaced, and what it names is untouched.
            add("symlink-inside", "symlink-output", {out_role: "od"},
                "%s/%s is a symlink to a regular file outside it: replaced, never written through" % (out_role, inside),
                lambda d: (os.mkdir(os.path.join(d, "od")), craft.write(os.path.join(d, "precious"), b"precious"),
                           os.symlink("../precious", os.path.join(d, "od", inside))),
                (0, 1, 2), names=(inside,), output_dirs=("od",))
        else:
            add("symlink-inside", "symlink-output", {out_role: "od"},
                "%s/%s is a symlink to a regular file outside it" % (out_role, inside),
                lambda d: (os.mkdir(os.path.join(d, "od")), craft.write(os.path.join(d, "precious"), b"precious"),
                           os.symlink("../precious", os.path.join(d, "od", inside))),
                (0, 1, 2), names=(inside,), outputs=("precious",), output_dirs=("od",), keep_links=(os.path.join("od", inside),))
        add("escape-in-name-under-file", "control-chars", {out_role: "d.txt/" + K.ESC + "sub"},
            "%s has an escape sequence and lies under a regular file" % out_role,
            lambda d: craft.write(os.path.join(d, "d.txt"), "x"), (1, 2, 3), names=("d.txt",), ctrl=True)
        # An input with the name of one of the outputs, inside the output directory.
        if sub.name == "bench":
            add("scene-named-like-output", "output-names-input", {"scene": "od/bench.json", out_role: "od"},
                "the scene is od/bench.json and --out is od", lambda d: make_valid(sub.ctx, d, "scene", "od/bench.json"),
                (1, 2), names=("bench.json",))
        elif sub.name == "check":
            add("student-named-like-output", "output-names-input", {"FILE": "od/spheres-yours.png", out_role: "od"},
                "the student's shader is od/spheres-yours.png and --out is od",
                lambda d: make_valid(sub.ctx, d, "student", "od/spheres-yours.png"), (1, 2), names=("spheres-yours.png",))
        elif sub.name == "stress":
            add("scene-named-like-output", "output-names-input", {"suite-scene": "od/tiny-gl.png", out_role: "od"},
                "the suite's scene is od/tiny-gl.png and --out is od",
                lambda d: make_valid(sub.ctx, d, "scene", "od/tiny-gl.png"), (1, 2), names=("tiny-gl.png",))
    return cases


# --- options --------------------------------------------------------------------

NUMERIC = {
    "render": ["--width", "--height", "--depth", "--aa", "--min-weight", "--timeout", "--tile"],
    "reference": ["--width", "--height", "--depth", "--aa", "--min-weight", "--timeout", "--threads"],
    "explain": ["--width", "--height", "--depth", "--aa", "--min-weight"],
    "compare": ["--tolerance", "--max-mean", "--max-error", "--max-over-1", "--max-over-2", "--max-over-8",
                "--max-outside", "--min-psnr", "--max-nan", "--max-inf"],
    "sheet": ["--width", "--height", "--min-weight", "--final-aa", "--columns", "--depths"],
    "bench": ["--depths", "--aa", "--min-weights", "--width", "--height", "--spheres", "--frames", "--warmup"],
    "check": ["--timeout"],
    "view": ["--width", "--height", "--depth", "--aa", "--passes"],
    "grade": ["--jobs", "--timeout", "--limit"],
}
# strtod spells them many ways; these four cover NaN, infinity and overflow to infinity.
NOT_FINITE = ["nan", "-nan", "inf", "1e999"]

# (subcommands, option, value, allowed statuses, class, what)
ODD_VALUES = [
    (("render", "reference", "explain", "sheet"), "--min-weight", "1/255", (0, 2), "option-value", "a fraction"),
    (("render", "reference", "explain", "sheet"), "--min-weight", "1e-400", (0, 2), "float-range", "underflows to 0"),
    (("render", "reference", "explain", "sheet", "view"), "--width", "8x", (2,), "nul-garbage", "trailing garbage"),
    (("render", "reference", "explain"), "--width", "", (2,), "option-value", "empty"),
    (("render", "reference", "explain", "sheet"), "--width", "99999999999999999999", (2,), "option-value", "beyond any integer"),
    (("render", "reference", "explain"), "--width", "-8", (2,), "option-value", "negative"),
    (("render", "reference", "explain"), "--depth", "2.5", (2,), "option-value", "not an integer"),
    (("render", "reference"), "--timeout", "1e300", (0, 2), "option-value", "huge"),
    (("reference",), "--threads", "50000", (0, 2), "counts", "tens of thousands of threads"),
    (("reference",), "--threads", "4294967297", (0, 2), "counts", "beyond 32 bits"),
    (("reference",), "--threads", "-1", (2,), "counts", "negative"),
    (("sheet",), "--columns", "100000", (2,), "counts", "a hundred thousand columns"),
    (("bench",), "--spheres", "100000", (2,), "counts", "a hundred thousand spheres"),
    (("bench",), "--min-weights", "1/0", (2,), "nan-option", "a division by zero"),
    (("bench",), "--min-weights", "0/0", (2,), "nan-option", "0/0"),
    (("bench",), "--min-weights", "0,nan", (2,), "nan-option", "NaN in a list"),
    (("bench",), "--sizes", "nanxnan", (2,), "nan-option", "NaN sizes"),
    (("bench",), "--sizes", "100000x8", (2,), "counts", "a huge size"),
    (("bench",), "--sizes", "1e400x8", (2,), "float-range", "an overflowing size"),
    (("bench",), "--frames", "1e9", (2,), "counts", "a billion frames"),
    (("compare",), "--max-nan", "-1", (2,), "option-value", "a negative count"),
    (("compare",), "--tolerance", "256", (2,), "option-value", "above 255"),
    (("check",), "--timeout", "1e-400", (0, 1), "float-range", "underflows to 0: no limit (issue 24: one --timeout, 0 = none)"),
    (("render", "sheet", "reference", "explain"), "--model", K.ESC + "course", (2,), "control-chars", "an escape sequence"),
    (("render", "sheet", "bench", "stress", "check"), "--backend", "\x1b[2Jegl", (2,), "control-chars", "an escape sequence"),
    (("stress",), "--case", K.ESC + "tiny", (2,), "control-chars", "an escape sequence"),
]


def option_cases(sub, group, subname):
    cases = []
    base = sub.setup(None, {})

    def without(argv, opt):
        out, skip = [], False
        for a in argv:
            if skip:
                skip = False
                continue
            if a == opt:
                skip = True
                continue
            out.append(a)
        return out

    def add(opt, value, expect, cls, what, extra=(), check=None):
        argv = without(base, opt) + [opt, value] + list(extra)
        ctrl = any(ord(c) < 0x20 for c in value)

        def setup(d):
            sub.setup(d, {})
        tag = value.encode("unicode_escape").decode().replace("/", "%") or "empty"
        cases.append(Case(name="%s/%s=%s" % (group, opt, tag), cls=cls, argv=argv, what="%s %s: %s" % (opt, tag, what),
                          setup=setup, expect=expect, names=[opt], ctrl=ctrl, check=check,
                          outputs=outputs_of(argv)[0], output_dirs=outputs_of(argv)[1], progress_re=sub.progress_re, report_on_stdout=sub.report_on_stdout))

    for opt in NUMERIC.get(subname, []):
        for v in NOT_FINITE:
            add(opt, v, (2,), "nan-option", "not a finite number")
    if subname == "explain":
        for v in ("nan,1", "1,inf", "1e999,1", "99999999999,1", "1,2,3", "1,"):
            add("--pixel", v, (2,), "nan-option" if "n" in v or "e" in v else "option-value", "a hostile pixel")
        for v in ("nan,0.5", "0.5,inf", "-inf,0.5", "0.5,1e999"):
            add("--sample", v, (2,), "nan-option", "a hostile sample")
    for subs, opt, value, expect, cls, what in ODD_VALUES:
        if subname not in subs:
            continue
        check, extra = None, ()
        if value == "1/255" and subname in ("render", "reference", "explain"):
            extra = ("--json",)

            def check(r):
                if r.status != 0:
                    return []
                try:
                    got = json.loads(r.stdout.decode().strip().splitlines()[-1])["min_weight"]
                except Exception as e:
                    return ["--min-weight 1/255 accepted, but no JSON min_weight to check (%s)" % e]
                return [] if abs(got - 1 / 255) < 1e-9 else ["--min-weight 1/255 accepted as %r" % got]
        add(opt, value, expect, cls, what, extra, check)
    # The parser's own errors, in whitted's style.
    for argv, what, names in ((base + ["--bogus"], "an unknown option", ["--bogus"]),
                              (base + ["--" + K.ESC + "x"], "an unknown option with an escape sequence", ["[31mx"]),
                              (base + ["extra-positional", "another"], "extra positional arguments", ["extra-positional", "another"]),
                              ([subname if subname != "bench-from" else "bench"], "no arguments", [])):
        if subname in ("bench", "stress", "check", "compare") and what == "no arguments":
            continue  # these have defaults for everything / other status rules
        cases.append(Case(name="%s/parser/%s" % (group, what.replace(" ", "-")), cls="cli", argv=argv, what=what,
                          setup=lambda d: sub.setup(d, {}),
                          # bench takes any number of scenes: extra words are scene names
                          expect=(1, 2) if subname == "bench" and what == "extra positional arguments" else (2,), names=names,
                          outputs=outputs_of(argv)[0], output_dirs=outputs_of(argv)[1],
                          ctrl=K.ESC in "".join(argv), progress_re=sub.progress_re, report_on_stdout=sub.report_on_stdout))
    return cases


# --- the top level --------------------------------------------------------------

TYPOS = [("rendr", "render"), ("Render", "render"), ("refrence", "reference"), ("comapre", "compare"),
         ("stres", "stress"), ("veiw", "view"), ("explian", "explain"), ("chek", "check"), ("shet", "sheet"),
         ("bnech", "bench"), ("benchmark", "bench"), ("references", "reference")]


def cli_cases():
    cases = []

    def not_required(r):
        return ["says 'A subcommand is required' for an unknown subcommand"] if b"subcommand is required" in r.stderr else []

    for typo, near in TYPOS:
        cases.append(Case(name="cli/unknown-subcommand/" + typo, cls="unknown-subcommand", argv=[typo, "x.json"],
                          what="an unknown subcommand, nearest %s" % near, expect=(2,), names=[near], check=not_required))
    cases.append(Case(name="cli/unknown-subcommand/escape", cls="control-chars", argv=[K.ESC + "render"],
                      what="a subcommand with an escape sequence", expect=(2,), names=["render"], ctrl=True))
    cases.append(Case(name="cli/unknown-subcommand/empty", cls="unknown-subcommand", argv=[""], what="an empty subcommand",
                      expect=(2,)))
    cases.append(Case(name="cli/no-subcommand", cls="cli", argv=[], what="no subcommand", expect=(2,)))
    cases.append(Case(name="cli/unknown-flag", cls="cli", argv=["--bogus"], what="an unknown top-level flag",
                      expect=(2,), names=["--bogus"]))
    cases.append(Case(name="cli/version", cls="baseline", argv=["--version"], what="--version", expect=(0,),
                      check=lambda r: [] if r.stdout.startswith(b"whitted ") else ["--version printed %r" % r.stdout[:40]]))
    return cases


# --- signals ----------------------------------------------------------------------

EMPTY_SCENE = {"camera": {"position": [0, 0, -5], "look_at": [0, 0, 0], "vfov": 45}, "image": {"width": 8, "height": 8},
               "background": [0.2, 0.3, 0.8]}


def signal_cases(ctx):
    cases = []
    sigs = [signal.SIGINT, signal.SIGTERM, signal.SIGHUP]
    big_png = lambda: in_pool(ctx, "big-4096.png", lambda: craft.big_png_bytes(4096, 4096))

    def add(name, argv, setup, sig, how, what, timeout=120.0, extra=()):
        cases.append(Case(name="signals/%s/%s" % (name, signal.Signals(sig).name), cls="signal", argv=argv,
                          what="%s; %s sent %s" % (what, signal.Signals(sig).name, how), setup=setup,
                          signal=(sig, "tempfile", ".") if how == "during the write" else (sig, "delay", 4.0),
                          timeout=timeout, expect=(128 + sig,), extra_inputs=extra, timed=True))

    def scene(d, **kw):
        s = dict(EMPTY_SCENE, **kw)
        craft.write(os.path.join(d, "scene.json"), json.dumps(s))

    for i, sig in enumerate(sigs):
        ext = (".png", ".exr", ".png")[i]
        big = ["--width", "4096", "--height", "4096"]
        add("reference-write" + ext, ["reference", "scene.json", "-o", "big" + ext, "--depth", "0"] + big,
            lambda d: scene(d), sig, "during the write", "reference of an empty 4096 x 4096 scene")
        add("render-write" + ext, ["render", "scene.json", "-o", "big" + ext, "--depth", "0"] + big,
            lambda d: scene(d), sig, "during the write", "render of an empty 4096 x 4096 scene")
        add("sheet-write", ["sheet", "scene.json", "-o", "big.png", "--depths", "0", "--final-aa", "1"] + big,
            lambda d: scene(d), sig, "during the write", "a one-frame 4096 x 4096 sheet")

        def cmp_setup(d):
            os.symlink(big_png(), os.path.join(d, "a.png"))
            os.symlink(big_png(), os.path.join(d, "b.png"))
        add("compare-diff-write", ["compare", "a.png", "b.png", "--diff", "diff.png"], cmp_setup, sig, "during the write",
            "compare of two 4096 x 4096 images with --diff", extra=(os.path.join(ctx.pool, "big-4096.png"),))
        heavy = ["--width", "2048", "--height", "2048", "--depth", "8"]
        add("render-frame", ["render", "scene.json", "-o", "out.png", "--aa", "4"] + heavy,
            lambda d: write_scene(d, "scene.json"), sig, "after 4 s", "render of a 2048 x 2048 seed-like frame, aa 4")
        add("reference-frame", ["reference", "scene.json", "-o", "out.png"] + heavy,
            lambda d: write_scene(d, "scene.json"), sig, "after 4 s", "reference of a 2048 x 2048 seed-like frame")
        add("sheet-frames", ["sheet", "scene.json", "-o", "out.png"] + heavy[:4],
            lambda d: write_scene(d, "scene.json"), sig, "after 4 s", "sheet of 2048 x 2048 frames")

        def stress_setup(d):
            craft.write(os.path.join(d, "suite.json"), json.dumps({"cases": [
                {"name": "big", "scene": "scene.json", "bound": 0.01, "why": "slow"}]}))
            write_scene(d, "scene.json", image={"width": 2048, "height": 2048}, trace={"max_depth": 8})
        add("stress", ["stress", "--suite", "suite.json", "--out", "imgs"], stress_setup, sig, "after 4 s",
            "stress suite of one 2048 x 2048 case")

        def check_setup(d):
            m = json.loads(__import__("subcommands").manifest_text(ctx))
            m["exercises"][0]["views"][0].update(width=4096, height=4096)
            craft.write(os.path.join(d, "ex.json"), json.dumps(m))
            craft.write(os.path.join(d, "student.glsl"), student_text(ctx))
        add("check", ["check", "1", "student.glsl", "--exercises", "ex.json", "--out", "chk"], check_setup, sig,
            "after 4 s", "check of a 4096 x 4096 view (child processes)")
        add("bench", ["bench", "scene.json", "--depths", "8", "--aa", "4", "--min-weights", "0", "--specialize", "on",
                      "--frames", "20", "--warmup", "0", "--width", "1024", "--height", "1024", "--out", "bo"],
            lambda d: write_scene(d, "scene.json"), sig, "after 4 s", "bench of one 1024 x 1024 point, 20 frames")
    return cases


# --- scale: 50 MB scenes ------------------------------------------------------------

def scale_cases(ctx, subs):
    cases = []
    mb50 = 50 * 10 ** 6
    makers = [
        ("50MB-of-spheres", lambda: craft.big_spheres_scene(mb50)[0], (0, 1), ["spheres"]),
        ("50MB-of-comments", lambda: craft.big_comment_scene(mb50), (0, 1), []),
        ("50MB-string-in-unknown-key", lambda: craft.big_string_scene(mb50), (1,), ["notes"]),
        ("materials-1000000", lambda: craft.many_materials(10 ** 6), (0, 1), ["materials"]),
    ]
    for name, make, expect, names in makers:
        for subname in ("reference", "explain", "render"):
            sub = subs[subname]
            path = os.path.join(ctx.pool, name + ".json")
            argv = sub.setup(None, {"scene": path})

            def setup(d, sub=sub, path=path, name=name, make=make):
                in_pool(ctx, name + ".json", make)
                sub.setup(d, {"scene": path})
            cases.append(Case(outputs=outputs_of(argv)[0], name="scale/%s/%s" % (subname, name), cls="big-scene", argv=argv,
                              what="the scene is %s (shared, %s)" % (name, path), setup=setup, expect=expect,
                              names=[name + ".json"] + names, timeout=30.0, timed=True, extra_inputs=[path]))
    return cases


# --- baselines ------------------------------------------------------------------------

def baseline_cases(sub, group, outputs, xvfb, extra_paths=None):
    paths = dict(extra_paths or {})
    argv = sub.setup(None, paths)

    def setup(d):
        sub.setup(d, paths)
        if "shader" in paths:
            make_valid(sub.ctx, d, "shader", paths["shader"])
    return [Case(name="%s/baseline%s" % (group, "-" + "-".join(paths) if paths else ""), cls="baseline", argv=argv,
                 what="the valid command (the suite is meaningless if this fails)", setup=setup, expect=(0,),
                 outputs=outputs[0], output_dirs=outputs[1], xvfb=xvfb, timeout=60.0)]


# --- the groups ---------------------------------------------------------------------

def build(group, ctx):
    subs = all_subcommands(ctx)
    if group == "cli":
        return cli_cases()
    if group == "scale":
        return scale_cases(ctx, subs)
    if group == "signals":
        return signal_cases(ctx)
    if group == "class":  # whole classes through `whitted grade` (class_cases.py)
        import class_cases
        return class_cases.build(ctx)
    cases = []
    names = [group] + (["bench-from"] if group == "bench" else [])
    for subname in names:
        sub = subs[subname]
        label = subname
        view_xvfb = subname == "view"
        outs = {"render": (["out.png"], []), "reference": (["out.png"], []), "explain": ([], []),
                "compare": ([], []), "sheet": (["sheet.png"], []), "stress": ([], []), "check": ([], ["chk"]),
                "bench": ([], []), "bench-from": ([], []), "view": (["shot.png"], []), "grade": ([], ["book"]),
                "exercise": ([], ["copy"])}[subname]
        cases += baseline_cases(sub, label, outs, view_xvfb)
        if subname in ("render", "sheet"):
            cases += baseline_cases(sub, label, outs, view_xvfb, {"shader": "sh/mine.frag.glsl"})
        if subname == "compare":
            cases += baseline_cases(sub, label, (["diff.png"], []), False, {"--diff": "diff.png"})
        for role in sub.inputs:
            if subname == "bench" and role.name == "--from":
                continue  # bench-from covers it
            if subname == "bench-from" and role.name != "--from":
                continue
            kinds = K.GENERIC + typed_kinds(role)
            if subname == "view":  # slow: a few kinds only
                keep = {"missing", "directory", "fifo", "dev-zero", "escape-in-name", "nul-then-garbage", "deep-array-100000",
                        "include-fifo", "number-nan", "escape-in-command"}
                kinds = [k for k in kinds if k.name in keep]
            for k in kinds:
                cases.append(input_case(sub, role, k, label, view_xvfb=view_xvfb and role.name == "shader"))
        if subname in ("render", "reference", "explain"):
            cases += scene_content_cases(sub, label, strict_float=subname == "render")
        elif subname in ("sheet", "bench", "view"):
            few = [c for c in scene_content_cases(sub, label, strict_float=True)
                   if c.name.split("/")[-1] in ("materials.mirror.kd=1e39", "materials.mirror.kd=1e-400",
                                                "escaped-escape-in-unknown-key")]
            cases += few
        for role in sub.outputs:
            if subname == "bench-from":
                continue
            cases += output_cases(sub, label, role.name, xvfb=view_xvfb)
        if subname != "bench-from":
            cases += option_cases(sub, label, subname)
    for c in cases:
        c.argv = [a.replace("@ABS@", "{CASE_DIR}") for a in c.argv]
    return cases
