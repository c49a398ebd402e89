// The page's preview of the seed scene (WebGL2 on SwiftShader, in headless
// Chromium) against `whitted render` of the same view (llvmpipe) at 320x240,
// depths 0, 1, 2, 3 and 8: within the accuracy goal, at most 0.1% of the
// pixels outside the 3x3 window (docs/accuracy.md, "A third GLSL: the browser").
//   node preview_vs_render.mjs --whitted W --modules NODE_MODULES --source SRC --out DIR
import { execFileSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { launch } from './browser.mjs';
import { check, startServer, testArgs } from './server.mjs';

const args = testArgs();
mkdirSync(args.out, { recursive: true });
const W = 320, H = 240;
const server = await startServer(args.whitted, ['--jobs', '1']);
let browser = null;
let status = 0;
const results = [];
try {
  browser = await launch(args.modules);
  const page = await browser.newPage();
  await page.goto(`${server.url}/#/scene/seed?width=${W}&height=${H}&aa=1`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.whitted && window.whitted.frames > 0, { timeout: 180000 });
  // The page's own camera gives the server's bytes; the orbit's code the same
  // camera from doubles: they must agree to the bit.
  const same = await page.evaluate(() => {
    const a = window.whitted.serverBlock(), b = window.whitted.blockFor();
    let diff = 0;
    for (let i = 0; i < a.length; ++i) if (a[i] !== b[i]) diff++;
    return { diff, n: a.length };
  });
  check(same.n > 0, `the view has a block (${same.n} bytes)`);
  check(same.diff === 0, `the page's camera code writes the server's block to the byte (${same.diff} bytes differ)`);
  for (const depth of [0, 1, 2, 3, 8]) {
    const frame = await page.evaluate(async (d) => {
      const w = window.whitted;
      if (w.lastFrame.depth !== d) {
        const n = w.frames;
        const s = document.querySelector('#depth');
        s.value = d;
        s.dispatchEvent(new Event('input'));
        while (w.frames === n || w.lastFrame.depth !== d) await new Promise((r) => setTimeout(r, 25));
      }
      const f = w.lastFrame;
      const to8 = (c) => (c > 0 ? Math.round(255 * Math.min(c, 1)) : 0);
      const rgb = [];
      let cut = 0;
      for (let i = 0; i < f.pixels.length; i += 4) {
        rgb.push(to8(f.pixels[i]), to8(f.pixels[i + 1]), to8(f.pixels[i + 2]));
        if (f.pixels[i + 3] === 0) cut++;
      }
      return { rgb, width: f.width, height: f.height, ms: f.ms, cut };
    }, depth);
    check(frame.width === W && frame.height === H, `depth ${depth}: the page drew ${W}x${H}`);
    const ppm = join(args.out, `page-depth${depth}.ppm`);
    writeFileSync(ppm, Buffer.concat([Buffer.from(`P6\n${W} ${H}\n255\n`), Buffer.from(frame.rgb)]));
    const png = join(args.out, `render-depth${depth}.png`);
    execFileSync(args.whitted, ['render', join(args.source, 'scenes', 'seed.json'), '-o', png, '--width', String(W), '--height', String(H),
      '--depth', String(depth), '--aa', '1', '--quiet'], { stdio: ['ignore', 'ignore', 'inherit'] });
    let out;
    try {
      out = execFileSync(args.whitted, ['compare', ppm, png, '--json', '--diff', join(args.out, `diff-depth${depth}.png`)], { encoding: 'utf8' });
    } catch (e) {
      out = e.stdout;  // status 1: a threshold failed; the numbers are still there
    }
    const c = JSON.parse(out);
    const r = { depth, outside: c.outside_neighbourhood, over_2: c.over_2, over_1: c.over_1, max: c.max_abs_8bit, mean: c.mean_abs_8bit, page_ms: frame.ms, cut_short: frame.cut };
    results.push(r);
    console.log(JSON.stringify(r));
    check(frame.cut === 0, `depth ${depth}: no pixel cut short by the driver`);
    check(c.outside_neighbourhood <= 0.001, `depth ${depth}: ${(c.outside_neighbourhood * 100).toFixed(4)}% of the pixels outside the 3x3 window (at most 0.1%)`);
  }
  writeFileSync(join(args.out, 'preview-vs-render.json'), JSON.stringify(results, null, 1));
  // Every exercise's stub, as shipped, compiles as GLSL ES and draws its first view.
  const info = await (await fetch(`${server.url}/api/info`)).json();
  for (const e of info.exercises) {
    const p = await browser.newPage();
    await p.goto(`${server.url}/#/exercise/${e.number}`, { waitUntil: 'load' });
    await p.waitForFunction(() => window.whitted && (window.whitted.frames > 0 || window.whitted.compileFailed), { timeout: 180000 });
    const r = await p.evaluate(() => ({ frames: window.whitted.frames, messages: window.whitted.messages || [] }));
    check(r.frames > 0 && r.messages.length === 0, `exercise ${e.number}'s stub compiles in the browser and draws (${JSON.stringify(r.messages.slice(0, 2))})`);
    await p.close();
  }
} catch (e) {
  console.error(e.message);
  status = 1;
} finally {
  if (browser) await browser.close();
  await server.stop();
}
process.exit(status);
