import { launch } from './browser.mjs';
import { startServer, testArgs } from './server.mjs';
const args = testArgs();
const server = await startServer(args.whitted, ['--jobs', '1']);
const browser = await launch(args.modules);
const warm = process.env.WARM === '1';
if (warm) {
  const p0 = await browser.newPage();
  await p0.goto('about:blank');
  await p0.evaluate(() => { const c = document.createElement('canvas'); c.getContext('webgl2'); });
}
for (let round = 0; round < 2; round++) {
  const page = await browser.newPage();
  await page.evaluateOnNewDocument(() => {
    window.__g = [];
    let last = performance.now();
    const tick = () => { const t = performance.now(); if (t - last > 40) window.__g.push([Math.round(last), Math.round(t - last)]); last = t; requestAnimationFrame(tick); };
    requestAnimationFrame(tick);
  });
  await page.goto(`${server.url}/#/exercise/3`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.whitted && window.whitted.frames > 0, { timeout: 120000 });
  await new Promise((r) => setTimeout(r, 1500));
  const r = await page.evaluate(() => ({ gaps: window.__g, marks: window.whitted.marks, first: window.whitted.firstFrameAt, firstBand: window.whitted.firstBand, compileMs: window.whitted.compileMs, editor: window.whitted.editorReady }));
  console.log(JSON.stringify(r));
  await page.close();
}
await browser.close();
await server.stop();
