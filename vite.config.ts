import { defineConfig } from 'vitest/config';
import { lessonMarkdown } from './build/vite-plugin-lesson-markdown.ts';

// Relative asset URLs (`base: './'`) so that dist/ works from any sub-path of a static host.
export default defineConfig({
  base: './',
  plugins: [lessonMarkdown()],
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
