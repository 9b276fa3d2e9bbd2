/**
 * Equation-panel benchmark: how much main-thread time updating a lesson's visible panels costs
 * after one control change (target: p95 ≤ 2 ms). Builds bench/equations/ with Vite, serves it,
 * and drives each scenario in the system Chromium.
 *
 * Usage: npm run bench:equations -- [--iterations 600] [--repeat 3] [--shots <dir>] [--trace]
 *   --repeat N     measures each scenario N times on a fresh page and reports the median run's
 *                  figures (a busy 2-core machine moves single runs by ±30%), with the p95 range.
 *   --shots <dir>  also writes gallery screenshots (symbolic, substituted, as printed) to <dir>.
 *   --trace        measures from a Chromium trace instead (main-thread CPU time of each task), and
 *                  with --breakdown, prints where it goes by trace event. Tracing is not free: with
 *                  devtools.timeline on, every layout also walks the whole layout tree to count its
 *                  objects, which about doubles a small layout on a page of 2,000 boxes. So the
 *                  budget is read from the page's own clock, and the trace is for finding causes.
 *   BENCH_QUERY=&nolayout=1 leaves out the forced style and layout (to split JS from layout cost).
 *
 * The page is served cross-origin isolated, so performance.now() ticks in 5 µs, not 100 µs.
 */
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium, INSTALL_HINT } from '../../tests/e2e/chromium.mjs';

const here = fileURLToPath(new URL('.', import.meta.url));
const outDir = resolve(here, '../../node_modules/.cache/bench-equations');
const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 ? process.argv[i + 1] : fallback;
};
const iterations = Number(arg('iterations', '600'));
const repeat = Math.max(1, Number(arg('repeat', '3')));
const shots = arg('shots', '');

await build({
  root: here,
  base: './',
  logLevel: 'warn',
  build: { outDir, emptyOutDir: true, target: 'es2022' },
});

const TYPES = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
};
const server = createServer(async (req, res) => {
  const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
  const file = join(outDir, path === '/' ? 'index.html' : path);
  try {
    const body = await readFile(file);
    res.writeHead(200, {
      'content-type': TYPES[extname(file)] ?? 'application/octet-stream',
      'cross-origin-opener-policy': 'same-origin',
      'cross-origin-embedder-policy': 'require-corp',
    });
    res.end(body);
  } catch {
    res.writeHead(404).end();
  }
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const origin = `http://127.0.0.1:${server.address().port}`;

const executablePath = findChromium();
if (!executablePath) throw new Error(INSTALL_HINT);
const browser = await chromium.launch({ executablePath, args: CHROMIUM_ARGS });
const page = await browser.newPage({ viewport: { width: 1280, height: 1000 } });

const quantile = (values, p) => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))];
};

/**
 * Each control change runs as its own task (like an input event): the panel update plus the style
 * and layout it causes. The trace gives each task's wall time and its main-thread CPU time
 * (`tdur`), which other processes on a busy machine do not inflate.
 */
const tracing = process.argv.includes('--trace');

async function measure(scenario) {
  await page.goto(`${origin}/?scenario=${scenario}${process.env.BENCH_QUERY ?? ''}`);
  await page.waitForFunction(() => window.bench?.ready);
  await page.evaluate(() => document.fonts.ready);
  await page.evaluate(() => window.bench.runTasks(100)); // warm-up (JIT, fonts, caches)
  const rendersBefore = await page.evaluate(() => window.bench.renders());
  if (!tracing) {
    const costs = await page.evaluate((n) => window.bench.runTasks(n), iterations);
    const renders = (await page.evaluate(() => window.bench.renders())) - rendersBefore;
    const rest = await page.evaluate(() => window.bench.rest());
    return {
      rest,
      scenario,
      panels: await page.locator('.eqp').count(),
      updates: costs.length,
      renders,
      cpu50: quantile(costs, 0.5),
      cpu95: quantile(costs, 0.95),
      wall50: quantile(costs, 0.5),
      wall95: quantile(costs, 0.95),
    };
  }
  await browser.startTracing(page, {
    categories: [
      'devtools.timeline',
      'blink.user_timing',
      'toplevel',
      'disabled-by-default-devtools.timeline',
    ],
  });
  await page.evaluate((n) => window.bench.runTasks(n), iterations);
  const { traceEvents } = JSON.parse((await browser.stopTracing()).toString());
  const renders = (await page.evaluate(() => window.bench.renders())) - rendersBefore;
  // The page's main thread is the one that recorded the update marks.
  const thread = traceEvents.find((e) => e.name === 'eqp-update');
  if (!thread) throw new Error('no eqp-update marks in the trace: did the bench page load?');
  const mine = traceEvents.filter((e) => e.pid === thread.pid && e.tid === thread.tid);
  const tasks = mine.filter((e) => e.ph === 'X' && e.name === 'RunTask');
  const marks = mine.filter((e) => e.name === 'eqp-update');
  const picked = marks
    .map((m) => tasks.find((t) => t.ts <= m.ts && m.ts <= t.ts + t.dur))
    .filter(Boolean);
  if (picked.length === 0)
    throw new Error(`no tasks matched: ${marks.length} marks, ${tasks.length} tasks`);
  if (process.argv.includes('--breakdown')) {
    // Where each task's time goes, by trace event name (p50 per task, ms of wall time).
    const totals = new Map();
    for (const t of picked) {
      const inner = mine.filter(
        (e) => e.ph === 'X' && e !== t && e.ts >= t.ts && e.ts + e.dur <= t.ts + t.dur,
      );
      const per = new Map();
      for (const e of inner) per.set(e.name, (per.get(e.name) ?? 0) + e.dur / 1000);
      for (const [name, ms] of per) totals.set(name, [...(totals.get(name) ?? []), ms]);
    }
    const rowsB = [...totals].map(([name, v]) => [
      name,
      v.reduce((a, b) => a + b, 0) / picked.length,
      v.length,
    ]);
    rowsB.sort((a, b) => b[1] - a[1]);
    console.log(`-- ${scenario}: mean ms per task by event (tasks containing it)`);
    for (const [name, mean, n] of rowsB.slice(0, 12))
      console.log(`   ${name.padEnd(40)} ${mean.toFixed(3)}  (${n})`);
  }
  const wall = picked.map((t) => t.dur / 1000);
  const cpu = picked.map((t) => (t.tdur ?? t.dur) / 1000);
  return {
    scenario,
    panels: await page.locator('.eqp').count(),
    updates: picked.length,
    renders,
    cpu50: quantile(cpu, 0.5),
    cpu95: quantile(cpu, 0.95),
    wall50: quantile(wall, 0.5),
    wall95: quantile(wall, 0.95),
  };
}

const median = (values) => quantile(values, 0.5);
const rows = [];
for (const scenario of ['cross-product', 'euler-matrices', 'matrices', 'slerp']) {
  const runs = [];
  for (let r = 0; r < repeat; r++) runs.push(await measure(scenario));
  const pick = (key) => median(runs.map((run) => run[key]));
  rows.push({
    ...runs[0],
    renders: pick('renders'),
    cpu50: pick('cpu50'),
    cpu95: pick('cpu95'),
    wall50: pick('wall50'),
    wall95: pick('wall95'),
    cpu95min: Math.min(...runs.map((run) => run.cpu95)),
    cpu95max: Math.max(...runs.map((run) => run.cpu95)),
    rest: pick('rest'),
  });
}

const load = (await import('node:os')).loadavg()[0];
const isolated = await page.evaluate(() => crossOriginIsolated);
console.log(
  `Equation panels: main-thread cost of one control change, ${iterations} changes per scenario, median of ${repeat} runs (Chromium ${browser.version()}, load average ${load.toFixed(1)})`,
);
const f = (x) => x.toFixed(3).padStart(8);
const range = (r) => `${r.cpu95min.toFixed(2)}–${r.cpu95max.toFixed(2)}`.padStart(12);
const renders = (r) => `${r.renders}/${r.updates * r.panels}`.padStart(12);
if (tracing) {
  console.log(
    'scenario         panels  full renders   CPU p50   CPU p95   (p95 range)     wall p50   wall p95',
  );
  for (const r of rows)
    console.log(
      `${r.scenario.padEnd(15)}  ${String(r.panels).padStart(6)}  ${renders(r)}  ${f(r.cpu50)}  ${f(r.cpu95)}  ${range(r)}  ${f(r.wall50)}   ${f(r.wall95)}`,
    );
  console.log(
    '(ms from a trace; tracing adds its own work to each layout, see the header of this file)',
  );
} else {
  console.log(
    'scenario         panels  full renders       p50       p95   (p95 range)   p95 ≤ 2 ms   at rest, once',
  );
  for (const r of rows)
    console.log(
      `${r.scenario.padEnd(15)}  ${String(r.panels).padStart(6)}  ${renders(r)}  ${f(r.cpu50)}  ${f(r.cpu95)}  ${range(r)}   ${(r.cpu95 <= 2 ? 'ok' : 'OVER').padEnd(10)}  ${f(r.rest)}`,
    );
  console.log(
    `(ms of main thread per change, from the page's clock: update + style + layout; timer ${isolated ? '5 µs' : '100 µs (not cross-origin isolated)'}.`,
  );
  console.log(
    ' At rest: once the controls rest for 400 ms, the panels write their MathML and close the gaps narrower numbers left.)',
  );
}

if (shots) {
  const dir = resolve(shots);
  await page.setViewportSize({ width: 900, height: 1000 });
  await page.goto(`${origin}/?gallery=1`);
  await page.waitForFunction(() => window.bench?.ready);
  await page.evaluate(() => document.fonts.ready);
  const panels = page.locator('.eqp');
  const names = [
    'panel-symbolic',
    'panel-substituted',
    'panel-as-printed',
    'panel-matrix-as-printed',
  ];
  for (let i = 0; i < names.length; i++)
    await panels.nth(i).screenshot({ path: join(dir, `${names[i]}.png`) });
  console.log(`screenshots written to ${dir}`);
}

await browser.close();
server.close();
