// Bundles the page of `whitted serve` (app/web/src) with esbuild:
//   node build.mjs --out DIR --modules NODE_MODULES
// writes DIR/index.html, DIR/app.js (the page, minified), DIR/editor.js
// (CodeMirror and the editor, which app.js loads beside the preview),
// DIR/preview-worker.js (the WebGL2 preview's worker) and DIR/app.css. Run by the build (app/web/CMakeLists.txt).
import { copyFileSync, mkdirSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const args = process.argv.slice(2);
const arg = (name) => {
  const i = args.indexOf(name);
  if (i < 0 || i + 1 >= args.length) {
    console.error(`build.mjs: give ${name} DIR`);
    process.exit(2);
  }
  return resolve(args[i + 1]);
};
const out = arg('--out');
const modules = arg('--modules');
const here = dirname(fileURLToPath(import.meta.url));
const esbuild = await import(pathToFileURL(join(modules, 'esbuild', 'lib', 'main.js')).href);
mkdirSync(out, { recursive: true });
// The editor apart: CodeMirror is most of the page's bytes, and the first
// picture need not wait while the browser parses it (app.js loads it).
for (const [entry, file, globalName] of [['main.js', 'app.js'], ['preview-worker.js', 'preview-worker.js'], ['editor.js', 'editor.js', 'whittedEditor']])
await esbuild.build({
  entryPoints: [join(here, 'src', entry)],
  bundle: true,
  minify: true,
  format: 'iife',
  globalName,
  target: ['chrome100', 'firefox100', 'safari16'],
  nodePaths: [modules],
  outfile: join(out, file),
  legalComments: 'none',
  logLevel: 'warning',
});
copyFileSync(join(here, 'src', 'index.html'), join(out, 'index.html'));
copyFileSync(join(here, 'src', 'app.css'), join(out, 'app.css'));
