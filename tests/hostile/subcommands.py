"""Every subcommand as the suite sees it: a small valid command line, the
file arguments it reads (its input roles) and the files it writes (its
output roles). A case replaces one role's file with a hostile one and keeps
the rest valid, so the command has exactly one thing to object to.
"""
import json
import os
import shutil

import craft

# Every case runs at 8 x 8 pixels unless size is the point.
SMALL = ["--width", "8", "--height", "8"]


class Ctx:
    """What the valid inputs are made from: the source tree and a pool of
    shared (large) files made once per run."""

    def __init__(self, source, pool):
        self.source = source
        self.pool = pool

    def src(self, *parts):
        return os.path.join(self.source, *parts)


class Role:
    """One file a subcommand reads or writes.

    kind: scene, shader, image, suite, manifest, bench, script, student (input)
          or file, dir (output). nested: named inside another file of the case
          (a scene's panorama, a suite's scene) rather than on the command line.
    """

    def __init__(self, name, kind, default, nested=False, status=(1,)):
        self.name, self.kind, self.default, self.nested, self.status = name, kind, default, nested, status


class Sub:
    name = ""
    gl = True
    xvfb = False
    inputs = []
    outputs = []
    progress_re = None
    report_on_stdout = False

    def __init__(self, ctx):
        self.ctx = ctx

    def setup(self, d, paths):
        """Return the argv for `paths` (role -> argument; the other roles take
        their defaults) and, unless d is None, write into d every valid input
        whose role is not in `paths` (the hostile ones are made by the case)."""
        raise NotImplementedError

    def role(self, name):
        for r in self.inputs + self.outputs:
            if r.name == name:
                return r
        raise KeyError(name)


def write_scene(d, rel, panorama=None, text=None, **changes):
    if d is None:
        return
    if text is None:
        if panorama is not None:
            changes["panorama"] = panorama
        text = craft.scene_text(**changes)
    craft.write(os.path.join(d, rel), text)


def copy_shaders(ctx, d):
    if d is not None and not os.path.isdir(os.path.join(d, "sh")):
        shutil.copytree(ctx.src("shaders"), os.path.join(d, "sh"))


def write_images(d, a="a.png", b="b.png", paths=None):
    paths = paths or {}
    if d is None:
        return
    if "A" not in paths:
        craft.write(os.path.join(d, a), craft.png_bytes(8, 8, (120, 60, 30)))
    if "B" not in paths:
        craft.write(os.path.join(d, b), craft.png_bytes(8, 8, (121, 60, 30)))


class Render(Sub):
    name = "render"
    inputs = [Role("scene", "scene", "scene.json"), Role("shader", "shader", "sh/mine.frag.glsl"),
              Role("panorama", "image", "sky.png", nested=True)]
    outputs = [Role("-o", "file", "out.png")]

    def setup(self, d, paths):
        if "scene" not in paths:
            write_scene(d, "scene.json", panorama=paths.get("panorama"))
        argv = [self.name, paths.get("scene", "scene.json"), "-o", paths.get("-o", "out.png")] + SMALL
        if "shader" in paths:
            copy_shaders(self.ctx, d)
            argv += ["--shader", paths["shader"]]
        return argv


class Reference(Render):
    name = "reference"
    inputs = [Role("scene", "scene", "scene.json"), Role("panorama", "image", "sky.png", nested=True)]

    def setup(self, d, paths):
        return super().setup(d, paths) + ["--threads", "1"]


class Explain(Sub):
    name = "explain"
    gl = False
    inputs = [Role("scene", "scene", "scene.json"), Role("panorama", "image", "sky.png", nested=True)]
    outputs = []

    def setup(self, d, paths):
        if "scene" not in paths:
            write_scene(d, "scene.json", panorama=paths.get("panorama"))
        return ["explain", paths.get("scene", "scene.json"), "--pixel", "3,3"] + SMALL


class Compare(Sub):
    name = "compare"
    gl = False
    inputs = [Role("A", "image", "a.png"), Role("B", "image", "b.png")]
    outputs = [Role("--diff", "file", "diff.png")]

    def setup(self, d, paths):
        write_images(d, paths=paths)
        argv = ["compare", paths.get("A", "a.png"), paths.get("B", "b.png")]
        if "--diff" in paths:
            argv += ["--diff", paths["--diff"]]
        return argv


class Sheet(Sub):
    name = "sheet"
    inputs = [Role("scene", "scene", "scene.json"), Role("shader", "shader", "sh/mine.frag.glsl"),
              Role("panorama", "image", "sky.png", nested=True)]
    outputs = [Role("-o", "file", "sheet.png")]

    def setup(self, d, paths):
        if "scene" not in paths:
            write_scene(d, "scene.json", panorama=paths.get("panorama"))
        argv = ["sheet", paths.get("scene", "scene.json"), "-o", paths.get("-o", "sheet.png"),
                "--depths", "0,1", "--final-aa", "1"] + SMALL
        if "shader" in paths:
            copy_shaders(self.ctx, d)
            argv += ["--shader", paths["shader"]]
        return argv


def suite_text(scene="tiny.json", truth=None, name="tiny"):
    case = {"name": name, "scene": scene, "bound": 0.01, "why": "a tiny scene"}
    if truth:
        case["truth"] = truth
    return json.dumps({"cases": [case]})


class Stress(Sub):
    name = "stress"
    inputs = [Role("--suite", "suite", "suite.json"), Role("suite-scene", "scene", "tiny.json", nested=True),
              Role("suite-truth", "scene", "truth.json", nested=True)]
    outputs = [Role("--out", "dir", "imgs")]

    def setup(self, d, paths):
        if "--suite" not in paths and d is not None:
            craft.write(os.path.join(d, "suite.json"),
                        suite_text(paths.get("suite-scene", "tiny.json"), paths.get("suite-truth")))
        if "suite-scene" not in paths:
            write_scene(d, "tiny.json")
        argv = ["stress", "--suite", paths.get("--suite", "suite.json")]
        if "--out" in paths:
            argv += ["--out", paths["--out"]]
        return argv


def student_text(ctx):
    """Exercise 1's solution as a student would hand it in: its include of
    the tracer rewritten to the shader-directory form ("whitted.frag.glsl")
    that works from anywhere."""
    with open(ctx.src("shaders", "exercises", "solutions", "01-ray-casting.glsl")) as f:
        text = f.read()
    return text.replace('"../../', '"')


def manifest_text(ctx, scene=None, solution=None, student="student.glsl"):
    view = {"name": "spheres", "scene": scene or ctx.src("scenes", "exercises", "spheres.json"),
            "width": 8, "height": 8, "why": "tiny"}
    ex = {"number": 1, "name": "ray-casting", "title": "Ray casting", "student": student,
          "solution": solution or ctx.src("shaders", "exercises", "solutions", "01-ray-casting.glsl"),
          "switches": {"shadows": False}, "views": [view]}
    return json.dumps({"exercises": [ex]})


class Check(Sub):
    name = "check"
    report_on_stdout = True
    inputs = [Role("FILE", "student", "student.glsl"), Role("--exercises", "manifest", "ex.json"),
              Role("manifest-scene", "scene", "view.json", nested=True),
              Role("manifest-solution", "student", "solution.glsl", nested=True, status=(1, 3))]
    outputs = [Role("--out", "dir", "chk")]

    def setup(self, d, paths):
        if "--exercises" not in paths and d is not None:
            scene = paths.get("manifest-scene")
            solution = paths.get("manifest-solution")
            craft.write(os.path.join(d, "ex.json"), manifest_text(self.ctx, scene, solution))
        if "FILE" not in paths and d is not None:
            craft.write(os.path.join(d, "student.glsl"), student_text(self.ctx))
        return ["check", "1", paths.get("FILE", "student.glsl"), "--exercises", paths.get("--exercises", "ex.json"),
                "--out", paths.get("--out", "chk"), "--timeout", "60"]


class Bench(Sub):
    name = "bench"
    inputs = [Role("scene", "scene", "scene.json"), Role("--from", "bench", "bench.json")]
    outputs = [Role("--out", "dir", "bo")]
    progress_re = r"^bench: \["

    def setup(self, d, paths):
        out = ["--out", paths.get("--out", "bo")] if "--out" in paths else []
        if "--from" in paths:
            return ["bench", "--from", paths["--from"]] + out
        if "scene" not in paths:
            write_scene(d, "scene.json")
        return ["bench", paths.get("scene", "scene.json"), "--depths", "1", "--aa", "1", "--min-weights", "0",
                "--specialize", "on", "--frames", "1", "--warmup", "0"] + SMALL + out


class BenchFrom(Bench):
    """bench --from FILE: the valid bench.json is made once per run (pool)."""

    def setup(self, d, paths):
        if "--from" not in paths and d is not None:
            shutil.copy(os.path.join(self.ctx.pool, "bench-valid.json"), os.path.join(d, "bench.json"))
        out = ["--out", paths["--out"]] if "--out" in paths else []
        return ["bench", "--from", paths.get("--from", "bench.json")] + out


class View(Sub):
    name = "view"
    xvfb = True
    inputs = [Role("scene", "scene", "scene.json"), Role("shader", "shader", "sh/mine.frag.glsl"),
              Role("--script", "script", "cmds.txt", status=(1, 2))]
    outputs = [Role("--screenshot", "file", "shot.png")]

    def setup(self, d, paths):
        if "scene" not in paths:
            write_scene(d, "scene.json")
        argv = ["view", paths.get("scene", "scene.json")] + SMALL
        if "shader" in paths:
            copy_shaders(self.ctx, d)
            argv += ["--shader", paths["shader"]]
        if "--script" in paths:
            argv += ["--script", paths["--script"]]
        else:
            argv += ["--screenshot", paths.get("--screenshot", "shot.png"), "--passes", "1"]
        return argv


class Grade(Sub):
    """grade DIR: a class of one student (ann) whose exercise 1 passes, under
    the tiny manifest; the hostile parts are the grade manifest and --out."""
    name = "grade"
    report_on_stdout = True
    inputs = [Role("--manifest", "manifest", "grade.json")]
    outputs = [Role("--out", "dir", "book")]

    def setup(self, d, paths):
        if d is not None:
            craft.write(os.path.join(d, "ex.json"), manifest_text(self.ctx))
            os.makedirs(os.path.join(d, "class", "ann"), exist_ok=True)
            craft.write(os.path.join(d, "class", "ann", "1.glsl"), student_text(self.ctx))
        argv = ["grade", "class", "--exercises", "ex.json", "--out", paths.get("--out", "book"), "--jobs", "1", "--timeout", "60"]
        if "--manifest" in paths:
            argv += ["--manifest", paths["--manifest"]]
        return argv


class ExerciseCopy(Sub):
    """exercise 1 DIR: the student's copy of exercise 1 made in DIR."""
    name = "exercise"
    gl = False
    report_on_stdout = True
    inputs = [Role("--exercises", "manifest", "ex.json")]
    outputs = [Role("DIR", "dir", "copy")]

    def setup(self, d, paths):
        if "--exercises" not in paths and d is not None:
            craft.write(os.path.join(d, "ex.json"), manifest_text(self.ctx))
            craft.write(os.path.join(d, "student.glsl"), student_text(self.ctx))
        return ["exercise", "1", paths.get("DIR", "copy"), "--exercises", paths.get("--exercises", "ex.json")]


def all_subcommands(ctx):
    return {c.name if c is not BenchFrom else "bench-from": c(ctx)
            for c in (Render, Reference, Explain, Compare, Sheet, Stress, Check, Bench, BenchFrom, View, Grade, ExerciseCopy)}
