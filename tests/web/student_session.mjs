// A student's session in a real browser (headless Chromium, WebGL2 on
// SwiftShader): open exercise 3, see the stub's picture, type an error and
// see it marked at its line, fix it, check and get FAIL with the hint, write
// shadow_factor() and check again: PASS. Then, in a browser with no WebGL2:
// the page says so, hides the picture, and Check still answers. Also: the
// page's first frame time, its stalls over the whole session, and the
// check's round trip (docs/benchmark.md).
//   node student_session.mjs --whitted W --modules NODE_MODULES --source SRC --out DIR
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { launch } from './browser.mjs';
import { check, startServer, testArgs } from './server.mjs';

const args = testArgs();
mkdirSync(args.out, { recursive: true });
const server = await startServer(args.whitted, ['--jobs', '1']);
let browser = null;
let status = 0;
try {
  browser = await launch(args.modules);
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  // A screenshot holds the page's frames while it is taken: its span (page
  // time) is left out of the session's gaps.
  const shots = [];
  const screenshot = async (options) => {
    const a = await page.evaluate(() => performance.now());
    await page.screenshot(options);
    shots.push([a, await page.evaluate(() => performance.now())]);
  };
  // Stalls of the page while it loads, compiles and draws, from the
  // document's start: every gap between animation frames, and how late a
  // 10 ms timer on the page's own thread comes.
  await page.evaluateOnNewDocument(() => {
    window.__gaps = { worst: 0, last: performance.now(), js: 0, jsLast: performance.now(), over100: [], jsOver100: [] };
    setInterval(() => {
      const t = performance.now();
      if (t - window.__gaps.jsLast > 100) window.__gaps.jsOver100.push([Math.round(window.__gaps.jsLast), Math.round(t)]);
      window.__gaps.js = Math.max(window.__gaps.js, t - window.__gaps.jsLast);
      window.__gaps.jsLast = t;
    }, 10);
    const tick = () => {
      const t = performance.now();
      // Each gap over 100 ms with when it was, to set beside the page's marks.
      if (t - window.__gaps.last > 100) window.__gaps.over100.push([Math.round(window.__gaps.last), Math.round(t)]);
      window.__gaps.worst = Math.max(window.__gaps.worst, t - window.__gaps.last);
      window.__gaps.last = t;
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
    // The browser's own record of the page thread's tasks over 50 ms.
    window.__gaps.longTasks = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) window.__gaps.longTasks.push([Math.round(e.startTime), Math.round(e.duration)]);
    }).observe({ type: 'longtask', buffered: true });
  });
  const t0 = Date.now();
  await page.goto(`${server.url}/#/exercise/3`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.whitted && window.whitted.frames > 0, { timeout: 120000 });
  const first = await page.evaluate(() => ({
    firstFrameMs: window.whitted.firstFrameAt - window.whitted.loadedAt,
    sinceNavigation: window.whitted.firstFrameAt,
    compileMs: window.whitted.compileMs,
    frameMs: window.whitted.lastFrame.ms,
    longestBandMs: window.whitted.lastFrame.longestBandMs,
    worstFrameGapMs: window.__gaps.worst,
    worstTimerGapMs: window.__gaps.js, frameGapsOver100Ms: window.__gaps.over100,
    renderer: window.whitted.preview.renderer,
    marks: window.whitted.marks, firstBand: window.whitted.firstBand,
  }));
  console.log('first frame:', JSON.stringify(first), 'wall', Date.now() - t0, 'ms');
  // The stub's picture: lit, varied, drawn by the browser.
  const stats = await page.evaluate(() => {
    const f = window.whitted.lastFrame;
    let lit = 0, sum = 0;
    for (let i = 0; i < f.pixels.length; i += 4) {
      const v = f.pixels[i] + f.pixels[i + 1] + f.pixels[i + 2];
      if (v > 0.05) lit++;
      sum += v;
    }
    return { lit: lit / (f.width * f.height), mean: sum / (f.width * f.height), width: f.width, height: f.height };
  });
  check(stats.width === 200 && stats.height === 150, `the stub's picture is the view's 200x150 (${stats.width}x${stats.height})`);
  check(stats.lit > 0.5, `the stub's picture is lit (${(stats.lit * 100).toFixed(1)}% of the pixels)`);
  await screenshot({ path: join(args.out, 'session-1-stub.png') });

  // The viewer's controls: the depth slider, the aa grid, the orbit.
  const frameAfter = async (action) => {
    const n = await page.evaluate(() => window.whitted.frames);
    await action();
    await page.waitForFunction((n) => window.whitted.frames > n, { timeout: 120000 }, n);
    return page.evaluate(() => {
      const f = window.whitted.lastFrame;
      let sum = 0;
      for (let i = 0; i < f.pixels.length; i += 4) sum += f.pixels[i] + f.pixels[i + 1] + f.pixels[i + 2];
      return { depth: f.depth, aa: f.aa, sum, camera: JSON.stringify(window.whitted.state.camera) };
    });
  };
  const base = await frameAfter(() => page.evaluate(() => window.whitted.refresh()));
  const deeper = await frameAfter(() => page.evaluate(() => {
    const d = document.querySelector('#depth');
    d.value = 2;
    d.dispatchEvent(new Event('input'));
  }));
  check(deeper.depth === 2, `the depth slider redraws at depth 2 (${deeper.depth})`);
  const smooth = await frameAfter(() => page.select('#aa', '2'));
  check(smooth.aa === 2 && smooth.sum !== deeper.sum, `aa 2x2 redraws a different picture (${smooth.sum.toFixed(1)} against ${deeper.sum.toFixed(1)})`);
  const box = await (await page.$('#picture')).boundingBox();
  const turned = await frameAfter(async () => {
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2, { steps: 4 });
    await page.mouse.up();
  });
  check(turned.camera !== smooth.camera && turned.sum !== smooth.sum, 'dragging the picture orbits the camera and redraws');
  await page.click('#reset-camera');
  await page.select('#aa', '1');
  await frameAfter(() => page.evaluate(() => {
    const d = document.querySelector('#depth');
    d.value = 0;
    d.dispatchEvent(new Event('input'));
  }));
  const back = await page.evaluate(() => JSON.stringify(window.whitted.state.camera));
  check(back === base.camera, 'reset camera gives back the view\'s camera');

  // Type an error inside shadow_factor(): a name that does not exist.
  const lineOf = (text, needle) => text.split('\n').findIndex((l) => l.includes(needle)) + 1;
  await page.waitForFunction(() => window.whitted.editorReady, { timeout: 60000 });
  const stub = await page.evaluate(() => window.whitted.editor.text());
  const errorLine = lineOf(stub, 'vec3 s = vec3(1.0);') + 1;
  check(errorLine > 1, `the stub has shadow_factor's first line (${errorLine - 1})`);
  const lines = await page.$$('.cm-content .cm-line');
  await lines[errorLine - 2].click();
  await page.keyboard.press('End');
  await page.keyboard.press('Enter');
  await page.keyboard.type('s *= kt_of_nothing;');
  await page.waitForFunction((n) => (window.whitted.messages || []).some((m) => m.line === n), { timeout: 60000 }, errorLine);
  const marked = await page.evaluate((n) => {
    const msgs = window.whitted.messages.filter((m) => m.line === n);
    const cmLines = [...document.querySelectorAll('.cm-content .cm-line')];
    const withRange = cmLines.findIndex((l) => l.querySelector('.cm-lintRange-error'));
    return { message: msgs[0].message, domLine: withRange + 1, listed: document.querySelector(`#errors li[data-line="${n}"]`)?.textContent || '' };
  }, errorLine);
  check(/kt_of_nothing/.test(marked.message), `the compiler's message names the typo: "${marked.message}"`);
  check(marked.domLine === errorLine, `the editor marks line ${errorLine} (marked: line ${marked.domLine})`);
  check(marked.listed.startsWith(`line ${errorLine}:`), `the list under the editor says "${marked.listed}"`);
  await screenshot({ path: join(args.out, 'session-2-error.png') });

  // Fix it: delete the line typed.
  const frames = await page.evaluate(() => window.whitted.frames);
  await page.keyboard.down('Shift');
  await page.keyboard.press('Home');
  await page.keyboard.up('Shift');
  await page.keyboard.press('Backspace');
  await page.keyboard.press('Backspace');
  await page.keyboard.press('Backspace');
  await page.waitForFunction((f) => window.whitted.frames > f && window.whitted.messages.length === 0, { timeout: 120000 }, frames);
  check((await page.evaluate(() => window.whitted.editor.text())) === stub, 'the fix gives back the stub, and its picture');

  // Check: FAIL, with the hint that names the function.
  const checkOnce = async () => {
    await page.evaluate(() => (window.whitted.lastCheck = null));
    await page.click('#check');
    await page.waitForFunction(() => window.whitted.lastCheck, { timeout: 240000 });
    return page.evaluate(() => ({ verdict: window.whitted.lastCheck.verdict, roundTripMs: window.whitted.lastCheck.roundTripMs,
      checkSeconds: window.whitted.lastCheck.check_seconds, shown: document.querySelector('#verdict')?.textContent || '',
      hint: document.querySelector('#hint')?.textContent || '', images: document.querySelectorAll('.images img').length }));
  };
  const fail = await checkOnce();
  check(fail.verdict === 'fail' && fail.shown.startsWith('FAIL'), `the stub fails the check (${fail.shown})`);
  check(/shadow_factor/.test(fail.hint), `the hint names shadow_factor: "${fail.hint.slice(0, 120)}..."`);
  check(fail.images === 6, `yours, solution and diff for both views are shown (${fail.images} images)`);
  console.log('check round trip (stub):', (fail.roundTripMs / 1000).toFixed(2), 's, of which the check', fail.checkSeconds.toFixed(2), 's');
  await screenshot({ path: join(args.out, 'session-3-fail.png'), fullPage: true });

  // Write shadow_factor(): the function replaced in the editor.
  const good = readFileSync(new URL('./shadow_factor_right.glsl', import.meta.url), 'utf8');
  await page.evaluate((good) => {
    const t = window.whitted.editor.text();
    const a = t.indexOf('vec3 shadow_factor(Ray ray, float dist) {');
    const b = t.indexOf('\n}\n', a) + 3;
    window.whitted.editor.setText(t.slice(0, a) + good + t.slice(b));
  }, good);
  await page.waitForFunction(() => window.whitted.messages && window.whitted.messages.length === 0, { timeout: 60000 });
  const pass = await checkOnce();
  check(pass.verdict === 'pass' && pass.shown.startsWith('PASS'), `the written function passes (${pass.shown})`);
  console.log('check round trip (pass):', (pass.roundTripMs / 1000).toFixed(2), 's, of which the check', pass.checkSeconds.toFixed(2), 's');
  await screenshot({ path: join(args.out, 'session-4-pass.png'), fullPage: true });
  check(errors.length === 0, `no script error on the page (${errors.join('; ')})`);
  // The whole session, from the document's start to PASS: its orbit, depth and
  // aa changes, the editor's arrival, the typed error, its fix, two checks.
  const session = await page.evaluate((shots) => {
    const g = window.__gaps;
    const outside = (gaps) => gaps.filter(([a, b]) => !shots.some(([s, e]) => a < e && b > s));
    return { sessionMs: Math.round(performance.now()), frameGapsOver100Ms: outside(g.over100), timerGapsOver100Ms: outside(g.jsOver100),
      longTasks: g.longTasks,
      screenshots: shots.map(([a, b]) => [Math.round(a), Math.round(b)]) };
  }, shots);
  console.log('whole session:', JSON.stringify(session));
  await browser.close();
  browser = null;

  // A browser with no WebGL2 (no GPU and no software fallback: Chrome since
  // 139 without --enable-unsafe-swiftshader): the page says why there is no
  // picture, and Check still gives the server's verdict.
  browser = await launch(args.modules, ['--disable-gpu', '--disable-software-rasterizer']);
  const bare = await browser.newPage();
  bare.on('pageerror', (e) => errors.push(e.message));
  await bare.goto(`${server.url}/#/exercise/3`, { waitUntil: 'load' });
  await bare.waitForFunction(() => /no preview/.test(document.body.innerText), { timeout: 60000 });
  const said = await bare.evaluate(() => document.body.innerText.split('\n').find((l) => /no preview/.test(l)));
  check(/no WebGL2.*Check still works/.test(said), `without WebGL2 the page says so: "${said}"`);
  const shown = await bare.evaluate(() => [...document.querySelectorAll('canvas, #depth, #reset-camera')].filter((e) => e.offsetParent !== null).length);
  check(shown === 0, `and shows no empty picture or its controls (${shown} shown)`);
  await bare.waitForFunction(() => window.whitted.editorReady, { timeout: 60000 });
  await bare.click('#check');
  await bare.waitForFunction(() => window.whitted.lastCheck, { timeout: 240000 });
  const bareVerdict = await bare.evaluate(() => document.querySelector('#verdict')?.textContent || '');
  check(bareVerdict.startsWith('FAIL'), `and Check gives the server's verdict on the stub (${bareVerdict})`);
  check(errors.length === 0, `no script error on that page either (${errors.join('; ')})`);
  writeFileSync(join(args.out, 'session.json'), JSON.stringify({ first, session, failRoundTripMs: fail.roundTripMs, passRoundTripMs: pass.roundTripMs }, null, 1));
} catch (e) {
  console.error(e.message);
  console.error('server log (last lines):\n' + server.log().split('\n').slice(-15).join('\n'));
  status = 1;
} finally {
  if (browser) await browser.close();
  await server.stop();
}
process.exit(status);
