// A class of 30 simulated students submitting exercise 3 at once to
// `whitted serve --class` (half of them right, half the stub): every
// submission stored under DIR/<id>/ as sent, every one checked with the
// right verdict, none lost; the gradebook the same as `whitted grade DIR`
// writes; after a restart the server still knows every verdict. Prints the
// round trips' median and p95 (docs/benchmark.md).
//   node class_of_30.mjs --whitted W --modules NODE_MODULES --source SRC --out DIR
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { check, startServer, testArgs } from './server.mjs';

const args = testArgs();
const N = Number(process.env.WHITTED_CLASS_SIZE || 30);
rmSync(args.out, { recursive: true, force: true });
mkdirSync(args.out, { recursive: true });
const dir = join(args.out, 'class');
const ids = Array.from({ length: N }, (_, i) => `student${String(i + 1).padStart(2, '0')}`);
writeFileSync(join(args.out, 'roster.csv'), 'id\n' + ids.join('\n') + '\n');
execFileSync(args.whitted, ['serve', '--class', dir, '--roster', join(args.out, 'roster.csv'), '--roster-only'], { stdio: 'inherit' });
const tokens = Object.fromEntries(readFileSync(dir + '-tokens.csv', 'utf8').split('\n').filter((l) => l && !l.startsWith('#')).map((l) => l.split(',')));
check(Object.keys(tokens).length === N + 1, `the tokens file holds ${N} students and the teacher`);

const stub = readFileSync(join(args.source, 'shaders', 'exercises', '03-shadows.glsl'), 'utf8');
const good = readFileSync(new URL('./shadow_factor_right.glsl', import.meta.url), 'utf8');
const a = stub.indexOf('vec3 shadow_factor(Ray ray, float dist) {');
const right = stub.slice(0, a) + good + stub.slice(stub.indexOf('\n}\n', a) + 3);
// Each student's file differs (a comment with their id), so a mix-up shows.
const source = (id, i) => (i % 2 === 0 ? right : stub) + `// ${id}\n`;

let server = await startServer(args.whitted, ['--class', dir, '--jobs', '2', '--queue', '64', '--quiet']);
let status = 0;
try {
  const post = (id, body) => fetch(`${server.url}/api/check`, { method: 'POST', body: JSON.stringify(body),
    headers: { 'Content-Type': 'application/json', Origin: server.url, Authorization: `Bearer ${tokens[id]}` } });
  const t0 = performance.now();
  const results = await Promise.all(ids.map(async (id, i) => {
    const sent = performance.now();
    const r = await post(id, { exercise: 3, source: source(id, i) });
    if (r.status !== 202) return { id, error: `${r.status} ${await r.text()}` };
    let job = await r.json();
    const firstPosition = job.position;
    while (job.state !== 'done') {
      await new Promise((res) => setTimeout(res, 200));
      const p = await fetch(`${server.url}/api/jobs/${job.job}`, { headers: { Authorization: `Bearer ${tokens[id]}` } });
      if (p.status !== 200) return { id, error: `poll ${p.status}` };
      job = await p.json();
    }
    return { id, verdict: job.verdict, ms: performance.now() - sent, firstPosition, checkSeconds: job.check_seconds };
  }));
  const wall = performance.now() - t0;
  const failed = results.filter((r) => r.error);
  check(failed.length === 0, `all ${N} submissions accepted and answered (${failed.map((f) => f.id + ': ' + f.error).join('; ')})`);
  const wrong = results.filter((r, i) => r.verdict !== (i % 2 === 0 ? 'pass' : 'fail'));
  check(wrong.length === 0, `each verdict is the student's own (${wrong.map((w) => w.id + ' ' + w.verdict).join(', ')})`);
  const positions = results.map((r) => r.firstPosition).sort((x, y) => x - y);
  check(positions[positions.length - 1] >= N - 3, `students were told their place in the queue (up to ${positions[positions.length - 1]})`);
  ids.forEach((id, i) => {
    const f = join(dir, id, '03-shadows.glsl');
    if (!existsSync(f) || readFileSync(f, 'utf8') !== source(id, i)) throw new Error(`FAILED: ${f} is not what ${id} sent`);
  });
  check(true, `every submission is stored as sent, under its student's folder`);
  const ms = results.map((r) => r.ms).sort((x, y) => x - y);
  const q = (p) => ms[Math.min(ms.length - 1, Math.ceil(p * ms.length) - 1)];
  const summary = { students: N, jobs: 2, wall_s: wall / 1000, median_s: q(0.5) / 1000, p95_s: q(0.95) / 1000, max_s: ms[ms.length - 1] / 1000,
    mean_check_s: results.reduce((s, r) => s + r.checkSeconds, 0) / N };
  console.log('round trips:', JSON.stringify(summary));
  writeFileSync(join(args.out, 'class-of-30.json'), JSON.stringify(summary, null, 1));

  // The gradebook the server keeps is the one whitted grade writes.
  const served = readFileSync(dir + '-grade/gradebook.csv', 'utf8');
  const rows = served.trim().split('\n').slice(1);
  check(rows.length === N, `the server's gradebook has ${N} rows (${rows.length})`);
  execFileSync(args.whitted, ['grade', dir, '--out', join(args.out, 'regrade'), '--jobs', '2', '--quiet'], { stdio: 'ignore' });
  const strip = (csv) => csv.trim().split('\n').map((l) => l.split(',').slice(0, 8).join(',')).join('\n');
  check(strip(readFileSync(join(args.out, 'regrade', 'gradebook.csv'), 'utf8')) === strip(served), 'whitted grade DIR gives the same rows (student, exercise, verdict, score, failing, hint)');

  // A restart: every verdict still there, no check made again.
  await server.stop();
  server = await startServer(args.whitted, ['--class', dir, '--jobs', '2', '--quiet']);
  const book = await (await fetch(`${server.url}/api/gradebook`, { headers: { Authorization: `Bearer ${tokens['(teacher)']}` } })).json();
  check(book.submissions.length === N && book.submissions.every((s) => s.result === 'pass' || s.result === 'fail'), `after a restart the teacher sees all ${N} verdicts`);
  check(book.waiting === 0 && book.checks_done === 0, 'and nothing was checked again');
  const peek = await fetch(`${server.url}/api/gradebook`, { headers: { Authorization: `Bearer ${tokens[ids[0]]}` } });
  check(peek.status === 403, `a student's token does not open the gradebook (${peek.status})`);
} catch (e) {
  console.error(e.message);
  status = 1;
} finally {
  await server.stop();
}
process.exit(status);
