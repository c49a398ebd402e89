// Starts `whitted serve --port 0` for a test and tells its address.
import { spawn } from 'node:child_process';

export function startServer(whitted, args = [], options = {}) {
  return new Promise((resolve, reject) => {
    const proc = spawn(whitted, ['serve', '--port', '0', ...args], { stdio: ['ignore', 'pipe', 'pipe'], ...options });
    // A test that ends (or is ended by CTest's timeout) takes its server with it.
    process.on('exit', () => proc.exitCode === null && proc.kill('SIGTERM'));
    for (const sig of ['SIGINT', 'SIGTERM', 'SIGPIPE'])
      process.on(sig, () => {
        if (proc.exitCode === null) proc.kill('SIGTERM');
        process.exit(1);
      });
    let out = '';
    let err = '';
    const timer = setTimeout(() => reject(new Error('whitted serve did not start within 30 s:\n' + out + err)), 30000);
    proc.stdout.on('data', (d) => {
      out += d;
      const m = /http:\/\/([0-9.]+):(\d+)\//.exec(out);
      if (m) {
        clearTimeout(timer);
        resolve({
          url: `http://127.0.0.1:${m[2]}`,
          port: Number(m[2]),
          proc,
          log: () => err,
          stdout: () => out,
          stop: () => new Promise((r) => {
            if (proc.exitCode !== null) return r(proc.exitCode);
            proc.on('exit', (code, sig) => r(code === null ? sig : code));
            proc.kill('SIGTERM');
          }),
        });
      }
    });
    proc.stderr.on('data', (d) => (err += d));
    proc.on('exit', (code) => {
      clearTimeout(timer);
      reject(new Error(`whitted serve ended with status ${code} before it listened:\n${out}${err}`));
    });
  });
}

// A test's arguments: --whitted FILE --modules DIR --source DIR --out DIR.
export function testArgs() {
  const a = process.argv.slice(2);
  const get = (k) => {
    const i = a.indexOf(k);
    if (i < 0 || i + 1 >= a.length) {
      console.error(`give ${k}`);
      process.exit(2);
    }
    return a[i + 1];
  };
  return { whitted: get('--whitted'), modules: get('--modules'), source: get('--source'), out: get('--out') };
}

export function check(cond, message) {
  if (!cond) throw new Error('FAILED: ' + message);
  console.log('ok   ' + message);
}
