// The live picture: the tracer's program for the view (specialised on its
// structure by the server), compiled as GLSL ES 3.00 by WebGL2, drawn band by band into an RGBA32F target (the host's rounding
// needs the float values: an RGBA8 target rounds ties the other way), each
// band read back once its fence says the GPU is done with it, and shown.
//
// All of it runs in a worker (preview-worker.js) on an OffscreenCanvas:
// compiling the tracer takes SwiftShader a fraction of a second or more, and
// WebGL compiles on the thread that asks (no KHR_parallel_shader_compile
// there), so on the page's own thread it would freeze the editor. Bands are
// sized to take about 30 ms of GPU time: SwiftShader needs over a second for
// a deep frame, and one long draw would trip the browser's GPU watchdog.

const TARGET_MS = 30;
const hooks = typeof window !== 'undefined' ? (window.whitted = window.whitted || {}) : {};

// The host's to_8bit (app/core/image_io.cpp): lround(255 * min(c, 1)), 0 for c <= 0 or NaN.
export function to8bit(c) {
  if (!(c > 0)) return 0;
  return Math.round(255 * Math.min(c, 1));
}

// --- in the worker ------------------------------------------------------------------
export class Renderer {
  constructor(post) {
    this.post = post;
    const canvas = new OffscreenCanvas(1, 1);
    const gl = canvas.getContext('webgl2', { antialias: false, depth: false });
    if (!gl) throw new Error('this browser has no WebGL2: the preview needs it (Check still works)');
    this.gl = gl;
    if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('this browser cannot draw into float targets (EXT_color_buffer_float)');
    this.vertexSource = '';
    this.programs = new Map();  // id -> compiled
    this.vao = gl.createVertexArray();
    this.ubo = gl.createBuffer();
    this.fbo = gl.createFramebuffer();
    this.target = null;
    this.panorama = gl.createTexture();
    this.setPanorama(null);
    this.bandRows = 4;
    this.frame = null;
    this.renderer = gl.getParameter(gl.RENDERER);
    const dbg = gl.getExtension('WEBGL_debug_renderer_info');
    if (dbg) this.renderer = gl.getParameter(dbg.UNMASKED_RENDERER_WEBGL);
  }

  setPanorama(p) {
    const gl = this.gl;
    gl.bindTexture(gl.TEXTURE_2D, this.panorama);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    if (p) gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGB32F, p.width, p.height, 0, gl.RGB, gl.FLOAT, p.texels);
    else gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGB32F, 1, 1, 0, gl.RGB, gl.FLOAT, new Float32Array(3));
  }

  compile(id, fragment) {
    const gl = this.gl;
    const t0 = performance.now();
    const shader = (type, text) => {
      const s = gl.createShader(type);
      gl.shaderSource(s, text);
      gl.compileShader(s);
      return s;
    };
    const vs = shader(gl.VERTEX_SHADER, this.vertexSource);
    const fs = shader(gl.FRAGMENT_SHADER, fragment);
    const program = gl.createProgram();
    gl.attachShader(program, vs);
    gl.attachShader(program, fs);
    gl.linkProgram(program);
    let result;
    if (!gl.getShaderParameter(fs, gl.COMPILE_STATUS)) result = { log: gl.getShaderInfoLog(fs) || 'the shader does not compile' };
    else if (!gl.getShaderParameter(vs, gl.COMPILE_STATUS)) result = { log: 'vertex shader: ' + gl.getShaderInfoLog(vs) };
    else if (!gl.getProgramParameter(program, gl.LINK_STATUS)) result = { log: gl.getProgramInfoLog(program) || 'the program does not link' };
    else {
      const block = gl.getUniformBlockIndex(program, 'SceneBlock');
      result = {
        program,
        block,
        blockSize: block === gl.INVALID_INDEX ? -1 : gl.getActiveUniformBlockParameter(program, block, gl.UNIFORM_BLOCK_DATA_SIZE),
        loc: Object.fromEntries(['u_image_size', 'u_tile_origin', 'u_aa', 'u_sample_offset', 'u_panorama'].map((n) => [n, gl.getUniformLocation(program, n)])),
      };
    }
    gl.deleteShader(vs);
    gl.deleteShader(fs);
    if (result.log) gl.deleteProgram(program);
    else this.programs.set(id, result);
    return { id, log: result.log || null, blockSize: result.blockSize, ms: performance.now() - t0 };
  }

  forget(id) {
    const c = this.programs.get(id);
    if (c) this.gl.deleteProgram(c.program);
    this.programs.delete(id);
  }

  start({ frame, program, block, width, height, aa }) {
    const gl = this.gl;
    const compiled = this.programs.get(program);
    if (!compiled) return;
    gl.bindBuffer(gl.UNIFORM_BUFFER, this.ubo);
    gl.bufferData(gl.UNIFORM_BUFFER, new Uint8Array(block), gl.DYNAMIC_DRAW);
    if (this.targetWidth !== width || this.targetHeight !== height) {
      // The whole image's float target: bands are drawn into it with a
      // scissor, so gl_FragCoord is the pixel (u_tile_origin stays 0).
      if (this.target) gl.deleteTexture(this.target);
      this.target = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, this.target);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, width, height);
      gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, this.target, 0);
      this.targetWidth = width;
      this.targetHeight = height;
    }
    if (this.frame && this.frame.fence) gl.deleteSync(this.frame.fence);
    this.frame = { frame, compiled, width, height, aa, row: 0, started: performance.now(), longest: 0, fence: null, gpuMs: 0 };
    this.schedule(0);
  }

  schedule(ms) {
    if (this.timer) return;
    this.timer = setTimeout(() => {
      this.timer = null;
      this.step();
    }, ms);
  }

  // One band at a time: drawn, fenced, read back once the GPU is done.
  step() {
    const fr = this.frame;
    if (!fr) return;
    const gl = this.gl;
    if (fr.fence) {
      if (gl.getSyncParameter(fr.fence, gl.SYNC_STATUS) !== gl.SIGNALED) return this.schedule(2);
      gl.deleteSync(fr.fence);
      fr.fence = null;
      const { y, h, t0 } = fr.band;
      const ms = performance.now() - t0;
      fr.longest = Math.max(fr.longest, ms);
      fr.gpuMs += ms;
      this.bandRows = Math.max(1, Math.min(fr.height, Math.round((TARGET_MS * h) / Math.max(ms, 0.1))));
      const pixels = new Float32Array(fr.width * h * 4);
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, this.fbo);
      gl.readPixels(0, y, fr.width, h, gl.RGBA, gl.FLOAT, pixels);
      // Framebuffer row y is image row y (lib/main.glsl: row 0 is the top).
      const done = y + h >= fr.height;
      this.post({ type: 'band', frame: fr.frame, y, h, width: fr.width, pixels, ms, done,
        total: done ? performance.now() - fr.started : 0, longest: fr.longest, gpuMs: fr.gpuMs }, [pixels.buffer]);
      if (done) {
        this.frame = null;
        return;
      }
    }
    const c = fr.compiled;
    const h = Math.min(this.bandRows, fr.height - fr.row);
    gl.useProgram(c.program);
    gl.uniformBlockBinding(c.program, c.block, 0);
    gl.bindBufferBase(gl.UNIFORM_BUFFER, 0, this.ubo);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, this.panorama);
    if (c.loc.u_panorama) gl.uniform1i(c.loc.u_panorama, 0);
    gl.uniform2i(c.loc.u_image_size, fr.width, fr.height);
    gl.uniform2i(c.loc.u_tile_origin, 0, 0);
    gl.uniform1i(c.loc.u_aa, fr.aa);
    gl.uniform2f(c.loc.u_sample_offset, 0.5, 0.5);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
    gl.bindVertexArray(this.vao);
    gl.viewport(0, 0, fr.width, fr.height);
    gl.enable(gl.SCISSOR_TEST);
    gl.scissor(0, fr.row, fr.width, h);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.disable(gl.SCISSOR_TEST);
    fr.band = { y: fr.row, h, t0: performance.now() };
    fr.row += h;
    fr.fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    gl.flush();
    this.schedule(1);
  }
}

// --- on the page ------------------------------------------------------------------------
export class Preview {
  // The worker starts (and makes its context) at once; init() gives it the vertex shader.
  constructor() {
    this.canvas = null;
    this.ctx2d = null;
    this.worker = new Worker('preview-worker.js');
    this.pending = new Map();
    this.nextId = 1;
    this.programs = new Map();  // fragment text -> Promise of the compile's answer
    this.frameId = 0;
    this.onframe = null;
    this.onprogress = null;
    this.onerror = null;
    this.renderer = '';
    this.ready = new Promise((resolve, reject) => {
      this.worker.onmessage = (e) => {
        const m = e.data;
        if (m.type === 'ready') {
          this.renderer = m.renderer;
          resolve();
        } else if (m.type === 'error') {
          if (this.onerror) this.onerror(m.message);
          reject(new Error(m.message));
        } else if (m.type === 'compiled') {
          this.pending.get(m.id)(m);
          this.pending.delete(m.id);
        } else if (m.type === 'band') this.band(m);
      };
      this.worker.onerror = (e) => reject(new Error(e.message || 'the preview worker failed'));
    });
  }

  init(vertexSource) {
    this.worker.postMessage({ type: 'init', vertex: vertexSource });
  }

  // The canvas the picture goes to (a page's own); the frame under way is dropped.
  attach(canvas) {
    this.canvas = canvas;
    this.ctx2d = canvas.getContext('2d');
    this.frame = null;
  }

  setPanorama(p) {
    this.worker.postMessage({ type: 'panorama', panorama: p });
  }

  // Resolves to { id, log, blockSize, ms }: log is the compiler's messages, null when it compiled.
  compile(fragment) {
    if (this.programs.has(fragment)) return this.programs.get(fragment);
    const id = this.nextId++;
    const p = new Promise((resolve) => this.pending.set(id, resolve));
    this.programs.set(fragment, p);
    if (this.programs.size > 24) {
      const [text, old] = this.programs.entries().next().value;
      this.programs.delete(text);
      old.then((c) => this.worker.postMessage({ type: 'forget', id: c.id }));
    }
    this.worker.postMessage({ type: 'compile', id, text: fragment });
    return p;
  }

  start(compiled, block, width, height, aa) {
    if (compiled.blockSize !== block.byteLength)
      throw new Error(`the program's SceneBlock is ${compiled.blockSize} bytes, the scene ${block.byteLength}: does the file include lib/scene.glsl unchanged?`);
    if (this.canvas.width !== width || this.canvas.height !== height) {
      this.canvas.width = width;
      this.canvas.height = height;
    }
    const frame = ++this.frameId;
    this.frame = { frame, width, height, aa, pixels: new Float32Array(width * height * 4), started: performance.now() };
    const copy = block.slice().buffer;
    this.worker.postMessage({ type: 'start', frame, program: compiled.id, block: copy, width, height, aa }, [copy]);
  }

  band(m) {
    const fr = this.frame;
    if (!fr || m.frame !== fr.frame || !this.ctx2d) return;
    if (!hooks.firstBand) hooks.firstBand = performance.now();
    fr.pixels.set(m.pixels, m.y * fr.width * 4);
    const img = this.ctx2d.createImageData(fr.width, m.h);
    for (let i = 0, n = fr.width * m.h * 4; i < n; i += 4) {
      img.data[i] = to8bit(m.pixels[i]);
      img.data[i + 1] = to8bit(m.pixels[i + 1]);
      img.data[i + 2] = to8bit(m.pixels[i + 2]);
      img.data[i + 3] = 255;
    }
    this.ctx2d.putImageData(img, 0, m.y);
    if (this.onprogress) this.onprogress((m.y + m.h) / fr.height, fr);
    if (m.done) {
      fr.ms = performance.now() - fr.started;
      fr.longest = m.longest;
      fr.gpuMs = m.gpuMs;
      if (this.onframe) this.onframe(fr);
    }
  }
}
