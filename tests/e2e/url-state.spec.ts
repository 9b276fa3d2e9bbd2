/**
 * Lesson state lives in the hash: a copied link reproduces the view, and bad parameters are
 * ignored with a visible notice while the rest loads. Driven generically through each lesson's
 * first slider, so it holds for every lesson in the registry.
 */
import type { Page } from '@playwright/test';
import { expect, LESSONS, openLesson, settledHash, test } from './fixtures';

async function moveFirstSlider(page: Page): Promise<{ key: string; value: string; hash: string }> {
  const slider = page.locator('.lesson-controls input[type="range"]').first();
  await slider.focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  const hash = await settledHash(page);
  const params = new URLSearchParams(hash.slice(hash.indexOf('?') + 1));
  const [key, value] = [...params.entries()][0]!;
  return { key, value, hash };
}

async function sliderValues(page: Page): Promise<string[]> {
  return page
    .locator('.lesson-controls input[type="range"]')
    .evaluateAll((els) => els.map((el) => (el as HTMLInputElement).value));
}

for (const lesson of LESSONS) {
  test.describe(`lesson ${lesson.id}`, () => {
    test('mirrors its controls in the hash, and the copied link restores the same view', async ({
      page,
    }) => {
      await openLesson(page, lesson.id);
      const defaults = await sliderValues(page);
      const { hash } = await moveFirstSlider(page);
      const moved = await sliderValues(page);
      expect(moved).not.toEqual(defaults);
      expect(hash.startsWith(`#/${lesson.id}?`)).toBe(true);

      const copied = await page.evaluate(() => location.href);
      const fresh = await page.context().newPage();
      await fresh.goto(copied);
      await expect(fresh.locator(`article[data-lesson="${lesson.id}"]`)).toHaveAttribute(
        'data-ready',
        'true',
      );
      expect(await sliderValues(fresh)).toEqual(moved);
      await expect(fresh.locator('.notice-url')).toHaveCount(0);
      await fresh.close();
    });

    test('ignores a malformed or out-of-range parameter with a notice naming it, and loads the rest', async ({
      page,
    }) => {
      await openLesson(page, lesson.id);
      const defaults = await sliderValues(page);
      const { key, value } = await moveFirstSlider(page);
      const moved = await sliderValues(page);

      // Malformed: the parameter takes its default and the notice says what was expected.
      await page.goto('about:blank');
      await openLesson(page, lesson.id, { query: `${key}=abc` });
      await expect(page.locator('.notice-url')).toContainText(`Ignored ${key}=abc: expected`);
      expect((await sliderValues(page))[0]).toBe(defaults[0]);

      // Out of range.
      await page.goto('about:blank');
      await openLesson(page, lesson.id, { query: `${key}=99999999` });
      await expect(page.locator('.notice-url')).toContainText(`Ignored ${key}=99999999: expected`);

      // An unknown parameter next to a valid one: the valid one still loads.
      await page.goto('about:blank');
      await openLesson(page, lesson.id, { query: `${key}=${value}&bogus=1` });
      await expect(page.locator('.notice-url')).toContainText('Ignored bogus=1');
      expect((await sliderValues(page))[0]).toBe(moved[0]);
      await expect(page.locator('.notice-url')).not.toContainText(`Ignored ${key}=`);

      // Given twice: the first value that reads counts, and the notice names the other.
      await page.goto('about:blank');
      await openLesson(page, lesson.id, { query: `${key}=abc&${key}=${value}&${key}=${value}0` });
      await expect(page.locator('.notice-url')).toContainText(`Ignored ${key}=abc: expected`);
      await expect(page.locator('.notice-url')).toContainText(
        `Ignored ${key}=${value}0: this link already sets ${key}=${value}, which is used`,
      );
      expect((await sliderValues(page))[0]).toBe(moved[0]);
    });
  });
}

test('the Embed button gives an iframe snippet for the current view, state included', async ({
  page,
  context,
}) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const lesson = LESSONS[0]!;
  await openLesson(page, lesson.id);
  const { hash } = await moveFirstSlider(page);
  await page.getByRole('button', { name: 'Embed' }).click();
  await expect(page.getByRole('button', { name: 'Embed' })).toHaveAttribute(
    'aria-expanded',
    'true',
  );
  // The snippet takes its height from the preview once the preview has measured it.
  await expect(page.locator('.embed-height')).toContainText('Height');
  await page.getByRole('button', { name: 'Copy the snippet' }).click();
  const snippet = await page.locator('.embed-code').inputValue();
  const origin = new URL(page.url()).origin;
  expect(snippet).toContain(`<iframe src="${origin}/course/quaternions/?embed=1${hash}"`);
  expect(snippet).toContain(`title="${lesson.title} (Quaternion Lab)"`);
  await expect(page.locator('.tools-status')).toHaveText('Copied the embed snippet.');
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(snippet);
});

test('a link that changes only the state of the open lesson remounts it with that state', async ({
  page,
}) => {
  const lesson = LESSONS[0]!;
  await openLesson(page, lesson.id);
  const { key, value } = await moveFirstSlider(page);
  const moved = await sliderValues(page);
  await page.evaluate((id) => {
    location.hash = `#/${id}`;
  }, lesson.id);
  await expect.poll(async () => (await sliderValues(page))[0]).not.toBe(moved[0]);
  await page.evaluate(
    ([id, k, v]) => {
      location.hash = `#/${id}?${k}=${v}`;
    },
    [lesson.id, key, value] as const,
  );
  await expect.poll(async () => (await sliderValues(page))[0]).toBe(moved[0]);
});

test('a link to a tiny quaternion reproduces it exactly, and q q* shows its true, tiny value', async ({
  page,
}) => {
  await openLesson(page, 'algebra');
  const field = page.getByRole('textbox', { name: /^q\b/ }).first();
  await field.fill('1e-7 + 1e-7i');
  await field.press('Enter');
  const hash = await settledHash(page);
  expect(decodeURIComponent(hash)).toContain('q=1e-7,1e-7,0,0');
  // Opened again from the link: the same q, so an inverse, not "q = 0".
  await page.goto(`./${hash}`);
  await page.reload();
  await expect(page.locator('article[data-lesson="algebra"]')).toHaveAttribute(
    'data-ready',
    'true',
  );
  const panel = page.locator('[data-eq="conjugate"]').first();
  await panel.scrollIntoViewIfNeeded();
  await expect(panel).not.toContainText('no inverse');
  await expect(panel.locator('.katex-html').first()).toContainText('2.00×10−14');
});

test('a link with at= opens the lesson at that section, and an at= the lesson lacks names the ones it has', async ({
  page,
}) => {
  await openLesson(page, 'slerp', { query: 'at=slerp-degenerate' });
  const heading = page.locator('.lesson-text #slerp-degenerate');
  await expect(heading).toBeInViewport();
  await expect(heading).toBeFocused();
  await expect(page.locator('.notice-url')).toHaveCount(0);

  await page.goto('about:blank');
  await openLesson(page, 'slerp', { query: 'at=no-such-part' });
  await expect(page.locator('.notice-url')).toContainText(
    "Ignored at=no-such-part: expected one of this lesson's sections: slerp-graphics, slerp-animation",
  );
  // Nothing scrolled: the lesson opens at its top.
  expect(await page.evaluate(() => window.scrollY)).toBe(0);
});
