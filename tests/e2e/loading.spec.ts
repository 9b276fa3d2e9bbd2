/**
 * The reading column comes first: a lesson's text is a small chunk pre-rendered by the build, so
 * a student on a slow network reads the first paragraph, formulas drawn, while three.js and
 * KaTeX's JS are still downloading.
 */
import { expect, LESSONS, test } from './fixtures';

/** How long the test holds back three.js and KaTeX's JS, in ms: a slow school network. */
const HOLD_MS = 2500;

for (const lesson of LESSONS) {
  test(`${lesson.id}: its first paragraph, with its formulas, shows before three.js and KaTeX’s JS have downloaded`, async ({
    page,
  }) => {
    // When the first paragraph of the text first had a box on screen (performance.now()), and
    // what the page showed at that moment: read then, not later, when a busy machine may have
    // let the held scripts through.
    await page.addInitScript(() => {
      const w = window as unknown as { __firstText?: number; __atFirstText?: unknown };
      const look = (): void => {
        const p = document.querySelector('.lesson-text .lesson-part p');
        if (w.__firstText !== undefined || !p || p.getBoundingClientRect().height === 0) return;
        w.__firstText = performance.now();
        const shown = (selector: string) =>
          (document.querySelector(selector)?.getBoundingClientRect().height ?? 0) > 0;
        w.__atFirstText = {
          mounted: document.querySelector('article[data-ready]') !== null,
          figureWaits: shown('.lesson-figure .stage-loading'),
          formula: shown('.lesson-text .katex-html'),
          preview: shown('.lesson-text .eqp-preview'),
        };
      };
      new MutationObserver(look).observe(document, { childList: true, subtree: true });
    });
    const held: string[] = [];
    // The context, not the page: the render worker fetches its own copy of three.js.
    await page.context().route(/\.js$/, async (route) => {
      const response = await route.fetch();
      const body = await response.body();
      // three.js registers itself as __THREE__; KaTeX's parser names its errors.
      if (body.includes('__THREE__') || body.includes('KaTeX parse error')) {
        held.push(new URL(route.request().url()).pathname);
        await new Promise((resolve) => setTimeout(resolve, HOLD_MS));
      }
      await route.fulfill({ response, body });
    });

    await page.goto(`./#/${lesson.id}`);
    await expect(page.locator('.lesson-text .lesson-part p').first()).toBeVisible();
    // When it showed, the lesson had not mounted and the figure was waiting for three.js, while
    // the prose's formulas were drawn and the panels showed their symbolic forms.
    expect(
      await page.evaluate(() => (window as unknown as { __atFirstText: unknown }).__atFirstText),
    ).toEqual({
      mounted: false,
      figureWaits: true,
      formula: true,
      preview: true,
    });

    await expect(page.locator(`article[data-lesson="${lesson.id}"]`)).toHaveAttribute(
      'data-ready',
      'true',
      { timeout: 30_000 },
    );
    expect(held.some((path) => /\.js$/.test(path))).toBe(true);
    const times = await page.evaluate((paths) => {
      const entries = performance.getEntriesByType('resource') as PerformanceResourceTiming[];
      const ends = entries
        .filter((e) => paths.some((p) => e.name.endsWith(p)))
        .map((e) => e.responseEnd);
      return {
        firstText: (window as unknown as { __firstText?: number }).__firstText ?? NaN,
        threeDone: Math.max(...ends),
      };
    }, held);
    test.info().annotations.push({
      type: 'timing',
      description: `${lesson.id}: first paragraph at ${times.firstText.toFixed(0)} ms, held scripts done at ${times.threeDone.toFixed(0)} ms`,
    });
    console.log(
      `${lesson.id}: first paragraph on screen at ${times.firstText.toFixed(0)} ms; three.js and KaTeX's JS downloaded at ${times.threeDone.toFixed(0)} ms`,
    );
    expect(times.firstText).toBeLessThan(times.threeDone);
    // The render worker may still be fetching a script held back above: let it go quietly.
    await page.context().unrouteAll({ behavior: 'ignoreErrors' });
  });
}
