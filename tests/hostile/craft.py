"""Files for the hostile-input suite: valid small inputs and hostile ones.

Standard library only. Every maker writes into a directory it is given and
returns the path; nothing here runs whitted.
"""
import json
import os
import socket
import stat
import struct
import zlib

# A tiny but complete scene: every section of the loader, 8 x 8 pixels, depth 2,
# so a case that is (wrongly) accepted still finishes in well under a second.
BASE_SCENE = {
    "camera": {"position": [0, 1.5, -6], "look_at": [0, 0.8, 0], "vfov": 45},
    "image": {"width": 8, "height": 8},
    "trace": {"max_depth": 2, "aa": 1, "min_weight": 0},
    "background": [0.2, 0.3, 0.8],
    "ambient": [1, 1, 1],
    "lights": [{"position": [-4, 6, -3], "color": [1, 1, 1]}],
    "materials": {
        "mirror": {"ka": 0.1, "kd": 0.2, "ks": 0.6, "shininess": 50, "kr": 0.8},
        "glass": {"ka": 0, "kd": 0.02, "ks": 0.5, "shininess": 100, "kr": 0.1, "kt": 0.9, "ior": 1.5},
        "red": {"ka": [0.1, 0, 0], "kd": [0.8, 0, 0]},
        "yellow": {"ka": [0.1, 0.1, 0], "kd": [0.8, 0.8, 0]},
    },
    "spheres": [
        {"center": [1.2, 1, 0.5], "radius": 1, "material": "mirror"},
        {"center": [-1.2, 1, -0.5], "radius": 1, "thickness": 0.1, "material": "glass"},
    ],
    "checkerboard": {"height": 0, "size": 1, "materials": ["red", "yellow"]},
}


def scene_text(**changes):
    """The base scene as JSON text, with top-level keys replaced (None removes one)."""
    s = json.loads(json.dumps(BASE_SCENE))
    for k, v in changes.items():
        if v is None:
            s.pop(k, None)
        else:
            s[k] = v
    return json.dumps(s, indent=1)


def write(path, data):
    mode = "wb" if isinstance(data, (bytes, bytearray)) else "w"
    with open(path, mode) as f:
        f.write(data)
    return path


# --- PNG ---------------------------------------------------------------------

def _chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)


def png_bytes(width, height, pixel=(128, 64, 32), declared=None):
    """An 8-bit RGB PNG filled with one colour. `declared` = (w, h) puts another
    size in IHDR (its CRC still valid) while the data stays width x height."""
    w, h = declared or (width, height)
    ihdr = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)
    row = b"\0" + bytes(pixel) * width
    idat = zlib.compress(row * height, 6)
    return b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", ihdr) + _chunk(b"IDAT", idat) + _chunk(b"IEND", b"")


def big_png_bytes(width, height):
    """A large black PNG, compressed fast (the encoder in whitted is what is slow)."""
    c = zlib.compressobj(1)
    row = b"\0" + b"\0" * (3 * width)
    parts = [c.compress(row) for _ in range(height)]
    idat = b"".join(parts) + c.flush()
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", ihdr) + _chunk(b"IDAT", idat) + _chunk(b"IEND", b"")


# --- OpenEXR -----------------------------------------------------------------

def _attr(name, kind, value):
    return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value


def exr_bytes(width, height, value=0.5, window=None):
    """A scanline, uncompressed, float RGB OpenEXR file. `window` =
    (xmin, ymin, xmax, ymax) declares another data window while the pixel data
    written stays width x height (so a huge window is a lie of the header)."""
    xmin, ymin, xmax, ymax = window or (0, 0, width - 1, height - 1)
    chans = b""
    for c in (b"B", b"G", b"R"):
        chans += c + b"\0" + struct.pack("<iB3xii", 2, 0, 1, 1)
    chans += b"\0"
    header = b"\x76\x2f\x31\x01" + struct.pack("<i", 2)
    header += _attr("channels", "chlist", chans)
    header += _attr("compression", "compression", b"\0")
    header += _attr("dataWindow", "box2i", struct.pack("<iiii", xmin, ymin, xmax, ymax))
    header += _attr("displayWindow", "box2i", struct.pack("<iiii", 0, 0, width - 1, height - 1))
    header += _attr("lineOrder", "lineOrder", b"\0")
    header += _attr("pixelAspectRatio", "float", struct.pack("<f", 1.0))
    header += _attr("screenWindowCenter", "v2f", struct.pack("<ff", 0.0, 0.0))
    header += _attr("screenWindowWidth", "float", struct.pack("<f", 1.0))
    header += b"\0"
    # One uncompressed scanline per chunk: int32 y, int32 size, then B, G, R rows.
    line = struct.pack("<f", value) * width * 3
    table_end = len(header) + 8 * height
    offsets, chunks, pos = [], b"", table_end
    for y in range(height):
        block = struct.pack("<ii", ymin + y, len(line)) + line
        offsets.append(pos)
        chunks += block
        pos += len(block)
    return header + b"".join(struct.pack("<Q", o) for o in offsets) + chunks


# --- Special files -----------------------------------------------------------

def make_fifo(path):
    os.mkfifo(path)
    return path


def make_socket(path):
    s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        s.bind(path)
    finally:
        s.close()
    return path


def make_unreadable(path, data=b"{}"):
    write(path, data)
    os.chmod(path, 0)
    return path


def is_root():
    return os.geteuid() == 0


# --- Scene content -----------------------------------------------------------

def deep(depth, opener="[", closer="]", closed=True):
    return opener * depth + (closer * depth if closed else "")


def deep_objects(depth):
    return '{"a":' * depth + "0" + "}" * depth


def many_materials(count):
    mats = ",".join('"m%d": {"kd": 0.5}' % i for i in range(count))
    base = scene_text()
    return base.replace('"materials": {', '"materials": {' + mats + ",", 1)


def many_duplicate_keys(count):
    body = ",".join('"ambient": 0' for _ in range(count))
    return scene_text()[:-1].rstrip() + "," + body + "}"


def many_unknown_keys(count):
    body = ",".join('"zz%d": 0' % i for i in range(count))
    return scene_text()[:-1].rstrip() + "," + body + "}"


def big_spheres_scene(target_bytes):
    """A valid scene made big by its sphere list (about target_bytes)."""
    one = '{"center": [1.5, 2.5, 3.5], "radius": 0.25, "material": "mirror"}'
    count = max(1, target_bytes // (len(one) + 2))
    spheres = "[" + ",\n".join([one] * count) + "]"
    s = json.loads(scene_text())
    s["spheres"] = "@@"
    return json.dumps(s).replace('"@@"', spheres), count


def big_comment_scene(target_bytes):
    """A valid scene preceded by target_bytes of // comments."""
    line = "// " + "x" * 76 + "\n"
    return line * (target_bytes // len(line)) + scene_text()


def big_string_scene(target_bytes):
    """A scene with an unknown key whose value is one huge string."""
    return scene_text()[:-1].rstrip() + ', "notes": "' + "y" * target_bytes + '"}'


def file_kind(path):
    try:
        st = os.lstat(path)
    except FileNotFoundError:
        return "missing"
    m = st.st_mode
    if stat.S_ISLNK(m):
        return "symlink"
    if stat.S_ISDIR(m):
        return "dir"
    if stat.S_ISREG(m):
        return "file"
    if stat.S_ISFIFO(m):
        return "fifo"
    if stat.S_ISSOCK(m):
        return "socket"
    return "other"
