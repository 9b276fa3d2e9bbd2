/**
 * Shared fixtures for the browser tests: every page records console errors, uncaught exceptions
 * and failed requests, and a test fails if any occurred (unless it opts out with `allowErrors`).
 */
import { test as base, expect, type Page } from '@playwright/test';
import AxeBuilder from '@axe-core/playwright';
import { lessons } from '../../src/lessons/registry';

export { expect };
export const LESSONS = lessons.map(({ id, title, section, summary }) => ({
  id,
  title,
  section,
  summary,
}));

export interface PageProblems {
  readonly errors: string[];
  readonly failedRequests: string[];
  /** Stop checking problems for this test (e.g. a test that makes requests fail on purpose). */
  allow(): void;
}

export const test = base.extend<{ problems: PageProblems }>({
  problems: async ({ page }, use) => {
    const errors: string[] = [];
    const failedRequests: string[] = [];
    let allowed = false;
    page.on('console', (message) => {
      if (message.type() === 'error') errors.push(`console.error: ${message.text()}`);
    });
    page.on('pageerror', (error) => errors.push(`uncaught: ${error.message}`));
    page.on('request', (request) => {
      const url = new URL(request.url());
      // Everything is bundled: no fonts, scripts or images from another host.
      if (/^https?:$/.test(url.protocol) && url.hostname !== '127.0.0.1') {
        failedRequests.push(`request to another host: ${request.url()}`);
      }
    });
    page.on('requestfailed', (request) => {
      failedRequests.push(
        `${request.method()} ${request.url()}: ${request.failure()?.errorText ?? 'failed'}`,
      );
    });
    page.on('response', (response) => {
      if (response.status() >= 400) failedRequests.push(`${response.status()} ${response.url()}`);
    });
    await use({
      errors,
      failedRequests,
      allow: () => {
        allowed = true;
      },
    });
    if (!allowed) {
      expect(errors, 'the page logged no errors').toEqual([]);
      expect(failedRequests, 'every request succeeded').toEqual([]);
    }
  },
});

/** Opens a lesson (optionally with state or embed mode) and waits until it has mounted. */
export async function openLesson(
  page: Page,
  id: string,
  options: { query?: string; embed?: boolean } = {},
): Promise<void> {
  const search = options.embed ? '?embed=1' : '';
  const query = options.query ? `?${options.query}` : '';
  await page.goto(`./${search}#/${id}${query}`);
  await expect(page.locator(`article[data-lesson="${id}"]`)).toHaveAttribute('data-ready', 'true');
}

/** axe-core violations with impact serious or critical, as readable lines. */
export async function seriousA11yViolations(page: Page, within?: string): Promise<string[]> {
  // label-content-name-mismatch (WCAG 2.5.3) is experimental in axe, so off unless asked for.
  const builder = new AxeBuilder({ page }).options({
    rules: { 'label-content-name-mismatch': { enabled: true } },
  });
  const results = await (within ? builder.include(within) : builder).analyze();
  return results.violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map(
      (v) =>
        `${v.impact} ${v.id}: ${v.help} (${v.nodes.map((n) => n.target.join(' ')).join('; ')})`,
    );
}

/**
 * PNGs decoded in the page itself (so no PNG library is needed), then summed up there: with one
 * image, its distinct colours (counted up to 65; a blank canvas has one) and its strongly coloured
 * pixels (max − min channel over 60: the scenes' axes and objects are, the figure's background,
 * its grey buttons and a blank canvas are not); with two of the same size, the pixels that differ
 * at all and the largest difference of any channel (0 to 255).
 */
async function inPage(
  page: Page,
  pngs: readonly Buffer[],
): Promise<{
  colours: number;
  saturated: number;
  differing: number;
  worst: number;
  pixels: number;
}> {
  return page.evaluate(
    async (images) => {
      const read = async (base64: string): Promise<Uint8ClampedArray> => {
        const image = new Image();
        image.src = `data:image/png;base64,${base64}`;
        await image.decode();
        const canvas = document.createElement('canvas');
        canvas.width = image.width;
        canvas.height = image.height;
        const ctx = canvas.getContext('2d');
        if (!ctx) throw new Error('no 2D context');
        ctx.drawImage(image, 0, 0);
        return ctx.getImageData(0, 0, canvas.width, canvas.height).data;
      };
      const [x, y] = await Promise.all(images.map(read));
      const colours = new Set<number>();
      let saturated = 0;
      let differing = 0;
      let worst = 0;
      for (let i = 0; i < x!.length; i += 4) {
        const r = x![i] ?? 0;
        const g = x![i + 1] ?? 0;
        const b = x![i + 2] ?? 0;
        if (colours.size <= 64) colours.add((r << 16) | (g << 8) | b);
        if (Math.max(r, g, b) - Math.min(r, g, b) > 60) saturated += 1;
        if (!y) continue;
        let d = 0;
        for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs((x![i + c] ?? 0) - (y[i + c] ?? 0)));
        if (d > 0) differing += 1;
        worst = Math.max(worst, d);
      }
      return { colours: colours.size, saturated, differing, worst, pixels: x!.length / 4 };
    },
    pngs.map((png) => png.toString('base64')),
  );
}

/** How two screenshots of the same size differ (see {@link inPage}). */
export async function pixelDifference(
  page: Page,
  a: Buffer,
  b: Buffer,
): Promise<{ differing: number; worst: number; pixels: number }> {
  const { differing, worst, pixels } = await inPage(page, [a, b]);
  return { differing, worst, pixels };
}

/** The number of distinct colours (up to 65) in a screenshot of `selector`. */
export async function distinctColours(page: Page, selector: string): Promise<number> {
  return (await inPage(page, [await page.locator(selector).first().screenshot()])).colours;
}

/** The number of strongly coloured pixels in a PNG (see {@link inPage}). */
export async function saturatedPixels(page: Page, png: Buffer): Promise<number> {
  return (await inPage(page, [png])).saturated;
}

/** True when the document is wider than the viewport (horizontal scrolling). */
export async function horizontalOverflow(page: Page): Promise<number> {
  return page.evaluate(
    () => document.documentElement.scrollWidth - document.documentElement.clientWidth,
  );
}

/**
 * Line breaks that tear punctuation from a formula, in the blocks of prose under `scope`: a line
 * that starts with a closing mark (".", ",", ")", "”"…) right after maths, or ends with an
 * opening one ("(", "“") right before maths. Each KaTeX block counts as one item, like a word.
 * Every block is laid out first, including those `content-visibility` has not reached yet.
 * `formulas` counts the inline formulas looked at, so that a test can tell that it saw some.
 */
export async function tornPunctuation(
  page: Page,
  scope = '.lesson-text',
): Promise<{ torn: string[]; formulas: number }> {
  await page.addStyleTag({
    content: '.lesson-text :is(p, li, .eqp) { content-visibility: visible !important; }',
  });
  return page.evaluate(async (scope) => {
    await document.fonts.ready;
    const CLOSING = /[.,;:!?)\]’”…]/;
    const OPENING = /[([‘“]/;
    type Item = { text: string; math: boolean; top: number; bottom: number };
    const torn: string[] = [];
    const formulas = new Set<Element>();
    for (const block of document.querySelectorAll(`${scope} :is(p, li, h2, h3)`)) {
      if (block.closest('.eqp')) continue;
      const items: Item[] = [];
      const walk = (node: Node): void => {
        if (node instanceof Element) {
          if (node.matches('.katex-mathml, .katex-display, .eqp')) return;
          if (node.matches('.katex-base')) {
            const r = node.getBoundingClientRect();
            const formula = node.closest('.katex');
            if (formula) formulas.add(formula);
            if (r.width > 0)
              items.push({
                text: node.textContent ?? '',
                math: true,
                top: r.top,
                bottom: r.bottom,
              });
            return;
          }
          for (const child of node.childNodes) walk(child);
          return;
        }
        if (node.nodeType !== Node.TEXT_NODE) return;
        const data = (node as Text).data;
        const range = document.createRange();
        for (let i = 0; i < data.length; i++) {
          if (/\s/.test(data[i]!)) continue;
          range.setStart(node, i);
          range.setEnd(node, i + 1);
          const r = range.getClientRects()[0];
          if (r) items.push({ text: data[i]!, math: false, top: r.top, bottom: r.bottom });
        }
      };
      walk(block);
      for (let i = 1; i < items.length; i++) {
        const [before, item] = [items[i - 1]!, items[i]!];
        if (item.top < before.bottom - 1) continue; // the same line
        const where = `${block.textContent?.slice(0, 40)}…`;
        if (before.math && !item.math && CLOSING.test(item.text))
          torn.push(`“${item.text}” starts a line after maths in “${where}”`);
        if (item.math && !before.math && OPENING.test(before.text))
          torn.push(`“${before.text}” ends a line before maths in “${where}”`);
      }
    }
    return { torn, formulas: formulas.size };
  }, scope);
}

/** The hash once the lesson's (coalesced) state writes have landed and it stops changing. */
export async function settledHash(page: Page): Promise<string> {
  let previous = '';
  await expect
    .poll(
      async () => {
        const hash = await page.evaluate(() => location.hash);
        const stable = hash === previous && hash.includes('?');
        previous = hash;
        return stable;
      },
      // Longer than the URL's rest delay (URL_REST_MS, 250 ms), so two equal reads mean settled.
      { intervals: [300, 300, 300, 400] },
    )
    .toBe(true);
  return previous;
}
