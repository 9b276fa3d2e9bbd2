import { defineConfig } from 'vitest/config';
import { lessonMarkdown } from './build/vite-plugin-lesson-markdown.ts';
import { renderWorker } from './build/vite-plugin-render-worker.ts';

// Relative asset URLs (`base: './'`) so that dist/ works from any sub-path of a static host.
export default defineConfig({
  base: './',
  plugins: [lessonMarkdown(), renderWorker()],
  resolve: {
    // three.js from its source modules rather than its two prebuilt files: the page's code, the
    // render worker and the fallback renderer then share chunks module by module, and the page
    // never downloads the WebGLRenderer that only the worker (or the fallback) runs. From the
    // prebuilt files, the page needed three.module.js for the shader library that LineMaterial
    // uses, and the renderer came with it.
    alias: [{ find: /^three$/, replacement: 'three/src/Three.js' }],
  },
  build: {
    target: 'es2022',
    // QL_OUT_DIR lets two builds run side by side (the browser tests serve the same folder).
    outDir: process.env.QL_OUT_DIR ?? 'dist',
    assetsInlineLimit: 0,
    chunkSizeWarningLimit: 800,
  },
  test: {
    include: ['tests/**/*.test.ts'],
    exclude: ['tests/e2e/**', 'node_modules/**'],
    environment: 'node',
    setupFiles: ['tests/helpers/setup.ts'],
  },
});
