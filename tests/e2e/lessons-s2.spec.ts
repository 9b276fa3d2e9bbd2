/**
 * Browser checks specific to the §2 lessons (algebra, cross-product, rotation-proof): controls move
 * the scene and the panel numbers, deep links from the errata page open the right case, and bad
 * input gets a message at the field without losing state.
 */
import type { Page } from '@playwright/test';
import { expect, openLesson, settledHash, test } from './fixtures';

/** Frames drawn so far, once there is a first one (a count of 0 would make "more" vacuous). */
const frames = async (page: Page): Promise<number> => {
  await page.locator('.lesson-figure .stage[data-frames]').waitFor();
  return Number(await page.locator('.lesson-figure .stage').getAttribute('data-frames'));
};

const panel = (page: Page, id: string) => page.locator(`.lesson-text figure.eqp[data-eq="${id}"]`);

type Box = { x: number; y: number; width: number; height: number };

test.describe('cross-product lesson', () => {
  test('with q = i and r = j, no vector’s label covers an axis’s label', async ({ page }) => {
    await openLesson(page, 'cross-product');
    await page.getByRole('button', { name: 'q = i, r = j' }).click();
    const box = (selector: string) =>
      page.locator(`.lesson-figure ${selector}`).first().boundingBox();
    await expect(page.locator('.lesson-figure .cp-label').first()).toBeVisible();
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('q=1,0,0');
    const labels = page.locator('.lesson-figure .cp-label:not(.cp-angle)');
    await expect(labels).toHaveCount(3);
    const overlap = (a: Box, b: Box) =>
      a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
    // Polled: the labels move with the frame that draws the preset, which may come after the URL.
    await expect
      .poll(async () => {
        const covered: string[] = [];
        for (const axis of ['i', 'j', 'k']) {
          const a = (await box(`.axis-${axis}`))!;
          for (const label of await labels.all()) {
            const b = (await label.boundingBox())!;
            if (overlap(a, b)) covered.push(`${await label.textContent()} over ${axis}`);
          }
        }
        return covered;
      })
      .toEqual([]);
  });

  test('a slider changes the scene, the Eq 3 numbers and the URL', async ({ page }) => {
    await openLesson(page, 'cross-product');
    const eq3 = panel(page, 'eq3');
    await expect(eq3.locator('.eqp-check')).toContainText('✓ holds');
    const before = await eq3.locator('.eqp-math').innerText();
    const drawn = await frames(page);
    const x1 = page.locator('input[name="q-x"]');
    await x1.focus();
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowLeft');
    await expect(eq3.locator('.eqp-math')).not.toHaveText(before);
    await expect.poll(() => frames(page)).toBeGreaterThan(drawn);
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('q=1.2,0.4,0.2');
    await expect(eq3.locator('.eqp-check')).toContainText('✓ holds');
  });

  test('the E6 deep link opens Eq 3 as printed on q = i, r = j, where it fails', async ({
    page,
  }) => {
    await openLesson(page, 'cross-product', { query: 'q=1,0,0&r=0,1,0&eq=eq3&printed=1' });
    const eq3 = panel(page, 'eq3');
    await expect(eq3).toHaveClass(/is-printed/);
    await expect(eq3.locator('.eqp-check')).toContainText('✗ fails by 2');
    await eq3.getByRole('button', { name: 'Show corrected' }).click();
    await expect(eq3.locator('.eqp-check')).toContainText('✓ holds');
  });

  test('parallel vectors give a clear note and a zero cross product, never NaN', async ({
    page,
  }) => {
    await openLesson(page, 'cross-product');
    await page.getByRole('button', { name: 'Parallel', exact: true }).click();
    await expect(page.locator('.cp-note')).toBeVisible();
    await expect(page.locator('.cp-note')).toContainText('q × r = 0');
    await expect(page.locator('.cp-readout')).toContainText('0 i + 0 j + 0 k');
    await expect(page.locator('body')).not.toContainText('NaN');
    for (const id of ['eq1-product', 'eq2', 'eq3', 'geometric', 'eq4'])
      await expect(panel(page, id).locator('.eqp-check')).toContainText('✓ holds');
  });

  test('scalar parts make Eq 2 and Eq 4 fail, as their pure-only precondition says', async ({
    page,
  }) => {
    await openLesson(page, 'cross-product', { query: 'a1=1&a2=2' });
    await expect(panel(page, 'eq2').locator('.eqp-check')).toContainText('✗ fails');
    await expect(panel(page, 'eq4').locator('.eqp-check')).toContainText('✗ fails');
    await expect(panel(page, 'eq4').locator('.eqp-notes')).toContainText('pure quaternions only');
  });
});

test.describe('rotation-proof lesson', () => {
  test('θ turns Rq by 2θ: the readout and the Thm 2.2.2 panel follow the slider', async ({
    page,
  }) => {
    await openLesson(page, 'rotation-proof', { query: 'theta=30&u=0,0,1&q=1,0,0' });
    const readout = page.locator('.rp-readout');
    await expect(readout).toContainText('60.0° (2θ = 60.0°)');
    const drawn = await frames(page);
    const theta = page.locator('input[name="theta"]');
    await theta.focus();
    for (let i = 0; i < 15; i++) await page.keyboard.press('ArrowRight');
    await expect(readout).toContainText('90.0° (2θ = 90.0°)');
    await expect(panel(page, 'thm222').locator('.eqp-math')).toContainText('45.0');
    await expect(panel(page, 'thm222').locator('.eqp-check')).toContainText('✓ holds');
    await expect.poll(() => frames(page)).toBeGreaterThan(drawn);
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('theta=45');
  });

  test('the case selector switches the figure; case 1 keeps q = u and waits with the q sliders', async ({
    page,
  }) => {
    await openLesson(page, 'rotation-proof');
    await page.getByRole('tab', { name: 'Case 1: q = u' }).click();
    await expect(page.getByRole('tab', { name: 'Case 1: q = u' })).toHaveAttribute(
      'aria-selected',
      'true',
    );
    await expect(page.locator('input[name="q-x"]')).toBeDisabled();
    await expect(page.locator('.rp-readout')).toContainText('none: this q lies along u');
    await expect(page.locator('.scene-label', { hasText: 'q = u' })).toBeVisible();
    await page.getByRole('tab', { name: 'Case 2: q ⟂ u' }).click();
    await expect(page.locator('input[name="q-x"]')).toBeEnabled();
    await expect(page.locator('.scene-label', { hasText: '2θ =' })).toBeVisible();
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('case=2');
  });

  test('the T3 deep link opens case 2, whose printed “R u” fails while R q holds', async ({
    page,
  }) => {
    await openLesson(page, 'rotation-proof', {
      query: 'theta=30&u=0,0,1&q=1,0,0&case=2&eq=thm222',
    });
    await expect(page.getByRole('tab', { name: 'Case 2: q ⟂ u' })).toHaveAttribute(
      'aria-selected',
      'true',
    );
    const case2 = panel(page, 'case2');
    await expect(case2.locator('.eqp-check')).toContainText('✓ holds');
    await case2.getByRole('button', { name: 'Show as printed' }).click();
    await expect(case2.locator('.eqp-check')).toContainText('✗ fails');
  });

  test('a zero axis in the link is ignored with a notice, and the lesson still works', async ({
    page,
  }) => {
    await openLesson(page, 'rotation-proof', { query: 'u=0,0,0&theta=45' });
    await expect(page.locator('.notice-url')).toContainText('u=0,0,0');
    await expect(page.locator('.rp-readout')).toContainText('(2θ = 90.0°)');
    await expect(page.locator('body')).not.toContainText('NaN');
  });

  const stepPanel = (page: Page) => page.locator('.rp-step-panel figure.eqp');

  test('Next and Previous step walk through a case: the panel, its check, the figure and the URL follow', async ({
    page,
  }) => {
    await openLesson(page, 'rotation-proof', { query: 'theta=30&u=0,0,1&q=1,0,0&case=2' });
    await expect(stepPanel(page)).toContainText('Case 2, line 1 of 6');
    await expect(stepPanel(page)).toContainText('Expand into four terms');
    await expect(page.locator('.scene-label.rp-term', { hasText: '−sin²θ uqu' })).toBeVisible();
    const drawn = await frames(page);
    const next = page.getByRole('button', { name: 'Next step →' });
    await next.click();
    await expect(stepPanel(page)).toContainText('Case 2, line 2 of 6');
    await expect(stepPanel(page).locator('.eqp-check')).toContainText('✓ holds');
    await expect(page.locator('.scene-label.rp-term', { hasText: 'u × q' })).toBeVisible();
    await expect(page.locator('.scene-label.rp-term', { hasText: '−sin²θ uqu' })).toBeHidden();
    await expect.poll(() => frames(page)).toBeGreaterThan(drawn);
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('step=2');
    for (let i = 0; i < 4; i++) await next.click();
    await expect(stepPanel(page)).toContainText('Case 2, line 6 of 6');
    await expect(next).toHaveAttribute('aria-disabled', 'true');
    await expect(page.locator('.scene-label.rp-term', { hasText: 'sin 2θ (u × q)' })).toBeVisible();
    await page.getByRole('button', { name: '← Previous step' }).click();
    await expect(stepPanel(page)).toContainText('The middle terms add');
    // A new case starts at its first line.
    await page.getByRole('tab', { name: 'Case 1: q = u' }).click();
    await expect(stepPanel(page)).toContainText('Case 1, line 1 of 3');
  });

  test('a link with case=2&step=3 reopens that line, and the tabs move with the arrow keys', async ({
    page,
  }) => {
    await openLesson(page, 'rotation-proof', { query: 'case=2&step=3' });
    await expect(stepPanel(page)).toContainText('qu = −u × q');
    await expect(stepPanel(page).locator('.eqp-check')).toContainText('✓ holds');
    const tab = page.getByRole('tab', { name: 'Case 2: q ⟂ u' });
    await tab.focus();
    await page.keyboard.press('ArrowRight');
    const three = page.getByRole('tab', { name: 'Case 3: any q' });
    await expect(three).toHaveAttribute('aria-selected', 'true');
    await expect(three).toBeFocused();
    await expect(stepPanel(page)).toContainText('Case 3, line 1 of 4');
  });

  test('−r leaves the image where it is, and the polar form reads it as 180° − θ about −u', async ({
    page,
  }) => {
    await openLesson(page, 'rotation-proof', { query: 'theta=30&u=0,0,1&q=1,0,0' });
    // The readout's rows: r, q, Rq, the turn.
    const r = page.locator('.rp-readout dd').nth(0);
    const image = page.locator('.rp-readout dd').nth(2);
    const before = await image.textContent();
    const rBefore = await r.textContent();
    const negate = page.getByRole('button', { name: 'Use −r' });
    await negate.click();
    await expect(negate).toHaveAttribute('aria-pressed', 'true');
    await expect(panel(page, 'thm221')).toContainText('150° about −u');
    await expect(panel(page, 'thm222').locator('.eqp-check')).toContainText('✓ holds');
    await expect(page.locator('.rp-cover-readout')).toContainText('−r sits at 420');
    await expect(r).not.toHaveText(rBefore ?? '');
    await expect(image).toHaveText(before ?? '');
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('neg=1');
  });

  test('a link’s θ above 180° is read as −r, with a note at the θ slider', async ({ page }) => {
    await openLesson(page, 'rotation-proof', { query: 'theta=210' });
    await expect(page.locator('.rp-theta .rp-help')).toContainText('read as −r with θ = 30°');
    await expect(page.getByRole('button', { name: 'Use −r' })).toHaveAttribute(
      'aria-pressed',
      'true',
    );
    await expect(page.locator('input[name="theta"]')).toHaveValue('30');
  });

  test('a non-pure u breaks the lines that need u pure, and the rotation is no longer one', async ({
    page,
  }) => {
    await openLesson(page, 'rotation-proof', { query: 'theta=35&case=1&step=2' });
    await expect(stepPanel(page).locator('.eqp-check')).toContainText('✓ holds');
    await page.getByRole('button', { name: 'Give u a scalar part (not pure)' }).click();
    await expect(stepPanel(page).locator('.eqp-check')).toContainText('✗ fails');
    await expect(stepPanel(page)).toContainText('uses u² = −1');
    await expect(panel(page, 'thm222').locator('.eqp-check')).toContainText('✗ fails');
    const length = page.locator('[data-live="lengthResidual"]');
    await expect(length).not.toHaveText(/^(0|−?0\.00)$/);
    await expect(page.locator('input[name="u-scalar"]')).toBeVisible();
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('nonpure=1');
    await expect(page.locator('body')).not.toContainText('NaN');
  });

  test('Play steps θ by 15° under reduced motion instead of sweeping it, and goes on past 180° with −r', async ({
    browser,
  }) => {
    const context = await browser.newContext({ reducedMotion: 'reduce' });
    const page = await context.newPage();
    await openLesson(page, 'rotation-proof', { query: 'theta=150' });
    const theta = page.locator('input[name="theta"]');
    await page.getByRole('button', { name: 'Play' }).click();
    await expect(theta).toHaveValue('165', { timeout: 5000 });
    await expect(theta).toHaveValue('0', { timeout: 5000 });
    await expect(page.getByRole('button', { name: 'Use −r' })).toHaveAttribute(
      'aria-pressed',
      'true',
    );
    await page.getByRole('button', { name: 'Pause' }).click();
    await context.close();
  });

  test('the polar form takes any typed quaternion, and refuses zero and bad text at the field', async ({
    page,
  }) => {
    await openLesson(page, 'rotation-proof');
    const field = page.getByLabel('p, any quaternion');
    const any = panel(page, 'polar-any');
    await field.fill('0 + 3i + 0j + 4k');
    await expect(any.locator('.eqp-math')).toContainText('5.00');
    await expect(any.locator('.eqp-check')).toContainText('✓ holds');
    await field.fill('0');
    await expect(page.getByText('p = 0 has no polar form')).toBeVisible();
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    await expect(any.locator('.eqp-math')).toContainText('5.00');
    await field.fill('1 + 2x');
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    await expect(page.locator('body')).not.toContainText('NaN');
  });
});

test.describe('algebra lesson', () => {
  test('typing a quaternion updates the products; bad text shows a message at the field and keeps q', async ({
    page,
  }) => {
    await openLesson(page, 'algebra');
    const field = page.getByLabel('q', { exact: true });
    const commute = panel(page, 'commute');
    await field.fill('i');
    await page.getByLabel('r', { exact: true }).fill('j');
    const shown = commute.locator('.eqp-math .katex-html');
    // qr = ij = k exactly. (A bare "1.00k" also matches the default state's "−1.00k", which let
    // the test read `before` too early, on a loaded machine.)
    await expect(shown).toContainText('=0+0i+0j+1.00k');
    await expect(page.locator('.al-readout')).toContainText('no: qr ≠ rq');
    const before = (await shown.textContent()) ?? '';
    // URL writes are coalesced (100 ms): wait for r = j to land before taking the hash to compare.
    const hash = await settledHash(page);
    await field.fill('2x + 3');
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    const message = page.locator(`#${await field.getAttribute('id')}-error`);
    await expect(message).toBeVisible();
    await expect(message).toContainText('is not a quaternion');
    await expect(shown).toHaveText(before);
    await expect(page.locator('.al-readout')).toContainText('no: qr ≠ rq');
    await page.waitForTimeout(200);
    expect(await page.evaluate(() => location.hash)).toBe(hash);
    // A number too large for a link (and whose products would overflow) is refused at the field,
    // with the range to use: nothing shows Infinity.
    await field.fill('1e308 1e308 0 0');
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    await expect(message).toContainText('between −1,000,000 and 1,000,000');
    await expect(shown).toHaveText(before);
    await expect(page.locator('.lesson-layout')).not.toContainText('Infinity');
    // Too large even for a double: the same range, not the parser's "below 1e308".
    await field.fill('1e400 + 2i');
    await expect(message).toContainText('between −1,000,000 and 1,000,000');
    await expect(message).not.toContainText('1e308');
    await field.fill('1 + 2i');
    await expect(field).not.toHaveAttribute('aria-invalid', 'true');
  });

  test('a coefficient slider moves the scene and the Def 2.0.1 numbers', async ({ page }) => {
    await openLesson(page, 'algebra');
    const def = panel(page, 'def201');
    const before = await def.locator('.eqp-math').innerText();
    const drawn = await frames(page);
    await page.locator('input[name="q-d"]').focus();
    await page.keyboard.press('ArrowRight');
    await expect(def.locator('.eqp-math')).not.toHaveText(before);
    await expect(page.getByLabel('q', { exact: true })).toHaveValue('1 + 2i + 3j + 4.1k');
    await expect.poll(() => frames(page)).toBeGreaterThan(drawn);
    // A value typed past the slider's end: the thumb stops there, the readout says the value.
    await page.getByLabel('q', { exact: true }).fill('10 + 2i + 3j + 4k');
    const a = page.locator('.control-slider:has(input[name="q-a"]) .control-value');
    await expect(a).toHaveText('10.0 (beyond the slider)');
    await expect(page.locator('input[name="q-a"]')).toHaveAttribute(
      'aria-valuetext',
      '10.0 (beyond the slider)',
    );
  });

  test('q = 0 says there is no inverse and Thm 2.1.1 as printed fails (E3), with no NaN', async ({
    page,
  }) => {
    await openLesson(page, 'algebra', {
      query: 'q=0,0,0,0&r=1,2,0,0&s=0,0,3,1&eq=thm211&printed=1',
    });
    const thm = panel(page, 'thm211');
    await expect(thm).toHaveClass(/is-printed/);
    await expect(thm.locator('.eqp-check')).toContainText('✗ fails');
    await thm.getByRole('button', { name: 'Show corrected' }).click();
    await expect(thm.locator('.eqp-check')).not.toContainText('✗');
    await expect(panel(page, 'conjugate').locator('.eqp-notes')).toContainText(
      'q = 0 has no inverse',
    );
    await expect(page.locator('body')).not.toContainText('NaN');
  });

  test('Table 1: picking k·i spells it out, and “show as printed” puts the paper’s −j back (E2)', async ({
    page,
  }) => {
    await openLesson(page, 'algebra', { query: 'cell=ij' });
    const ki = page.locator('.al-cell[data-cell="ki"]');
    await ki.click();
    await expect(ki).toHaveAttribute('aria-pressed', 'true');
    await expect(ki).toHaveText('j');
    const table = panel(page, 'table1');
    await expect(table.locator('.eqp-check')).toContainText('✓ holds');
    await table.getByRole('button', { name: 'Show as printed' }).click();
    await expect(ki).toHaveText('−j');
    await expect(ki).toHaveClass(/is-printed/);
    await expect(table.locator('.eqp-check')).toContainText('✗ fails by 2');
    // The grid is one tab stop; arrow keys move the pick.
    await ki.focus();
    await page.keyboard.press('ArrowRight');
    await expect(page.locator('.al-cell[data-cell="kj"]')).toBeFocused();
    await expect(page.locator('.al-cell[data-cell="kj"]')).toHaveText('i');
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('cell=kj');
    // Home and End go to the row's ends (with Ctrl, the grid's) and leave the page where it was.
    const scrolled = () => page.evaluate(() => scrollY);
    const before = await scrolled();
    await page.keyboard.press('Home');
    await expect(page.locator('.al-cell[data-cell="ki"]')).toBeFocused();
    await page.keyboard.press('End');
    await expect(page.locator('.al-cell[data-cell="kk"]')).toBeFocused();
    await page.keyboard.press('Control+Home');
    await expect(page.locator('.al-cell[data-cell="ii"]')).toBeFocused();
    await page.keyboard.press('Control+End');
    await expect(page.locator('.al-cell[data-cell="kk"]')).toBeFocused();
    expect(await scrolled()).toBe(before);
  });

  test('the E4 deep link shows a pair that commutes, and the preset finds another', async ({
    page,
  }) => {
    await openLesson(page, 'algebra', { query: 'q=0,1,0,0&r=1,0,0,0' });
    await expect(page.locator('.al-readout')).toContainText('yes: qr = rq');
    await page.getByRole('button', { name: 'Paper’s example' }).click();
    await expect(page.locator('.al-readout')).toContainText('no: qr ≠ rq');
    await page.getByRole('button', { name: 'A pair that commutes' }).click();
    await expect(page.locator('.al-readout')).toContainText('yes: qr = rq');
    await expect(panel(page, 'commute').locator('.eqp-check')).toContainText('✓ holds');
  });
});
