// Headless Chromium (Debian's `chromium`, WebGL2 on SwiftShader through
// ANGLE) driven by puppeteer-core from the build's npm ci (its lockfile is
// app/web/package-lock.json). Shared by the browser tests and the docs' screenshots.
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';

export function chromiumPath() {
  return process.env.WHITTED_CHROMIUM || '/usr/bin/chromium';
}

export async function launch(modules, flags = []) {
  const require = createRequire(join(resolve(modules), 'noop.js'));
  const puppeteer = require('puppeteer-core');
  // Chromium as it runs for a student whose machine has no usable GPU: the
  // page composited in software and WebGL2 drawn by SwiftShader in the GPU
  // process (chrome://gpu: "Compositing: Software only", "WebGL: Software
  // only"). Since Chrome 139 that WebGL fallback needs
  // --enable-unsafe-swiftshader (without it the page says it has no WebGL2
  // and Check still works). Not --use-angle=swiftshader --ignore-gpu-blocklist:
  // they make SwiftShader the compositor's GPU too, a set-up no user has, in
  // which every compile and first draw of a program holds the page's display
  // (docs/benchmark.md). WHITTED_CHROMIUM_FLAGS adds flags to measure others.
  const extra = (process.env.WHITTED_CHROMIUM_FLAGS || '').split(/\s+/).filter(Boolean);
  return puppeteer.launch({
    executablePath: chromiumPath(),
    headless: 'new',
    // --no-sandbox: CI runs as root, where Chromium's sandbox refuses to start.
    args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--window-size=1400,1000', '--disable-dev-shm-usage', ...extra, ...flags],
    defaultViewport: { width: 1400, height: 1000 },
  });
}
