// Headless Chromium (Debian's `chromium`, WebGL2 on SwiftShader through
// ANGLE) driven by puppeteer-core from the build's npm ci (its lockfile is
// app/web/package-lock.json). Shared by the browser tests and the docs' screenshots.
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';

export function chromiumPath() {
  return process.env.WHITTED_CHROMIUM || '/usr/bin/chromium';
}

export async function launch(modules) {
  const require = createRequire(join(resolve(modules), 'noop.js'));
  const puppeteer = require('puppeteer-core');
  return puppeteer.launch({
    executablePath: chromiumPath(),
    headless: 'new',
    // --no-sandbox: CI runs as root, where Chromium's sandbox refuses to start.
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--disable-gpu-watchdog',
      '--window-size=1400,1000', '--disable-dev-shm-usage'],
    defaultViewport: { width: 1400, height: 1000 },
  });
}
