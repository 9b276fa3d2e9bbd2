/**
 * The figure and the control in use are on screen together: on a laptop, the controls scroll
 * under a figure that stays put; on a phone, a control reached with Tab lands below the pinned
 * figure, which can be folded away and keeps its size for the visit.
 */
import type { Page } from '@playwright/test';
import { expect, LESSONS, openLesson, test } from './fixtures';

const SIZES = [
  { width: 1280, height: 800 },
  { width: 1366, height: 768 },
  { width: 1440, height: 900 },
  { width: 390, height: 844 },
] as const;

/** The share of the canvas inside the viewport, and whether the focused control is all inside. */
function visibility(page: Page) {
  return page.evaluate(() => {
    const vw = innerWidth;
    const vh = innerHeight;
    const inside = (r: DOMRect) => {
      const w = Math.max(0, Math.min(r.right, vw) - Math.max(r.left, 0));
      const h = Math.max(0, Math.min(r.bottom, vh) - Math.max(r.top, 0));
      return (w * h) / Math.max(1, r.width * r.height);
    };
    const canvas = document.querySelector('.lesson-figure canvas')!.getBoundingClientRect();
    const focused = document.activeElement as HTMLElement;
    const r = focused.getBoundingClientRect();
    // Whole, to the pixel: layout in fractions of a pixel may end a box at 844.4 of 844.
    const whole = r.top >= -1 && r.left >= -1 && r.bottom <= vh + 1 && r.right <= vw + 1;
    return {
      canvas: inside(canvas),
      control: whole,
      name:
        (focused.getAttribute('aria-label') ??
          (focused.id && document.querySelector(`label[for="${focused.id}"]`)?.textContent) ??
          focused.textContent?.trim().slice(0, 40)) ||
        focused.tagName,
      inControls: Boolean(focused.closest('.lesson-controls')),
    };
  });
}

for (const size of SIZES) {
  test.describe(`at ${size.width}×${size.height}`, () => {
    test.use({ viewport: size });
    for (const lesson of LESSONS) {
      test(`${lesson.id}: every control reached with Tab is on screen whole, beside at least 60% of the figure`, async ({
        page,
      }) => {
        await openLesson(page, lesson.id);
        const first = page
          .locator('.lesson-controls')
          .locator('input, select, button, textarea, [tabindex="0"]')
          .first();
        await first.focus();
        const seen: string[] = [];
        for (let i = 0; i < 80; i++) {
          const v = await visibility(page);
          if (!v.inControls) break;
          seen.push(v.name);
          expect(v.control, `“${v.name}” is all on screen`).toBe(true);
          expect(v.canvas, `the figure beside “${v.name}” is on screen`).toBeGreaterThanOrEqual(
            0.6,
          );
          await page.keyboard.press('Tab');
        }
        expect(seen.length).toBeGreaterThan(0);
      });
    }
  });
}

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 } });
  test('the figure folds to a bar and back, and stays folded for the visit', async ({ page }) => {
    await openLesson(page, 'slerp');
    const figure = page.locator('.lesson-figure');
    const fold = page.getByRole('button', { name: 'Hide the 3D view' });
    const tall = (await figure.boundingBox())!.height;
    await fold.click();
    await expect(page.getByRole('button', { name: 'Show the 3D view' })).toHaveAttribute(
      'aria-expanded',
      'false',
    );
    expect((await figure.boundingBox())!.height).toBeLessThan(tall / 4);
    // Another lesson of the same visit opens with the figure folded.
    await page.locator('.pager-prev').click();
    await expect(page.locator('article[data-lesson="gimbal"]')).toHaveAttribute(
      'data-ready',
      'true',
    );
    await expect(page.getByRole('button', { name: 'Show the 3D view' })).toBeVisible();
    await page.getByRole('button', { name: 'Show the 3D view' }).click();
    await expect(page.getByRole('button', { name: 'Hide the 3D view' })).toHaveAttribute(
      'aria-expanded',
      'true',
    );
    expect((await page.locator('.lesson-figure').boundingBox())!.height).toBeGreaterThan(200);
  });
});
