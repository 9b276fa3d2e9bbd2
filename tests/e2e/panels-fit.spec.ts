/**
 * Equations fit their panels: a formula a little too wide is drawn smaller, one much too wide is
 * broken over lines at its relations, and only what is wider even then would scroll sideways. At
 * 1280 px and on a 390 px phone no panel scrolls, so none hides its result.
 */
import type { Page } from '@playwright/test';
import { expect, LESSONS, openLesson, test } from './fixtures';

/** Every panel of the page, scrolled into view in turn so it is laid out and fitted. */
async function overflowing(page: Page): Promise<{ id: string; hidden: number }[]> {
  const count = await page.locator('.eqp .eqp-math').count();
  const wide: { id: string; hidden: number }[] = [];
  for (let i = 0; i < count; i++) {
    const math = page.locator('.eqp .eqp-math').nth(i);
    await math.scrollIntoViewIfNeeded();
    // The fit runs after a frame, and may take a second frame to break lines.
    await page.waitForTimeout(250);
    const m = await math.evaluate((el) => ({
      id: el.closest('.eqp')?.getAttribute('data-eq') ?? '?',
      scroll: el.scrollWidth,
      client: el.clientWidth,
    }));
    if (m.scroll > m.client) wide.push({ id: m.id, hidden: 1 - m.client / m.scroll });
  }
  return wide;
}

test.describe('at 1280×800', () => {
  test.use({ viewport: { width: 1280, height: 800 } });
  for (const lesson of LESSONS) {
    test(`${lesson.id}: no equation panel scrolls sideways`, async ({ page }) => {
      await openLesson(page, lesson.id);
      expect(await overflowing(page)).toEqual([]);
    });
  }
});

test.describe('at 390×844', () => {
  test.use({ viewport: { width: 390, height: 844 } });
  test('no equation panel of any lesson scrolls sideways, so none hides its result', async ({
    page,
  }) => {
    test.setTimeout(240_000);
    const wide: { id: string; hidden: number }[] = [];
    for (const lesson of LESSONS) {
      await openLesson(page, lesson.id);
      for (const w of await overflowing(page)) wide.push({ ...w, id: `${lesson.id} ${w.id}` });
    }
    expect(wide).toEqual([]);
  });
});
