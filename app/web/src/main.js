// The page of `whitted serve`: the list of exercises, an exercise's editor
// with its live picture and Check, the gallery of the shipped scenes, and
// the teacher's gradebook. Everything comes from the server that served
// the page; nothing is fetched from anywhere else.
import { assemble, mapLog } from './assemble.js';
import { blockFor, orbit, zoom } from './camera.js';
import { Preview } from './preview.js';

const $ = (sel, root = document) => root.querySelector(sel);
const el = (tag, attrs = {}, ...children) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else if (v !== null && v !== undefined) e.setAttribute(k, v);
  }
  for (const c of children.flat()) if (c !== null && c !== undefined) e.append(c.nodeType ? c : document.createTextNode(String(c)));
  return e;
};

// The test's and the curious user's window onto the page.
const hooks = (window.whitted = Object.assign(window.whitted || {}, { frames: 0, loadedAt: performance.now() }));

let info = null;
const token = () => sessionStorage.getItem('whitted.token') || '';
const headers = (json) => {
  const h = {};
  if (token()) h.Authorization = 'Bearer ' + token();
  if (json) h['Content-Type'] = 'application/json';
  return h;
};
async function api(path, opts = {}) {
  const res = await fetch(path, { headers: headers(opts.body !== undefined), method: opts.body !== undefined ? 'POST' : 'GET', body: opts.body, cache: 'no-store' });
  const type = res.headers.get('Content-Type') || '';
  const data = type.startsWith('application/json') ? await res.json() : await res.arrayBuffer();
  return { status: res.status, data, retryAfter: res.headers.get('Retry-After') };
}

function decode64(s) {
  const bin = atob(s);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) out[i] = bin.charCodeAt(i);
  return out;
}

// --- sign in (class mode) -----------------------------------------------------
async function renderSignIn(bar) {
  bar.replaceChildren();
  if (info.mode !== 'class') {
    bar.append(el('span', { class: 'muted' }, 'open server: anyone who reaches it may check'));
    return null;
  }
  let me = null;
  if (token()) {
    const r = await api('/api/me');
    if (r.status === 200) me = r.data;
    else sessionStorage.removeItem('whitted.token');
  }
  if (me) {
    bar.append(el('span', { id: 'who' }, me.role === 'teacher' ? 'signed in as the teacher' : `signed in as ${me.id}`),
      ...(me.role === 'teacher' ? [el('a', { href: '#/teacher' }, 'gradebook')] : []),
      el('button', { onclick: () => { sessionStorage.removeItem('whitted.token'); route(); } }, 'sign out'));
    return me;
  }
  const input = el('input', { id: 'token', type: 'password', placeholder: 'your token', autocomplete: 'off', size: 34 });
  const msg = el('span', { class: 'error' });
  const go = async () => {
    sessionStorage.setItem('whitted.token', input.value.trim());
    const r = await api('/api/me');
    if (r.status !== 200) {
      sessionStorage.removeItem('whitted.token');
      msg.textContent = r.data.error || 'unknown token';
      return;
    }
    route();
  };
  input.addEventListener('keydown', (e) => e.key === 'Enter' && go());
  bar.append(input, el('button', { id: 'signin', onclick: go }, 'sign in'), msg);
  return null;
}

// --- pages ----------------------------------------------------------------------
function home(main) {
  main.append(el('h2', {}, 'Exercises'),
    el("ul", { class: "exercises" }, info.exercises.map((e) => el("li", {}, el("a", { href: `#/exercise/${e.number}` }, `${e.number}. ${e.title}`)))),
    el('h2', {}, 'The tracer on the course\'s scenes'),
    el('ul', {}, info.scenes.map((s) => el('li', {}, el('a', { href: `#/scene/${s.name}` }, s.title)))),
    el('p', { class: 'muted' }, 'The picture is drawn by your browser (WebGL2) with the same shader library as whitted; Check runs the checker on the server, whose verdict counts.'));
}

async function teacher(main) {
  const r = await api('/api/gradebook');
  if (r.status !== 200) {
    main.append(el('p', { class: 'error' }, r.data.error || 'the gradebook is the teacher\'s'));
    return;
  }
  const book = r.data;
  hooks.gradebook = book;
  const rows = book.submissions || [];
  // One row a student of the roster, one column an exercise: the latest verdict.
  const cell = new Map(rows.map((g) => [`${g.student}/${g.exercise}`, g]));
  const s = (book.summary && book.summary.counts) || {};
  main.append(el('h2', {}, 'Gradebook'),
    el('p', { id: 'book-summary' }, `${(book.roster || []).length} students in the roster; ${rows.length} submissions: ${s.passed ?? 0} pass, ${s.failed ?? 0} fail, ${s.errors ?? 0} not checked or errors; ${book.waiting} checks waiting, ${book.checks_done} checked since the server started. The same gradebook as whitted grade writes, in DIR-grade/: `,
      el('a', { href: '#', onclick: async (e) => {
        e.preventDefault();
        const c = await api('/api/gradebook.csv');
        const url = URL.createObjectURL(new Blob([c.data], { type: 'text/csv' }));
        const a = el('a', { href: url, download: 'gradebook.csv' });
        document.body.append(a);
        a.click();
        a.remove();
      } }, 'gradebook.csv')),
    el('table', { id: 'gradebook' },
      el('tr', {}, el('th', {}, 'student'), info.exercises.map((e) => el('th', { title: e.title }, `${e.number}. ${e.name}`))),
      (book.roster || []).map((id) => el('tr', {}, el('td', {}, id), info.exercises.map((e) => {
        const g = cell.get(`${id}/${e.number}`);
        if (!g) return el('td', { class: 'none' }, '');
        return el('td', { class: g.result, title: g.first_hint || '' }, g.result === 'error' ? (g.failing || 'error') : `${g.result.toUpperCase()} ${g.passed}/${g.total}`);
      })))));
  setTimeout(() => location.hash === '#/teacher' && route(), 5000);
}

// An exercise (or a scene of the gallery): editor, picture, Check.
async function exercise(main, kind, key, me) {
  const r = await api(kind === 'scene' ? `/api/scenes/${key}` : `/api/exercises/${key}`);
  if (r.status !== 200) {
    main.append(el('p', { class: 'error' }, r.data.error));
    return;
  }
  const ex = r.data;
  hooks.exercise = ex;
  hooks.marks.exercise = performance.now();
  const saved = localStorage.getItem(`whitted.source.${ex.id}`);
  const mine = me && me.submissions && me.submissions[String(ex.number)];
  let source = saved !== null ? saved : mine ? mine.source : ex.stub;
  const state = { view: 0, depth: ex.views[0].depth, aa: ex.views[0].aa, camera: null };
  const params = new URLSearchParams(location.hash.split('?')[1] || '');
  if (params.has('view')) state.view = Math.min(ex.views.length - 1, Number(params.get('view')) || 0);
  const views = ex.views;
  const resetView = () => {
    const v = views[state.view];
    state.depth = params.has('depth') ? Number(params.get('depth')) : v.depth;
    state.aa = params.has('aa') ? Number(params.get('aa')) : v.aa;
    state.camera = structuredClone(v.camera);
    state.bytes = decode64(v.block);
    // ?width=W&height=H: another size (the camera's basis follows its aspect).
    state.width = params.has('width') ? Math.max(1, Math.min(4096, Number(params.get('width')) || v.width)) : v.width;
    state.height = params.has('height') ? Math.max(1, Math.min(4096, Number(params.get('height')) || v.height)) : v.height;
  };
  resetView();

  const canvas = el('canvas', { id: 'picture', width: views[0].width, height: views[0].height });
  const status = el('div', { id: 'status', class: 'muted' }, 'compiling...');
  const errors = el('ul', { id: 'errors' });
  const depthOut = el('span', { id: 'depth-value' });
  const depth = el('input', { id: 'depth', type: 'range', min: 0, max: 10, value: state.depth });
  const aa = el('select', { id: 'aa' }, [1, 2, 3, 4].map((n) => el('option', { value: n }, `${n}x${n}`)));
  const viewTabs = el('div', { class: 'tabs' }, views.map((v, i) => el('button', { class: i === state.view ? 'on' : '', 'data-view': i, title: v.why, onclick: () => {
    state.view = i;
    [...viewTabs.children].forEach((b, k) => (b.className = k === i ? 'on' : ''));
    resetView();
    depth.value = state.depth;
    aa.value = state.aa;
    loadPanorama().then(refresh);
  } }, v.name)));
  const why = el('div', { class: 'muted', id: 'why' });
  const editorBox = el('div', { id: 'editor' });
  const checkButton = el('button', { id: 'check', class: 'primary' }, 'Check');
  const checkStatus = el('div', { id: 'check-status' });
  const report = el('div', { id: 'report' });
  const resetButton = el('button', { title: 'back to the stub as shipped' }, 'start over');
  // The picture and what drives it, hidden whole when the browser has no preview.
  const pictureControls = el('div', {}, el('div', { class: 'frame' }, canvas),
    el('div', { class: 'row' }, el('label', {}, 'depth ', depth, depthOut), el('label', {}, ' aa ', aa),
      el('button', { id: 'reset-camera', onclick: () => { state.camera = structuredClone(views[state.view].camera); refresh(); } }, 'reset camera')),
    el('div', { class: 'muted' }, 'drag the picture to orbit, wheel to zoom'));
  main.append(
    el('h2', {}, kind === 'scene' ? ex.title : `Exercise ${ex.number}: ${ex.title}`),
    el('div', { class: 'work' },
      el('div', { class: 'left' }, editorBox, errors, kind === 'scene' ? null : el('div', { class: 'row' }, checkButton, resetButton, checkStatus)),
      el('div', { class: 'right' }, viewTabs, why, pictureControls, status)),
    report);
  aa.value = state.aa;

  // One preview (its worker and WebGL context) for the whole visit, started
  // with the page: it gets ready while the exercise loads.
  let preview = null;
  try {
    preview = sharedPreview();
    hooks.preview = preview;
    await preview.ready;
    preview.attach(canvas);
    hooks.marks.ready = performance.now();
  } catch (e) {
    status.textContent = 'no preview: ' + e.message;
    pictureControls.hidden = true;
    preview = null;
  }
  const editor = makeEditor(editorBox, source, (t) => {
    source = t;
    localStorage.setItem(`whitted.source.${ex.id}`, t);
    clearTimeout(editTimer);
    editTimer = setTimeout(refresh, 350);
  });
  let editTimer = null;
  hooks.editor = editor;
  editor.ready.then(() => (hooks.editorReady = true), (e) => (errors.textContent = e.message));
  resetButton.addEventListener('click', () => {
    if (confirm('Replace your code with the exercise as shipped?')) editor.setText(ex.stub);
  });

  const panoramaCache = new Map();
  async function loadPanorama() {
    if (!preview) return;
    const v = views[state.view];
    if (!v.panorama) return preview.setPanorama(null);
    const url = kind === 'scene' ? `/api/scenes/${key}/panorama/0` : `/api/exercises/${key}/panorama/${state.view}`;
    if (!panoramaCache.has(url)) panoramaCache.set(url, new Float32Array((await api(url)).data));
    preview.setPanorama({ width: v.panorama.width, height: v.panorama.height, texels: panoramaCache.get(url) });
  }

  function showMessages(messages) {
    errors.replaceChildren(...messages.map((m) => el('li', { class: m.severity, 'data-line': m.line || '' },
      m.line ? `line ${m.line}: ` : m.file ? `${m.file}: ` : '', m.message)));
    editor.mark(messages);
    hooks.messages = messages;
  }

  let generation = 0;
  async function refresh() {
    if (!preview) return;
    const g = ++generation;
    const v = views[state.view];
    depthOut.textContent = ` ${state.depth}`;
    why.textContent = v.why;
    // The depth and the aa grid are the page's: depth 0 has a program of its
    // own, without secondary rays; the host's with_samples() drops the aa
    // loops from a one-sample program (SINGLE_SAMPLE).
    const defines = (state.depth === 0 ? v.defines_at_depth_0 : v.defines_below_depth_0)
      .replace(/^#define MAX_DEPTH \d+$/m, `#define MAX_DEPTH ${state.depth}`)
      .replace(/^#define SINGLE_SAMPLE \d$/m, `#define SINGLE_SAMPLE ${state.aa === 1 ? 1 : 0}`);
    const program = assemble({ header: ex.header, defines, student: source, library: ex.library, studentName: ex.file });
    if (program.errors.length) {
      showMessages(program.errors.map((e) => ({ ...e, severity: 'error' })));
      status.textContent = 'fix the #include first';
      return;
    }
    status.textContent = 'compiling...';
    const t0 = performance.now();
    const compiled = await preview.compile(program.text);
    if (!hooks.marks.compiled) hooks.marks.compiled = performance.now();
    if (g !== generation) return;
    if (compiled.log) {
      const messages = mapLog(compiled.log, program.where);
      showMessages(messages);
      status.textContent = `does not compile: ${messages.length} message${messages.length === 1 ? '' : 's'}`;
      hooks.compileFailed = (hooks.compileFailed || 0) + 1;
      return;
    }
    showMessages([]);
    const compileMs = performance.now() - t0;
    hooks.compileMs = compiled.ms;
    const sized = { ...v, width: state.width, height: state.height };
    const bytes = blockFor(sized, state.bytes, state.camera);
    const original = JSON.stringify(state.camera) === JSON.stringify(v.camera) && state.width * v.height === state.height * v.width;
    try {
      // The server's bytes as they are for the view's own camera and aspect.
      preview.start(compiled, original ? state.bytes : bytes, state.width, state.height, state.aa);
    } catch (e) {
      status.textContent = e.message;
      return;
    }
    status.textContent = `drawing... (compiled in ${compileMs.toFixed(0)} ms)`;
    preview.onprogress = (share) => {
      if (share < 1) status.textContent = `drawing ${(share * 100).toFixed(0)}%`;
    };
    preview.onframe = (fr) => {
      hooks.frames++;
      hooks.lastFrame = { ms: fr.ms, longestBandMs: fr.longest, gpuMs: fr.gpuMs, width: fr.width, height: fr.height, pixels: fr.pixels, depth: state.depth, aa: state.aa };
      if (hooks.firstFrameAt === undefined) hooks.firstFrameAt = performance.now();
      wantEditor();
      status.textContent = `${fr.width}x${fr.height}, depth ${state.depth}, aa ${state.aa}: ${fr.ms.toFixed(0)} ms on ${preview.renderer} (your browser's picture; Check's verdict comes from the server)`;
    };
  }
  hooks.refresh = refresh;
  hooks.blockFor = () => blockFor(views[state.view], state.bytes, views[state.view].camera);
  hooks.state = state;
  hooks.serverBlock = () => state.bytes;

  depth.addEventListener('input', () => {
    state.depth = Number(depth.value);
    refresh();
  });
  aa.addEventListener('change', () => {
    state.aa = Number(aa.value);
    refresh();
  });
  // The desktop viewer's orbit: drag turns about look_at, the wheel zooms.
  let drag = null;
  canvas.addEventListener('pointerdown', (e) => {
    drag = { x: e.clientX, y: e.clientY };
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    if (Math.abs(dx) + Math.abs(dy) < 3) return;
    drag = { x: e.clientX, y: e.clientY };
    state.camera = orbit(state.camera, -dx * 0.4, dy * 0.4);
    refresh();
  });
  canvas.addEventListener('pointerup', () => (drag = null));
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    state.camera = zoom(state.camera, e.deltaY > 0 ? 1.1 : 1 / 1.1);
    refresh();
  }, { passive: false });

  // Check: the server runs the checker; its verdict is the one that counts.
  checkButton.addEventListener('click', async () => {
    checkButton.disabled = true;
    report.replaceChildren();
    checkStatus.textContent = 'sending...';
    try {
      const r = await api('/api/check', { body: JSON.stringify({ exercise: ex.number, source }) });
      if (r.status !== 202) {
        checkStatus.textContent = r.data.error || `refused (${r.status})`;
        checkStatus.className = 'error';
        return;
      }
      checkStatus.className = '';
      let job = r.data;
      const sent = performance.now();
      while (job.state !== 'done') {
        checkStatus.textContent = job.state === 'queued' ? `waiting: place ${job.position} in the queue` : `checking on the server... ${(job.seconds || 0).toFixed(1)} s`;
        await new Promise((res) => setTimeout(res, 250));
        const p = await api(`/api/jobs/${job.job}`);
        if (p.status !== 200) throw new Error(p.data.error || 'the check was lost');
        job = p.data;
      }
      const roundTripMs = performance.now() - sent;
      checkStatus.textContent = `checked in ${(roundTripMs / 1000).toFixed(1)} s`;
      await showReport(job);
      hooks.lastCheck = { ...job, roundTripMs };
    } catch (e) {
      checkStatus.textContent = e.message;
      checkStatus.className = 'error';
    } finally {
      checkButton.disabled = false;
    }
  });

  async function image(url) {
    if (!url) return null;
    const r = await fetch(url, { headers: headers(false) });
    if (!r.ok) return null;
    return el('img', { src: URL.createObjectURL(await r.blob()) });
  }

  async function showReport(job) {
    const rep = job.report;
    const pass = job.verdict === 'pass';
    const verdict = el('div', { id: 'verdict', class: pass ? 'pass' : 'fail' }, pass ? 'PASS' : job.verdict === 'error' ? 'ERROR' : 'FAIL',
      el('span', { class: 'muted' }, ' (the server\'s verdict, on llvmpipe: this is the one that counts)'));
    const parts = [verdict];
    if (rep.first_hint && !pass) parts.push(el('p', { id: 'hint' }, el('b', {}, 'hint: '), rep.first_hint));
    if (rep.problem && !pass) {
      // A compile error the server found: at the student's line too.
      const lines = [];
      const re = new RegExp(`${ex.file.replace(/[.]/g, '\\.')}:(\\d+)(?::\\d+)?:\\s*(.*)`, 'g');
      for (const m of rep.problem.matchAll(re)) lines.push({ line: Number(m[1]), message: m[2], severity: 'error' });
      if (lines.length) showMessages(lines);
      parts.push(el('pre', { class: 'problem' }, rep.problem));
    }
    if (rep.probes && rep.probes.length)
      parts.push(el('h3', {}, 'Functions'), el('ul', { class: 'probes' }, rep.probes.map((p) => el('li', { class: p.pass ? 'pass' : 'fail' },
        `${p.pass ? 'PASS' : 'FAIL'}  ${p.function}: ` + (p.pass ? `all ${p.cases} cases right` : `${(p.failures || []).length} of ${p.cases} cases differ from the solution`),
        (p.failures || []).slice(0, 3).map((f) => el('div', { class: 'case' }, f.message))))));
    if (rep.views && rep.views.length) {
      parts.push(el('h3', {}, 'Views'));
      for (let k = 0; k < rep.views.length; ++k) {
        const v = rep.views[k];
        const imgs = (job.images || [])[k] || {};
        const [yours, solution, diff] = await Promise.all([image(imgs.yours), image(imgs.solution), image(imgs.diff)]);
        parts.push(el('div', { class: 'view ' + (v.pass ? 'pass' : 'fail'), 'data-view': v.name },
          el('div', {}, el('b', {}, `${v.pass ? 'PASS' : 'FAIL'}  ${v.name}`), ` mean error ${v.mean_levels.toFixed(2)} levels, ${(v.wrong_share * 100).toFixed(2)}% of the pixels wrong`),
          v.where ? el('div', { class: 'muted' }, 'wrong pixels: ' + v.where) : null,
          v.hint ? el('div', {}, el('b', {}, 'hint: '), v.hint) : null,
          el('div', { class: 'images' }, [['yours', yours], ['solution', solution], ['diff', diff]].map(([n, i]) => el('figure', {}, i, el('figcaption', {}, n))))));
      }
    }
    if (rep.undefined && rep.undefined.length) {
      // Undefined behaviour the server's driver forgives: it fails the check, so it is marked at its line too.
      if (!rep.problem) {
        const re = new RegExp(`${ex.file.replace(/[.]/g, '\\.')}:(\\d+):\\s*(.*)`);
        showMessages(rep.undefined.map((u) => u.match(re)).filter(Boolean).map((m) => ({ line: Number(m[1]), message: m[2], severity: 'error' })));
      }
      parts.push(el('h3', {}, 'Undefined behaviour'), el('ul', { class: 'undefined' }, rep.undefined.map((u) => el('li', { class: 'fail' }, 'FAIL  ' + u))));
    }
    if (rep.warnings && rep.warnings.length) parts.push(el('ul', { class: 'warnings' }, rep.warnings.map((w) => el('li', {}, w))));
    report.replaceChildren(...parts);
  }

  await loadPanorama();
  await refresh();
}

async function route() {
  const main = $('#main');
  main.replaceChildren();
  const me = await renderSignIn($('#signin-bar'));
  const hash = location.hash.split('?')[0];
  let m;
  if ((m = /^#\/exercise\/(\d+)$/.exec(hash))) await exercise(main, 'exercise', m[1], me);
  else if ((m = /^#\/scene\/([a-z]+)$/.exec(hash))) await exercise(main, 'scene', m[1], me);
  else if (hash === '#/teacher') await teacher(main);
  else home(main);
}

let preview = null;
// The editor's bundle (CodeMirror: most of the page's bytes), loaded beside
// the preview from the start: until it is there, the editor's box shows
// the text, and the first picture does not wait for it.
let editorBundle = null;
function loadEditor() {
  if (!editorBundle)
    editorBundle = new Promise((resolve, reject) => {
      const script = el('script', { src: 'editor.js' });
      script.onload = () => (globalThis.whittedEditor ? resolve(globalThis.whittedEditor) : reject(new Error('editor.js defined no editor')));
      script.onerror = () => reject(new Error('editor.js did not load'));
      document.head.append(script);
    });
  return editorBundle;
}

// Parsing it takes the CPU that the first picture's compile wants (two
// cores, SwiftShader in the GPU process): it is fetched once that picture is
// there, or after 2 s whatever happens.
let wantEditor = null;
const editorWanted = new Promise((resolve) => {
  wantEditor = resolve;
  setTimeout(resolve, 2000);
});

// An editor that is there at once: the text in the box until CodeMirror has
// loaded, then CodeMirror with the same text and every mark made meanwhile.
function makeEditor(parent, text, onChange) {
  let real = null, current = text, marks = [];
  const placeholder = el('pre', { class: 'editor-loading' }, text);
  parent.append(placeholder);
  const ready = editorWanted.then(loadEditor).then(async (bundle) => {
    // The bundle's evaluation and the editor's making are two tasks, not
    // one: together they held the page's thread for up to 98 ms.
    hooks.marks.editorScript = performance.now();
    await new Promise((r) => setTimeout(r, 0));
    real = bundle.makeEditor(parent, current, onChange);
    hooks.marks.editor = performance.now();
    placeholder.remove();
    real.mark(marks);
    return real;
  });
  return {
    ready,
    text: () => (real ? real.text() : current),
    setText(t) {
      if (real) return real.setText(t);
      current = t;
      placeholder.textContent = t;
      onChange(t);
    },
    mark(messages) {
      marks = messages;
      if (real) real.mark(messages);
    },
  };
}

function sharedPreview() {
  if (!preview) {
    preview = new Preview();
    preview.ready.catch(() => {});
  }
  return preview;
}

async function start() {
  hooks.marks = { script: performance.now() };
  try {
    sharedPreview();  // its worker makes the WebGL context while the page loads
  } catch (e) {
    hooks.previewError = e.message;
  }
  const r = await api('/api/info');
  info = r.data;
  hooks.marks.info = performance.now();
  if (preview) preview.init(info.vertex_shader);
  window.addEventListener('hashchange', route);
  await route();
}
start().catch((e) => {
  document.body.append(el('p', { class: 'error' }, 'the page could not start: ' + e.message));
});
