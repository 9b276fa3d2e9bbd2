/**
 * Where the system Chromium is and how to launch it (DEVELOPERS.md: CHROME_PATH, then
 * /usr/bin/chromium; a browser cannot be downloaded here). Shared by playwright.config.ts, the
 * screenshot script and the app benchmark.
 */
import { existsSync } from 'node:fs';

const CANDIDATES = ['/usr/bin/chromium', '/usr/bin/chromium-browser', '/usr/bin/google-chrome'];

/** The Chromium executable, or undefined when none is installed. */
export function findChromium() {
  const fromEnv = process.env.CHROME_PATH;
  if (fromEnv) return existsSync(fromEnv) ? fromEnv : undefined;
  return CANDIDATES.find((path) => existsSync(path));
}

export const INSTALL_HINT =
  'No Chromium found. Install it with `sudo apt-get install -y chromium` (Debian/Ubuntu), or set CHROME_PATH to a Chromium or Chrome executable.';

/**
 * Launch flags. `--disable-gpu` leaves WebGL to SwiftShader, which recent Chromium only allows with
 * `--enable-unsafe-swiftshader`; `--use-angle=swiftshader` makes the software path explicit.
 */
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--ignore-gpu-blocklist',
];
