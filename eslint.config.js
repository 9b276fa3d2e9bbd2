// @ts-check
import js from '@eslint/js';
import globals from 'globals';
import tseslint from 'typescript-eslint';

/**
 * The architecture's layering, enforced here so that it stays easy to see:
 *   src/math -> src/equations -> src/render -> src/ui -> src/lessons/<id> -> registry -> app
 * Each layer may import only the layers before it (see README "Project layout").
 */
const restrict = (message, regex) => ({
  'no-restricted-imports': ['error', { patterns: [{ regex, message }] }],
});

export default tseslint.config(
  {
    ignores: [
      'dist/**',
      'dist-*/**',
      'node_modules/**',
      'test-results/**',
      'test-results-*/**',
      'playwright-report/**',
    ],
  },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      '@typescript-eslint/no-unused-vars': [
        'error',
        { argsIgnorePattern: '^_', varsIgnorePattern: '^_' },
      ],
    },
  },
  {
    files: ['src/math/**/*.ts'],
    rules: restrict(
      'src/math is pure: it imports nothing outside src/math (no DOM, no three.js, no packages).',
      '^(?!\\./)',
    ),
  },
  {
    files: ['src/equations/**/*.ts'],
    rules: restrict(
      'src/equations is pure: it may import only ./ and ../math (TeX strings, not KaTeX; no DOM, no three.js).',
      '^(?!\\./|\\.\\./math(/|$))',
    ),
  },
  {
    files: ['src/render/**/*.ts'],
    rules: restrict(
      "src/render is three.js glue: it may import three, ./, ../math, ../equations and the render worker's URL (virtual:render-worker) only (not ui, lessons or app).",
      '^(?!\\./|\\.\\./math(/|$)|\\.\\./equations(/|$)|three(/|$)|virtual:render-worker$)',
    ),
  },
  {
    files: ['src/ui/**/*.ts'],
    rules: restrict(
      'src/ui is DOM and KaTeX widgets with no three.js: it may import katex, ./, ../math and ../equations only.',
      '^(?!\\./|\\.\\./math(/|$)|\\.\\./equations(/|$)|katex(/|$))',
    ),
  },
  {
    files: ['src/lessons/*/**/*.ts'],
    rules: restrict(
      'A lesson never imports a sibling lesson or the registry: move shared code to src/render, src/ui or src/equations.',
      '^\\.\\./(?!\\.\\./|types$)',
    ),
  },
  {
    files: ['tests/**/*.ts', 'bench/**/*.{ts,mjs,js}', '*.config.{ts,js}'],
    languageOptions: { globals: { ...globals.node } },
  },
);
