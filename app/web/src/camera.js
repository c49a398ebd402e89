// The camera of a view and its orbit, as the host computes them
// (app/core/camera.cpp, camera_orbit.cpp, gl/scene_upload.cpp) in double
// precision, written into the uniform block's bytes: the page's orbit moves
// the camera without asking the server.

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const mul = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
// glm::normalize: v * inversesqrt(dot(v, v)), and glm's inversesqrt is 1 / sqrt.
const normalize = (v) => mul(v, 1 / Math.sqrt(dot(v, v)));
const length = (v) => Math.sqrt(dot(v, v));
const radians = (d) => d * (Math.PI / 180);

// Rotation of v by `angle` about the unit `axis` (Rodrigues).
function rotate(v, axis, angle) {
  const c = Math.cos(angle), s = Math.sin(angle);
  return add(add(mul(v, c), mul(cross(axis, v), s)), mul(axis, dot(axis, v) * (1 - c)));
}

export function orbit(camera, yawDegrees, pitchDegrees) {
  const up = normalize(camera.up);
  let offset = sub(camera.position, camera.look_at);
  const dist = length(offset);
  if (dist === 0) return camera;
  offset = rotate(offset, up, radians(yawDegrees));
  const angle = Math.acos(Math.min(1, Math.max(-1, dot(mul(offset, 1 / dist), up))));
  const limit = radians(1);
  const pitch = Math.min(Math.max(radians(pitchDegrees), angle - Math.PI + limit), angle - limit);
  const right = normalize(cross(mul(offset, -1), up));
  offset = rotate(offset, right, -pitch);
  return { ...camera, position: add(camera.look_at, offset) };
}

export function zoom(camera, factor) {
  return { ...camera, position: add(camera.look_at, mul(sub(camera.position, camera.look_at), factor)) };
}

function basis(camera, width, height) {
  const forward = normalize(sub(camera.look_at, camera.position));
  const s = Math.max(Math.abs(camera.up[0]), Math.abs(camera.up[1]), Math.abs(camera.up[2]));
  const right = normalize(cross(forward, mul(camera.up, 1 / s)));
  const up = cross(right, forward);
  return { forward, right, up, tan: Math.tan((camera.vfov * Math.PI) / 360), aspect: width / height };
}

const positiveMod = (x, m) => {
  const r = x % m;
  return r < 0 ? r + m : r;
};

// The view's block (the server's bytes) with every member that moves with
// the camera recomputed for `camera`: what scene_block_bytes() writes.
export function blockFor(view, bytes, camera) {
  const out = bytes.slice(0);
  const f = new Float32Array(out.buffer, out.byteOffset, out.byteLength / 4);
  const L = view.layout;
  const at = (offset, v, w = 0) => {
    // A member the layout does not name (a misspelt key) must not be a silent no-op.
    if (!Number.isInteger(offset)) throw new Error(`blockFor: the layout has no such member (offset ${offset})`);
    f[offset / 4] = v[0];
    f[offset / 4 + 1] = v[1];
    f[offset / 4 + 2] = v[2];
    f[offset / 4 + 3] = w;
  };
  const eye = camera.position;
  const b = basis(camera, view.width, view.height);
  at(L.header.cam_origin, [0, 0, 0]);
  at(L.header.cam_forward, b.forward);
  at(L.header.cam_right, mul(b.right, b.tan * b.aspect));
  at(L.header.cam_up, mul(b.up, b.tan));
  if (view.checker) {
    const c = view.checker;
    f[L.header.checker / 4] = c.height - eye[1];
    if (c.extent !== null) {
      const e = c.extent;
      at(L.header.checker_bounds, [-e - eye[0], e - eye[0], -e - eye[2]], e - eye[2]);
    }
    at(L.header.checker_phase, [positiveMod(eye[0], 2 * c.size), 0, positiveMod(eye[2], 2 * c.size)], 0);
  }
  view.lights.forEach((p, i) => {
    const o = (L.lights + i * L.light_stride) / 4;
    const d = sub(p, eye);
    f[o] = d[0];
    f[o + 1] = d[1];
    f[o + 2] = d[2];
  });
  view.spheres.forEach((c, i) => {
    const o = (L.spheres + i * L.sphere_stride) / 4;
    const d = sub(c, eye);
    f[o] = d[0];
    f[o + 1] = d[1];
    f[o + 2] = d[2];
  });
  return out;
}
