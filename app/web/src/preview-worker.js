// The preview's worker: WebGL2 on an OffscreenCanvas (preview.js says why).
// The context is made as soon as the worker starts, while the page still
// loads its exercise; the vertex shader comes with 'init'.
import { Renderer } from './preview.js';

const post = (m, transfer) => self.postMessage(m, transfer || []);
let renderer = null;
let failure = null;
try {
  renderer = new Renderer(post);
} catch (err) {
  failure = err.message || String(err);
}
self.onmessage = (e) => {
  const m = e.data;
  try {
    if (m.type === 'init') {
      if (failure) return post({ type: 'error', message: failure });
      renderer.vertexSource = m.vertex;
      post({ type: 'ready', renderer: renderer.renderer });
    } else if (!renderer) {
      return;
    } else if (m.type === 'compile') post({ type: 'compiled', ...renderer.compile(m.id, m.text) });
    else if (m.type === 'forget') renderer.forget(m.id);
    else if (m.type === 'panorama') renderer.setPanorama(m.panorama);
    else if (m.type === 'start') renderer.start(m);
  } catch (err) {
    post({ type: 'error', message: err.message || String(err) });
  }
};
