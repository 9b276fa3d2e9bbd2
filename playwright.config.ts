import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium, INSTALL_HINT } from './tests/e2e/chromium.mjs';

/**
 * Browser tests run against the production build served from a sub-path
 * (`/course/quaternions/`), with the system Chromium (DEVELOPERS.md). `npm run test:e2e` goes
 * through tests/e2e/run.mjs, which skips the suite with an install hint when no Chromium exists
 * outside CI; here, a missing browser is always an error.
 */
const executablePath = findChromium();
if (!executablePath) {
  throw new Error(
    `${INSTALL_HINT}${process.env.CI === 'true' ? ' (CI=true: the browser tests must run.)' : ''}`,
  );
}
const port = Number(process.env.E2E_PORT ?? 4173);
const origin = `http://127.0.0.1:${port}`;

export default defineConfig({
  testDir: 'tests/e2e',
  testMatch: '**/*.spec.ts',
  // A second run side by side (QL_OUT_DIR) keeps its own results folder.
  outputDir: process.env.QL_OUT_DIR ? `test-results-${process.env.QL_OUT_DIR}` : 'test-results',
  fullyParallel: false,
  workers: Number(process.env.E2E_WORKERS ?? 1),
  // Generous: the suite shares a 2-core machine with builds and other test runs.
  timeout: 90_000,
  expect: { timeout: 10_000 },
  forbidOnly: process.env.CI === 'true',
  retries: 0,
  reporter: [['list']],
  use: {
    baseURL: `${origin}/course/quaternions/`,
    browserName: 'chromium',
    viewport: { width: 1280, height: 800 },
    launchOptions: { executablePath, args: CHROMIUM_ARGS },
    trace: 'off',
  },
  webServer: {
    command: `npm run build && node tests/e2e/server.mjs ${port} ${process.env.QL_OUT_DIR ?? 'dist'}`,
    url: `${origin}/course/quaternions/`,
    reuseExistingServer: process.env.CI !== 'true' && process.env.E2E_REUSE === '1',
    timeout: 180_000,
    stdout: 'ignore',
    stderr: 'pipe',
  },
});
