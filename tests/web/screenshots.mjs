// The screenshots of docs/teaching.md ("A class in the browser"), made by
// scripts/docs-images.sh --browser: a class of three on `whitted serve
// --class`, exercise 3 with a typo marked, a failed check with its hint and
// images, and the teacher's gradebook.
//   node screenshots.mjs --whitted W --modules NODE_MODULES --source SRC --out DIR
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launch } from './browser.mjs';
import { startServer, testArgs } from './server.mjs';

const args = testArgs();
mkdirSync(args.out, { recursive: true });
const work = mkdtempSync(join(tmpdir(), 'whitted-shots-'));
const dir = join(work, 'class');
writeFileSync(join(work, 'roster.csv'), 'id\nada\nalan\ngrace\n');
execFileSync(args.whitted, ['serve', '--class', dir, '--roster', join(work, 'roster.csv'), '--roster-only'], { stdio: 'ignore' });
const tokens = Object.fromEntries(readFileSync(dir + '-tokens.csv', 'utf8').split('\n').filter((l) => l && !l.startsWith('#')).map((l) => l.split(',')));
const server = await startServer(args.whitted, ['--class', dir, '--jobs', '2', '--quiet']);
const browser = await launch(args.modules);
const waitCheck = async (page) => {
  await page.evaluate(() => (window.whitted.lastCheck = null));
  await page.click('#check');
  await page.waitForFunction(() => window.whitted.lastCheck, { timeout: 240000 });
  await new Promise((r) => setTimeout(r, 500));
};
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 820 });
  await page.goto(`${server.url}/#/exercise/3`, { waitUntil: 'load' });
  await page.waitForSelector('#token');
  await page.type('#token', tokens.ada);
  await page.click('#signin');
  await page.waitForFunction(() => window.whitted && window.whitted.frames > 0 && window.whitted.editorReady, { timeout: 180000 });
  // A typo, marked at its line.
  const stub = await page.evaluate(() => window.whitted.editor.text());
  const line = stub.split('\n').findIndex((l) => l.includes('vec3 s = vec3(1.0);'));
  const lines = await page.$$('.cm-content .cm-line');
  await lines[line].click();
  await page.keyboard.press('End');
  await page.keyboard.press('Enter');
  await page.keyboard.type('s *= sphere.kt;');
  await page.waitForFunction(() => (window.whitted.messages || []).length > 0, { timeout: 60000 });
  await new Promise((r) => setTimeout(r, 300));
  await page.screenshot({ path: join(args.out, 'exercise.png') });
  // Fixed, checked: FAIL with the hint and the images.
  await page.evaluate((t) => window.whitted.editor.setText(t), stub);
  await page.waitForFunction(() => window.whitted.messages.length === 0, { timeout: 60000 });
  await waitCheck(page);
  const report = await page.$('#report');
  await report.screenshot({ path: join(args.out, 'check.png') });
  // Two more students, one right: the teacher's page.
  const good = readFileSync(new URL('./shadow_factor_right.glsl', import.meta.url), 'utf8');
  const a = stub.indexOf('vec3 shadow_factor(Ray ray, float dist) {');
  const right = stub.slice(0, a) + good + stub.slice(stub.indexOf('\n}\n', a) + 3);
  for (const [id, ex, src] of [['alan', 3, right], ['grace', 3, right], ['grace', 1, readFileSync(join(args.source, 'shaders/exercises/01-ray-casting.glsl'), 'utf8')]]) {
    const r = await fetch(`${server.url}/api/check`, { method: 'POST', body: JSON.stringify({ exercise: ex, source: src }),
      headers: { 'Content-Type': 'application/json', Origin: server.url, Authorization: `Bearer ${tokens[id]}` } });
    let job = await r.json();
    while (job.state !== 'done') {
      await new Promise((res) => setTimeout(res, 250));
      job = await (await fetch(`${server.url}/api/jobs/${job.job}`, { headers: { Authorization: `Bearer ${tokens[id]}` } })).json();
    }
  }
  await page.evaluate(() => sessionStorage.clear());
  await page.goto(`${server.url}/#/teacher`, { waitUntil: 'load' });
  await page.waitForSelector('#token');
  await page.type('#token', tokens['(teacher)']);
  await page.click('#signin');
  await page.waitForSelector('#gradebook');
  await page.setViewport({ width: 1280, height: 300 });
  await page.screenshot({ path: join(args.out, 'gradebook.png') });
} finally {
  await browser.close();
  await server.stop();
  rmSync(work, { recursive: true, force: true });
}
