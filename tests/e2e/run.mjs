/**
 * `npm run test:e2e`: runs Playwright when a Chromium exists. Outside CI, without one, it skips
 * the browser tests with a message saying how to install it; with CI=true, that is a failure.
 * Extra arguments go to `playwright test` (e.g. a spec file or `-g "embed"`).
 */
import { spawnSync } from 'node:child_process';
import { findChromium, INSTALL_HINT } from './chromium.mjs';

if (!findChromium()) {
  if (process.env.CI === 'true') {
    console.error(
      `Browser tests cannot run: ${INSTALL_HINT} (CI=true: a missing browser fails the run.)`,
    );
    process.exit(1);
  }
  console.warn(`Skipping the browser tests. ${INSTALL_HINT}`);
  process.exit(0);
}
const result = spawnSync('npx', ['playwright', 'test', ...process.argv.slice(2)], {
  stdio: 'inherit',
});
process.exit(result.status ?? 1);
