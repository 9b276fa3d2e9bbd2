/**
 * The render worker as a chunk of the app's own build, not a bundle of its own: `new Worker(url,
 * { type: 'module' })` on the URL that `virtual:render-worker` exports. Vite bundles a worker
 * written as `new Worker(new URL('./w.ts', import.meta.url))` separately, with its own copy of
 * every module it imports; three.js was then downloaded and parsed twice on each first visit,
 * once for the page and once for the worker. As an emitted chunk of the same build, the worker
 * imports the very chunks the page does, and the browser fetches each once.
 */
import { fileURLToPath } from 'node:url';
import { normalizePath, type Plugin, type ResolvedConfig } from 'vite';

const ID = 'virtual:render-worker';
const RESOLVED = '\0virtual:render-worker';
const SOURCE = fileURLToPath(new URL('../src/render/render-worker.ts', import.meta.url));

export function renderWorker(): Plugin {
  let config: ResolvedConfig;
  return {
    name: 'quaternion-lab:render-worker',
    configResolved(resolved) {
      config = resolved;
    },
    resolveId(id) {
      return id === ID ? RESOLVED : null;
    },
    load(id) {
      if (id !== RESOLVED) return null;
      if (config.command === 'serve') {
        // The dev server serves the module itself, its imports resolved as the page's are.
        const path = `/@fs/${normalizePath(SOURCE).replace(/^\//, '')}`;
        return `export default new URL(${JSON.stringify(path)}, import.meta.url).href;`;
      }
      const ref = this.emitFile({ type: 'chunk', id: SOURCE, name: 'render-worker' });
      return `export default import.meta.ROLLUP_FILE_URL_${ref};`;
    },
  };
}
