/** Embed mode in a course page served from another sub-path of the same host. */
import { expect, LESSONS, settledHash, test } from './fixtures';

for (const lesson of LESSONS) {
  test(`embeds ${lesson.id} in a 320 px iframe: scene and controls, no site navigation, no horizontal scroll`, async ({
    page,
    problems,
  }) => {
    const src = `/course/quaternions/?embed=1#/${lesson.id}`;
    await page.goto(`/course/host.html?width=320&src=${encodeURIComponent(src)}`);
    const frame = page.frameLocator('#lesson');
    await expect(frame.locator(`article[data-lesson="${lesson.id}"]`)).toHaveAttribute(
      'data-ready',
      'true',
    );
    await expect(frame.locator('.site-header')).toHaveCount(0);
    await expect(frame.locator('.site-footer')).toHaveCount(0);
    await expect(frame.locator('.lesson-text')).toHaveCount(0);
    await expect(frame.locator('.lesson-figure canvas')).toHaveCount(1);
    await expect(
      frame
        .locator('.lesson-controls input, .lesson-controls button, .lesson-controls select')
        .first(),
    ).toBeVisible();
    const open = frame.getByRole('link', { name: /open full lesson/i });
    await expect(open).toHaveAttribute('target', '_blank');
    const href = await open.getAttribute('href');
    expect(new URL(href!).pathname).toBe('/course/quaternions/');
    expect(new URL(href!).search).toBe('');
    expect(new URL(href!).hash).toBe(`#/${lesson.id}`);

    const inner = page.frames().find((f) => f.url().includes('embed=1'))!;
    const overflow = await inner.evaluate(
      () => document.documentElement.scrollWidth - document.documentElement.clientWidth,
    );
    expect(overflow).toBeLessThanOrEqual(0);
    const width = await inner.evaluate(() => document.documentElement.clientWidth);
    expect(width).toBe(320);
    expect(problems.errors).toEqual([]);
  });
}

test('an embedded view keeps its state, and the full-lesson link carries it', async ({ page }) => {
  const lesson = LESSONS[LESSONS.length - 1]!;
  // Find a valid state by moving the first slider on the full page.
  await page.goto(`./#/${lesson.id}`);
  await expect(page.locator(`article[data-lesson="${lesson.id}"]`)).toHaveAttribute(
    'data-ready',
    'true',
  );
  const slider = page.locator('.lesson-controls input[type="range"]').first();
  await slider.focus();
  await page.keyboard.press('ArrowRight');
  const hash = await settledHash(page);
  const value = await slider.inputValue();

  const src = `/course/quaternions/?embed=1${hash}`;
  await page.goto(`/course/host.html?width=480&src=${encodeURIComponent(src)}`);
  const frame = page.frameLocator('#lesson');
  await expect(frame.locator(`article[data-lesson="${lesson.id}"]`)).toHaveAttribute(
    'data-ready',
    'true',
  );
  await expect(frame.locator('.lesson-controls input[type="range"]').first()).toHaveValue(value);
  const href = await frame.getByRole('link', { name: /open full lesson/i }).getAttribute('href');
  expect(new URL(href!).hash).toBe(hash);
});
