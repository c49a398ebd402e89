// The preview's worker: WebGL2 on an OffscreenCanvas (preview.js says why).
import { Renderer } from './preview.js';

let renderer = null;
const post = (m, transfer) => self.postMessage(m, transfer || []);
self.onmessage = (e) => {
  const m = e.data;
  try {
    if (m.type === 'init') {
      renderer = new Renderer(m.vertex, post);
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
