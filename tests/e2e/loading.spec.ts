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
    // When the first paragraph of the text first had a box on screen (performance.now()).
    await page.addInitScript(() => {
      const w = window as unknown as { __firstText?: number };
      const look = (): void => {
        const p = document.querySelector('.lesson-text .lesson-part p');
        if (w.__firstText === undefined && p && p.getBoundingClientRect().height > 0)
          w.__firstText = performance.now();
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
    // The three.js chunks are still on their way: the lesson has not mounted, the figure waits.
    await expect(page.locator(`article[data-lesson="${lesson.id}"]`)).not.toHaveAttribute(
      'data-ready',
      /./,
    );
    await expect(page.locator('.lesson-figure .stage-loading')).toBeVisible();
    // The prose's formulas are already drawn, and the panels show their symbolic forms.
    await expect(page.locator('.lesson-text .katex-html').first()).toBeVisible();
    await expect(page.locator('.lesson-text .eqp-preview').first()).toBeVisible();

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
  });
}
