// The live picture: the tracer's generic program, compiled as GLSL ES 3.00
// by WebGL2, drawn tile by tile into an RGBA32F target (the host's rounding
// needs the float values: an RGBA8 target rounds ties the other way), each
// tile read back and shown at once. Tiles are sized to take about 30 ms, so
// the page stays responsive (SwiftShader takes over a second for a deep
// frame, and a long draw would trip the browser's GPU watchdog).

const TARGET_MS = 30;
const MAX_TILE = 256;

// The host's to_8bit (app/core/image_io.cpp): lround(255 * min(c, 1)), 0 for c <= 0 or NaN.
export function to8bit(c) {
  if (!(c > 0)) return 0;
  return Math.round(255 * Math.min(c, 1));
}

export class Preview {
  constructor(canvas, vertexSource) {
    this.canvas = canvas;
    this.ctx2d = canvas.getContext('2d');
    this.glCanvas = document.createElement('canvas');
    this.glCanvas.width = this.glCanvas.height = 1;
    const gl = this.glCanvas.getContext('webgl2', { antialias: false, depth: false, preserveDrawingBuffer: false });
    if (!gl) throw new Error('this browser has no WebGL2: the preview needs it (Check still works)');
    this.gl = gl;
    if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('this browser cannot draw into float targets (EXT_color_buffer_float)');
    this.parallel = gl.getExtension('KHR_parallel_shader_compile');
    this.vertexSource = vertexSource;
    this.programs = new Map();
    this.vao = gl.createVertexArray();
    this.ubo = gl.createBuffer();
    this.target = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, this.target);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, MAX_TILE, MAX_TILE);
    this.fbo = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, this.target, 0);
    this.panorama = gl.createTexture();
    this.setPanorama(null);
    this.tile = 32;
    this.frame = null;
    this.onframe = null;
    this.onprogress = null;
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

  // Compiles (or finds) the program for `fragment`; resolves to
  // { program } or { log } (the compiler's messages), without freezing the
  // page where the browser compiles in parallel.
  async compile(fragment) {
    if (this.programs.has(fragment)) return this.programs.get(fragment);
    const gl = this.gl;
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
    if (this.parallel) {
      while (!gl.getProgramParameter(program, this.parallel.COMPLETION_STATUS_KHR)) await new Promise((r) => setTimeout(r, 15));
    }
    let result;
    if (!gl.getShaderParameter(fs, gl.COMPILE_STATUS)) result = { log: gl.getShaderInfoLog(fs) || 'the shader does not compile' };
    else if (!gl.getShaderParameter(vs, gl.COMPILE_STATUS)) result = { log: 'vertex shader: ' + gl.getShaderInfoLog(vs) };
    else if (!gl.getProgramParameter(program, gl.LINK_STATUS)) result = { log: gl.getProgramInfoLog(program) || 'the program does not link' };
    else {
      const block = gl.getUniformBlockIndex(program, 'SceneBlock');
      result = {
        program,
        blockSize: block === gl.INVALID_INDEX ? -1 : gl.getActiveUniformBlockParameter(program, block, gl.UNIFORM_BLOCK_DATA_SIZE),
        block,
        loc: Object.fromEntries(['u_image_size', 'u_tile_origin', 'u_aa', 'u_sample_offset', 'u_panorama'].map((n) => [n, gl.getUniformLocation(program, n)])),
      };
    }
    gl.deleteShader(vs);
    gl.deleteShader(fs);
    if (result.log) gl.deleteProgram(program);
    if (this.programs.size > 24) {
      const [k, v] = this.programs.entries().next().value;
      if (v.program) gl.deleteProgram(v.program);
      this.programs.delete(k);
    }
    this.programs.set(fragment, result);
    return result;
  }

  // Starts a frame: `compiled` from compile(), the block's bytes, the size and aa.
  start(compiled, block, width, height, aa) {
    const gl = this.gl;
    if (compiled.blockSize !== block.byteLength)
      throw new Error(`the program's SceneBlock is ${compiled.blockSize} bytes, the scene ${block.byteLength}: does the file include lib/scene.glsl unchanged?`);
    gl.bindBuffer(gl.UNIFORM_BUFFER, this.ubo);
    gl.bufferData(gl.UNIFORM_BUFFER, block, gl.DYNAMIC_DRAW);
    if (this.canvas.width !== width || this.canvas.height !== height) {
      this.canvas.width = width;
      this.canvas.height = height;
    }
    const tiles = [];
    const t = Math.min(MAX_TILE, Math.max(8, this.tile));
    for (let y = 0; y < height; y += t) for (let x = 0; x < width; x += t) tiles.push([x, y, Math.min(t, width - x), Math.min(t, height - y)]);
    const id = (this.frameId = (this.frameId || 0) + 1);
    this.frame = { id, compiled, width, height, aa, tiles, next: 0, started: performance.now(), pixels: new Float32Array(width * height * 4), longest: 0 };
    if (!this.scheduled) {
      this.scheduled = true;
      requestAnimationFrame(() => this.step());
    }
  }

  step() {
    this.scheduled = false;
    const fr = this.frame;
    if (!fr || fr.next >= fr.tiles.length) return;
    const gl = this.gl;
    const began = performance.now();
    const c = fr.compiled;
    gl.useProgram(c.program);
    gl.uniformBlockBinding(c.program, c.block, 0);
    gl.bindBufferBase(gl.UNIFORM_BUFFER, 0, this.ubo);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, this.panorama);
    if (c.loc.u_panorama) gl.uniform1i(c.loc.u_panorama, 0);
    gl.uniform2i(c.loc.u_image_size, fr.width, fr.height);
    gl.uniform1i(c.loc.u_aa, fr.aa);
    gl.uniform2f(c.loc.u_sample_offset, 0.5, 0.5);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
    gl.bindVertexArray(this.vao);
    // Tiles until this animation frame has used its share.
    while (fr.next < fr.tiles.length) {
      const [x, y, w, h] = fr.tiles[fr.next++];
      const t0 = performance.now();
      gl.viewport(0, 0, w, h);
      gl.uniform2i(c.loc.u_tile_origin, x, y);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      const buf = new Float32Array(w * h * 4);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.FLOAT, buf);  // waits for the tile: the time is the tile's
      const ms = performance.now() - t0;
      fr.longest = Math.max(fr.longest, ms);
      // Row r of the read-back is image row y + r (lib/main.glsl: row 0 is the top).
      const img = this.ctx2d.createImageData(w, h);
      for (let r = 0; r < h; ++r)
        for (let i = 0; i < w; ++i) {
          const s = (r * w + i) * 4, d = ((y + r) * fr.width + x + i) * 4;
          for (let k = 0; k < 4; ++k) fr.pixels[d + k] = buf[s + k];
          img.data[(r * w + i) * 4] = to8bit(buf[s]);
          img.data[(r * w + i) * 4 + 1] = to8bit(buf[s + 1]);
          img.data[(r * w + i) * 4 + 2] = to8bit(buf[s + 2]);
          img.data[(r * w + i) * 4 + 3] = 255;
        }
      this.ctx2d.putImageData(img, x, y);
      // The next tiles sized for the target time.
      const area = w * h;
      if (ms > 0.5) this.tile = Math.round(Math.min(MAX_TILE, Math.max(8, Math.sqrt((area * TARGET_MS) / ms))));
      if (performance.now() - began > TARGET_MS) break;
    }
    if (this.onprogress) this.onprogress(fr.next / fr.tiles.length, fr);
    if (fr.next >= fr.tiles.length) {
      fr.ms = performance.now() - fr.started;
      if (this.onframe) this.onframe(fr);
    } else {
      this.scheduled = true;
      requestAnimationFrame(() => this.step());
    }
  }

  stop() {
    this.frame = null;
  }
}
