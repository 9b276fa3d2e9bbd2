/**
 * App benchmark: `npm run bench:app [-- --no-build] [--runs=N] [--repeat=N] [--only=id,id] [--controls=re]`.
 * Builds, serves dist/ and drives the system Chromium through every lesson in the registry:
 *  - input: the main-thread CPU of one control input, for every range slider of the lesson and
 *    for the first slider's number field, p50/p95 over N inputs 120 ms apart: the thread time of
 *    every top-level task from the input until the next, traced with only `devtools.timeline` and
 *    `toplevel`, as DEVELOPERS.md defines it. `--repeat=3` gives the median of three runs;
 *    `--controls=<regex>` measures only the controls whose labels match; `--buttons=A|B` also
 *    times clicks alternating between the buttons labelled A and B; `--query=id:k=v&…` opens
 *    lesson `id` with those link settings.
 *  - animation: frame-to-frame times (p50/p95) and main-thread busy time per frame while the
 *    lesson's Play button runs, if it has one, or the button `--anim=id:label:seconds` names
 *    (a preset), and the frames per second the worker drew.
 *  - bytes: gzipped bytes transferred by a first visit (fresh browser context, empty cache).
 *  - load: on a first visit under Lighthouse's mobile network (1.6 Mbps down, 150 ms round trip),
 *    when the reading column shows its text and when three.js has finished downloading; and, on
 *    an unthrottled first visit, the longest main-thread task until the figure's first frame
 *    (its thread time, and its wall time, which a busy machine stretches).
 */
import { spawnSync } from 'node:child_process';
import { cpus, loadavg } from 'node:os';
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium, INSTALL_HINT } from '../../tests/e2e/chromium.mjs';
import { startServer } from '../../tests/e2e/server.mjs';

const args = process.argv.slice(2);
const runs = Number(args.find((a) => a.startsWith('--runs='))?.slice(7) ?? 60);
const repeat = Number(args.find((a) => a.startsWith('--repeat='))?.slice(9) ?? 1);
const controlArg = args.find((a) => a.startsWith('--controls='))?.slice(11);
const controlFilter = controlArg ? new RegExp(controlArg, 'iu') : null;
// `--buttons=Next step →|← Previous step`: also time clicks alternating between two buttons.
const buttonPairs = args
  .filter((a) => a.startsWith('--buttons='))
  .map((a) => a.slice(10).split('|'));
// `--query=rotation-proof:nonpure=1`: open a lesson with these link settings.
const queries = new Map(
  args.filter((a) => a.startsWith('--query=')).map((a) => a.slice(8).split(/:(.*)/s).slice(0, 2)),
);
// `--anim=gimbal:Barrel roll:2.4`: time the animation of that button (for `seconds`) instead of
// the lesson's Play button: a preset that plays as a flight.
const animButtons = new Map(
  args
    .filter((a) => a.startsWith('--anim='))
    .map((a) => {
      const [lesson, label, seconds] = a.slice(7).split(':');
      return [lesson, { label, seconds: Number(seconds ?? 4) }];
    }),
);
const only = args
  .find((a) => a.startsWith('--only='))
  ?.slice(7)
  .split(',')
  .filter(Boolean);
const executablePath = findChromium();
if (!executablePath) {
  console.error(INSTALL_HINT);
  process.exit(1);
}
if (!args.includes('--no-build')) {
  const build = spawnSync('npm', ['run', 'build', '--silent'], {
    stdio: ['ignore', 'ignore', 'inherit'],
  });
  if (build.status !== 0) process.exit(build.status ?? 1);
}

// QL_OUT_DIR: a second build side by side (vite.config.ts writes there too).
const server = await startServer({ port: 0, dist: process.env.QL_OUT_DIR ?? 'dist' });
const base = `http://127.0.0.1:${server.address().port}/course/quaternions/`;
const browser = await chromium.launch({ executablePath, args: CHROMIUM_ARGS });

const quantile = (values, q) => {
  if (values.length === 0) return NaN;
  const sorted = [...values].sort((a, b) => a - b);
  const i = Math.min(sorted.length - 1, Math.max(0, Math.ceil(q * sorted.length) - 1));
  return sorted[i];
};
const ms = (v) => (Number.isFinite(v) ? v.toFixed(2) : '–');
const kb = (v) => (v / 1024).toFixed(1);

async function firstVisit(hash) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  const sizes = [];
  // Once per URL: the page and its render worker ask for the same chunks, and a static host's
  // cache headers (tests/e2e/server.mjs) make the second ask a cache hit, not a transfer.
  const seen = new Set();
  page.on('requestfinished', (request) => {
    if (seen.has(request.url())) return;
    seen.add(request.url());
    sizes.push(
      Promise.all([request.sizes(), request.response()]).then(([s, response]) => {
        // A worker's own requests report a body size of 0: take the transferred (gzipped)
        // length from the response instead.
        const length = Number(response?.headers()['content-length'] ?? 0);
        return Math.max(s.responseBodySize, length) + s.responseHeadersSize;
      }),
    );
  });
  await page.goto(`${base}${hash}`, { waitUntil: 'networkidle' });
  if (hash) await page.locator('article[data-ready="true"]').waitFor();
  await page.waitForLoadState('networkidle');
  const bytes = (await Promise.all(sizes)).reduce((a, b) => a + b, 0);
  const requests = sizes.length;
  return { page, context, bytes, requests };
}

/** Lighthouse's mobile network ("slow 4G"): bytes per second, and the round trip in ms. */
const SLOW_4G = {
  latency: 150,
  downloadThroughput: (1638.4 * 1024) / 8,
  uploadThroughput: (675 * 1024) / 8,
};
/** three.js's chunks: its core, and the renderer the render worker loads with its shaders. */
const THREE_CHUNK = /\/(MeshStandardMaterial|WebGLRenderer|ShaderLib)-[^/]*\.js$/;

/**
 * A first visit under SLOW_4G: ms from navigation until the reading column has its text (the
 * lesson's text chunk drawn) and until the last of three.js's chunks has arrived.
 */
async function throttledLoad(hash) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  await cdp.send('Network.enable');
  await cdp.send('Network.emulateNetworkConditions', { offline: false, ...SLOW_4G });
  await page.addInitScript((attribute) => {
    new MutationObserver((_, observer) => {
      const text = document.querySelector(`[${attribute}]`);
      if (!text || !text.textContent?.trim()) return;
      window.__textShown = performance.now();
      observer.disconnect();
    }).observe(document, { subtree: true, childList: true, attributes: true });
  }, 'data-lesson-text');
  let threeDone = 0;
  const start = Date.now();
  page.on('requestfinished', (request) => {
    if (THREE_CHUNK.test(request.url())) threeDone = Math.max(threeDone, Date.now() - start);
  });
  await page.goto(`${base}${hash}`);
  await page.locator('article[data-ready="true"]').waitFor({ timeout: 60_000 });
  await page.locator('.lesson-figure .stage[data-frames]').waitFor({ timeout: 60_000 });
  await page.waitForLoadState('networkidle');
  // The text's time on the page's clock, from its navigation start.
  const textShown = await page.evaluate(() => window.__textShown ?? NaN);
  await context.close();
  return { textShown, threeDone: threeDone || NaN };
}

/** The longest main-thread task of an unthrottled first visit, until the figure's first frame. */
async function longestLoadTask(hash) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  await browser.startTracing(page, { categories: INPUT_CATEGORIES });
  await page.goto(`${base}${hash}`);
  await page.locator('article[data-ready="true"]').waitFor({ timeout: 60_000 });
  await page.locator('.lesson-figure .stage[data-frames]').waitFor({ timeout: 60_000 });
  const { tasks } = parseTrace(await browser.stopTracing(), 'none');
  await context.close();
  const longest = tasks.reduce((a, t) => (t.cpu > a.cpu ? t : a), { cpu: 0, start: 0, end: 0 });
  return { cpu: longest.cpu, wall: longest.end - longest.start };
}

/** Runs in the page: the lesson's range sliders, each named by its label, and whether it has a number field. */
function listSliders() {
  return [...document.querySelectorAll('article input[type="range"]')].map((input) => {
    const control = input.closest('.control-slider');
    const label =
      control?.querySelector('.control-label')?.textContent ??
      input.getAttribute('aria-label') ??
      input.id;
    return {
      label: label.replace(/\s+/g, ' ').trim(),
      field: Boolean(control?.querySelector('.control-number')),
    };
  });
}

/**
 * Runs in the page: `count` inputs, one every `gap` ms. A slider job (`index`) sends each as a
 * drag or a key does (an `input` event on the range), or, with `field`, as a value typed in its
 * number field (a `change` event); the values sweep the range in steps of 7 so each one differs.
 * A button job (`pair`) clicks, alternating between the buttons with those two texts (such as
 * Next step and Previous step, so that each click changes something).
 */
function drive([job, count, gap]) {
  // The page's scroll decides which of the reading column's panels are on screen, and so how much
  // an input redraws: keep it the same whatever the layout. A control in the reading column is
  // brought to the middle of the window; one beside the figure only within its own column, with
  // the window at the top, as the lesson opens.
  const show = (el) => {
    el.scrollIntoView({ block: 'center' });
    if (!el.closest('.lesson-text')) window.scrollTo(0, 0);
  };
  let act;
  if (job.pair) {
    const find = (text) =>
      [...document.querySelectorAll('article button')].find((el) => el.textContent.trim() === text);
    const buttons = job.pair.map(find);
    if (!buttons[0] || !buttons[1]) return Promise.resolve(false);
    show(buttons[0]);
    act = (i) => buttons[i % 2].click();
  } else {
    const slider = document.querySelectorAll('article input[type="range"]')[job.index];
    if (!slider) return Promise.resolve(false);
    show(slider);
    const number = slider.closest('.control-slider')?.querySelector('.control-number');
    const min = Number(slider.min || 0);
    const max = Number(slider.max || 100);
    const step = slider.step && slider.step !== 'any' ? Number(slider.step) : (max - min) / 100;
    const steps = Math.max(2, Math.round((max - min) / step));
    act = (i) => {
      const value = String(min + ((i * 7 + 1) % steps) * step);
      const target = job.field && number ? number : slider;
      target.value = value;
      target.dispatchEvent(new Event(target === number ? 'change' : 'input', { bubbles: true }));
    };
  }
  return new Promise((resolve) => {
    let i = 0;
    const next = () => {
      if (i >= count) {
        setTimeout(() => resolve(true), gap);
        return;
      }
      act(i);
      i += 1;
      setTimeout(next, gap);
    };
    setTimeout(next, gap * 2);
  });
}

/**
 * The input cost, as DEVELOPERS.md defines it: traced with only `devtools.timeline` and
 * `toplevel`, the thread time of every top-level task on the page's main thread from one input
 * until the next. `ThreadControllerImpl::RunTask` and `RunTask` are the same task, nested, so only
 * the outermost counts.
 */
const INPUT_CATEGORIES = ['devtools.timeline', 'toplevel'];
const LIGHT_CATEGORIES = ['toplevel'];
const TASK_NAMES = new Set(['RunTask', 'ThreadControllerImpl::RunTask']);

/** The page's main-thread top-level tasks, and the dispatches of `type` events, from a trace. */
function parseTrace(buffer, type = 'input') {
  const parsed = JSON.parse(buffer.toString());
  const events = parsed.traceEvents ?? parsed;
  const key = (e) => `${e.pid}:${e.tid}`;
  const dispatches = events.filter(
    (e) => e.ph === 'X' && e.name === 'EventDispatch' && e.args?.data?.type === type,
  );
  // The page's main thread: the one that dispatched the inputs, else the busiest CrRendererMain.
  let main = dispatches[0] ? key(dispatches[0]) : null;
  if (!main) {
    const renderers = new Set(
      events
        .filter(
          (e) => e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain',
        )
        .map(key),
    );
    const counts = new Map();
    for (const e of events)
      if (e.ph === 'X' && TASK_NAMES.has(e.name) && renderers.has(key(e)))
        counts.set(key(e), (counts.get(key(e)) ?? 0) + 1);
    main = [...counts.entries()].sort((a, b) => b[1] - a[1])[0]?.[0] ?? null;
  }
  const tasks = [];
  let end = -Infinity;
  for (const e of events
    .filter((e) => e.ph === 'X' && TASK_NAMES.has(e.name) && key(e) === main)
    .sort((a, b) => a.ts - b.ts || (b.dur ?? 0) - (a.dur ?? 0))) {
    // tdur: the thread's own CPU time in the task, without the time it waited for a core.
    const span = {
      start: e.ts / 1000,
      end: (e.ts + (e.dur ?? 0)) / 1000,
      cpu: (e.tdur ?? NaN) / 1000,
    };
    if (span.start < end) continue;
    tasks.push(span);
    end = span.end;
  }
  const inputs = dispatches
    .filter((e) => key(e) === main)
    .map((e) => e.ts / 1000)
    .sort((a, b) => a - b);
  return { tasks, inputs };
}

/**
 * Thread time per input: every task from the one that dispatched the input until the one that
 * dispatches the next (the last input's window is `gap` ms).
 */
function inputCosts({ tasks, inputs }, gap) {
  const startOf = (t) => tasks.find((task) => task.start <= t && t <= task.end)?.start ?? t;
  const starts = inputs.map(startOf);
  return starts.map((from, i) => {
    const to = starts[i + 1] ?? from + gap;
    return tasks
      .filter((task) => task.start >= from && task.start < to)
      .reduce((sum, task) => sum + task.cpu, 0);
  });
}

/** Runs in the page: frame-to-frame intervals for `seconds` while an animation plays. */
function frameIntervals(seconds) {
  return new Promise((resolve) => {
    const intervals = [];
    let last = 0;
    const end = performance.now() + seconds * 1000;
    const tick = (t) => {
      if (last) intervals.push(t - last);
      last = t;
      if (performance.now() < end) requestAnimationFrame(tick);
      else resolve(intervals);
    };
    requestAnimationFrame(tick);
  });
}

const rows = [];
const controlRows = [];
const home = await firstVisit('');
rows.push({ page: 'home (#/)', bytes: home.bytes, requests: home.requests });
await home.context.close();

const ids = await (async () => {
  const context = await browser.newContext();
  const page = await context.newPage();
  await page.goto(base);
  const list = await page
    .locator('.lesson-card a')
    .evaluateAll((as) => as.map((a) => a.getAttribute('href').slice(2)));
  await context.close();
  return list;
})();

for (const id of ids.filter((x) => !only || only.includes(x))) {
  const query = queries.get(id);
  const { page, context, bytes, requests } = await firstVisit(`#/${id}${query ? `?${query}` : ''}`);
  const row = { page: id, bytes, requests };
  Object.assign(row, await throttledLoad(`#/${id}${query ? `?${query}` : ''}`));
  row.longest = await longestLoadTask(`#/${id}${query ? `?${query}` : ''}`);
  const gap = 120;
  // The figure draws in a render worker: start once it has shown its first frame.
  await page
    .locator('.lesson-figure .stage[data-frames]')
    .waitFor({ timeout: 10_000 })
    .catch(() => undefined);
  await page.waitForTimeout(500);
  // Every slider of the lesson, and the first slider's number field typed into.
  const sliders = await page.evaluate(listSliders);
  const jobs = sliders.map((slider, index) => ({ index, label: slider.label, field: false }));
  if (sliders[0]?.field)
    jobs.push({ index: 0, label: `${sliders[0].label} [typed in its field]`, field: true });
  for (const pair of buttonPairs)
    jobs.push({ pair, label: `buttons ${pair.join(' / ')}`, field: false });
  for (const job of jobs.filter((j) => !controlFilter || controlFilter.test(j.label))) {
    const p95s = [];
    const p50s = [];
    for (let r = 0; r < repeat; r += 1) {
      await browser.startTracing(page, { categories: INPUT_CATEGORIES });
      const drove = await page.evaluate(drive, [job, runs, gap]);
      const type = job.pair ? 'click' : job.field ? 'change' : 'input';
      const trace = parseTrace(await browser.stopTracing(), type);
      if (!drove || trace.inputs.length !== runs) {
        console.error(`${id}: ${job.label}: saw ${trace.inputs.length} of ${runs} inputs`);
        continue;
      }
      const costs = inputCosts(trace, gap);
      p50s.push(quantile(costs, 0.5));
      p95s.push(quantile(costs, 0.95));
    }
    controlRows.push({
      page: id,
      control: job.label,
      p50: quantile(p50s, 0.5),
      p95: quantile(p95s, 0.5),
      spread: p95s.length > 1 ? `${ms(Math.min(...p95s))}–${ms(Math.max(...p95s))}` : '',
    });
  }
  const animButton = animButtons.get(id);
  const play = animButton
    ? page.locator('article button').filter({ hasText: animButton.label }).first()
    : page
        .locator('.lesson-controls button[aria-pressed], .lesson-controls button')
        .filter({ hasText: /play/i })
        .first();
  if ((await play.count()) > 0) {
    // Hold the element itself: its label changes to "Pause" once it plays.
    const button = await play.elementHandle();
    const pressed = await button.getAttribute('aria-pressed');
    if (pressed !== 'true') await button.click();
    // A preset is over in a few seconds: time it from its start.
    await page.waitForTimeout(animButton ? 50 : 300);
    const drawn = () =>
      page.locator('.lesson-figure .stage').evaluate((stage) => Number(stage.dataset.frames ?? 0));
    const drawnBefore = await drawn();
    const since = performance.now();
    await browser.startTracing(page, { categories: LIGHT_CATEGORIES });
    const intervals = await page.evaluate(frameIntervals, animButton?.seconds ?? 4);
    const { tasks } = parseTrace(await browser.stopTracing());
    // Frames that reached the canvas (drawn by the render worker), per second.
    row.drawnFps = ((await drawn()) - drawnBefore) / ((performance.now() - since) / 1000);
    const busy = tasks.reduce((sum, task) => sum + (task.end - task.start), 0);
    row.frameP50 = quantile(intervals, 0.5);
    row.frameP95 = quantile(intervals, 0.95);
    row.framesOver20 = intervals.filter((v) => v > 20).length / Math.max(1, intervals.length);
    row.workPerFrame = busy / Math.max(1, intervals.length);
    if ((await button.getAttribute('aria-pressed')) === 'true') await button.click();
  }
  rows.push(row);
  await context.close();
}

await browser.close();
server.close();

const header = [
  'page',
  'first visit (gz)',
  'requests',
  'text shown (slow 4G)',
  'three.js loaded (slow 4G)',
  'longest load task ms',
  'anim frame p50 ms',
  'anim frame p95 ms',
  'frames > 20 ms',
  'anim main-thread ms/frame',
  'anim drawn fps',
];
const table = rows.map((r) => [
  r.page,
  `${kb(r.bytes)} KB`,
  String(r.requests),
  Number.isFinite(r.textShown) ? `${Math.round(r.textShown)} ms` : '–',
  Number.isFinite(r.threeDone) ? `${Math.round(r.threeDone)} ms` : '–',
  r.longest ? `${ms(r.longest.cpu)} (wall ${ms(r.longest.wall)})` : '–',
  ms(r.frameP50),
  ms(r.frameP95),
  Number.isFinite(r.framesOver20) ? `${(100 * r.framesOver20).toFixed(1)}%` : '–',
  ms(r.workPerFrame),
  Number.isFinite(r.drawnFps) ? r.drawnFps.toFixed(1) : '–',
]);
const print = (head, body) => {
  const widths = head.map((h, i) => Math.max(h.length, ...body.map((row) => row[i].length)));
  const line = (cells) => `| ${cells.map((c, i) => c.padEnd(widths[i])).join(' | ')} |`;
  console.log(line(head));
  console.log(`|${widths.map((w) => '-'.repeat(w + 2)).join('|')}|`);
  for (const row of body) console.log(line(row));
};
console.log(
  `Load average ${loadavg()
    .map((v) => v.toFixed(1))
    .join(' ')} on ${cpus().length} CPUs.`,
);
console.log(
  `Quaternion Lab app benchmark: Chromium ${browser.version?.() ?? ''} headless (SwiftShader WebGL), 1280×800`,
);
console.log('');
print(header, table);
console.log(
  'anim = while the lesson’s Play button runs, or the button --anim names (– = neither).',
);
console.log(
  'slow 4G = Lighthouse’s mobile network, 1.6 Mbps down and 150 ms round trip: ms from navigation. Longest load task: its thread time, unthrottled, until the figure’s first frame.',
);
console.log('');
console.log(
  `Input cost: main-thread CPU per control input, ${runs} inputs 120 ms apart${repeat > 1 ? `, median of ${repeat} runs (range of the p95s)` : ''}.`,
);
print(
  ['lesson', 'control', 'CPU p50 ms', 'CPU p95 ms', ...(repeat > 1 ? ['p95 range'] : []), '≤ 8 ms'],
  controlRows.map((r) => [
    r.page,
    r.control,
    ms(r.p50),
    ms(r.p95),
    ...(repeat > 1 ? [r.spread] : []),
    r.p95 <= 8 ? 'yes' : 'no',
  ]),
);
console.log(
  'CPU = the thread time (tdur) of every top-level task (ThreadControllerImpl::RunTask, outermost) on the page’s main thread from the task that dispatches the input until the one that dispatches the next, traced with only devtools.timeline and toplevel (DEVELOPERS.md). The render worker’s drawing is on its own thread and not counted.',
);
