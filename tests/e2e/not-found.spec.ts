/** Unknown routes get a friendly page with a way home. */
import { expect, seriousA11yViolations, test, tornPunctuation } from './fixtures';

test('an unknown route shows a friendly not-found page with a link home', async ({ page }) => {
  await page.goto('./#/no-such-lesson');
  await expect(page.locator('h1')).toHaveText('Page not found');
  await expect(page.locator('.not-found code')).toHaveText('#/no-such-lesson');
  await expect(page).toHaveTitle(/not found/i);
  expect(await seriousA11yViolations(page)).toEqual([]);
  await page.getByRole('link', { name: 'Go to the home page' }).click();
  await expect(page.locator('h1')).toHaveText('Rotations in 3 Dimensions with Quaternions');
});

test('the errata route loads its page lazily', async ({ page }) => {
  await page.goto('./#/errata');
  await expect(page.locator('h1')).toContainText('Errata');
  await expect(page).toHaveTitle(/Errata/);
});

test('the errata page never tears punctuation from a formula at a line break', async ({ page }) => {
  for (const width of [1280, 390]) {
    await page.setViewportSize({ width, height: 844 });
    await page.goto('./#/errata');
    await expect(page.locator('.errata-prose').first()).toBeVisible();
    const { torn, formulas } = await tornPunctuation(page, '.errata-page');
    expect(formulas, 'inline formulas in the entries').toBeGreaterThan(10);
    expect(torn, `at ${width} px`).toEqual([]);
  }
});
