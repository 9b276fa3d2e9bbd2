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

  test('dragging the tip of q moves q in the figure, its sliders, Eq 3 and the URL; a drag elsewhere turns the view', async ({
    page,
  }) => {
    await openLesson(page, 'cross-product');
    const handle = page.locator('.lesson-figure .drag-handle-q');
    await expect(handle).toBeVisible();
    const eq3 = panel(page, 'eq3').locator('.eqp-math .katex-html');
    const before = await eq3.textContent();
    const x1 = page.locator('input[name="q-x"]');
    const startX1 = await x1.inputValue();
    // The default state writes no settings into the link.
    expect(await page.evaluate(() => location.hash)).not.toContain('q=');
    const box = (await handle.boundingBox())!;
    const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    for (let i = 1; i <= 6; i++) await page.mouse.move(cx - 10 * i, cy + 8 * i);
    // Mid-drag: the handle follows the pointer.
    const mid = (await handle.boundingBox())!;
    expect(
      Math.hypot(mid.x + mid.width / 2 - (cx - 60), mid.y + mid.height / 2 - (cy + 48)),
    ).toBeLessThan(24);
    await page.mouse.up();
    await expect(eq3).not.toHaveText(before ?? '');
    await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/q=-?\d/);
    expect(await x1.inputValue()).not.toBe(startX1);
    await expect(panel(page, 'eq3').locator('.eqp-check')).toContainText('✓ holds');
    // Away from the handles, a drag turns the view and leaves q and r alone.
    const dragged = await settledHash(page);
    const canvas = (await page.locator('.lesson-figure canvas').boundingBox())!;
    const drawn = await frames(page);
    await page.mouse.move(canvas.x + 30, canvas.y + canvas.height - 30);
    await page.mouse.down();
    await page.mouse.move(canvas.x + 90, canvas.y + canvas.height - 40, { steps: 5 });
    await page.mouse.up();
    await expect.poll(() => frames(page)).toBeGreaterThan(drawn);
    expect(await settledHash(page)).toBe(dragged);
  });

  test('“Show r × q” turns the curl and the arrow over, keeps the choice in the link, and leaves the panels on q × r', async ({
    page,
  }) => {
    await openLesson(page, 'cross-product');
    const canvas = page.locator('.lesson-figure canvas');
    await expect(canvas).toHaveAttribute('aria-label', /curl from q to r.*q × r \(green\)/);
    const flip = page.getByRole('button', { name: 'Show r × q, the other order' });
    await flip.click();
    await expect(flip).toHaveAttribute('aria-pressed', 'true');
    await expect(canvas).toHaveAttribute('aria-label', /curl from r to q.*r × q \(green\)/);
    await expect(page.locator('.lesson-figure .cp-label', { hasText: 'r × q' })).toHaveCount(1);
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('flip=1');
    await expect(panel(page, 'eq3').locator('.eqp-check')).toContainText('✓ holds');
    // A preset changes the vectors, not the order.
    await page.getByRole('button', { name: 'Perpendicular' }).click();
    await expect(flip).toHaveAttribute('aria-pressed', 'true');
  });

  test('r set by length 2 and 30° from q lands there exactly; a zero q disables the angles with a message', async ({
    page,
  }) => {
    await openLesson(page, 'cross-product');
    await page.getByText('Set r by its length and its angle from q').click();
    const field = (name: string) =>
      page.locator(`.control-slider:has(input[name="${name}"]) input.control-number`);
    await field('r-length').fill('2');
    await field('r-length').press('Enter');
    await field('r-phi').fill('30');
    await field('r-phi').press('Enter');
    const geometric = panel(page, 'geometric').locator('.eqp-math .katex-html');
    // Aligned columns: the right sides read φ = 30.0°, then |q||r| cos φ with |r| = 2.00.
    await expect(geometric).toContainText('=30.0∘=0.524 rad');
    await expect(geometric).toContainText('⋅2.00⋅0.866');
    await expect(panel(page, 'geometric').locator('.eqp-check')).toContainText('✓ holds');
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('r=');
    await page.getByRole('button', { name: 'General' }).click();
    for (const axis of ['x', 'y', 'z']) {
      await field(`q-${axis}`).fill('0');
      await field(`q-${axis}`).press('Enter');
    }
    await expect(page.locator('.cp-polar .cp-help')).toContainText('q is zero');
    await expect(page.locator('input[name="r-phi"]')).toBeDisabled();
    await expect(page.locator('body')).not.toContainText('NaN');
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
    await expect(page.locator('.cp-note')).toContainText('parallel (φ = 0°)');
    for (const id of ['eq1-product', 'eq2', 'eq3', 'geometric', 'eq4', 'general'])
      await expect(panel(page, id).locator('.eqp-check')).toContainText('✓ holds');
  });

  test('scalar parts make Eq 2 and Eq 4 fail, as their pure-only precondition says', async ({
    page,
  }) => {
    await openLesson(page, 'cross-product', { query: 'a1=1&a2=2' });
    await expect(panel(page, 'eq2').locator('.eqp-check')).toContainText('✗ fails');
    await expect(panel(page, 'eq4').locator('.eqp-check')).toContainText('✗ fails');
    await expect(panel(page, 'eq4').locator('.eqp-notes')).toContainText('pure quaternions only');
    // The general product, with its scalar parts, still matches the Hamilton product.
    await expect(panel(page, 'general').locator('.eqp-check')).toContainText('✓ holds');
    await expect(panel(page, 'general').locator('.eqp-notes')).toContainText('gains a₁a₂');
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

  const stepPanel = (page: Page) => page.locator('.rp-step-panel .is-current figure.eqp');

  test('a line shown in symbols stays in symbols on the next step', async ({ page }) => {
    await openLesson(page, 'rotation-proof', { query: 'case=2&step=1' });
    await stepPanel(page).getByRole('button', { name: 'Symbolic' }).click();
    await page.getByRole('button', { name: 'Next step →' }).click();
    await expect(stepPanel(page)).toContainText('Case 2, line 2 of 6');
    await expect(stepPanel(page).getByRole('button', { name: 'Symbolic' })).toHaveAttribute(
      'aria-pressed',
      'true',
    );
  });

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

  test('λr with r⁻¹ gives r q r* and with r* λ² times it (P7); λ = 0 is refused at the field, and the keys step over it', async ({
    page,
  }) => {
    await openLesson(page, 'rotation-proof', {
      query: 'theta=45&u=0,0,1&q=1,0,0&lambda=2&eq=p7-scale',
    });
    const scaled = panel(page, 'p7-scale');
    await expect(scaled.locator('.eqp-label')).toHaveText('§3.3.4 λq');
    await expect(scaled.locator('.eqp-check')).toContainText('✓ holds');
    // q = i turned by 90° about k is j; with r* it is 4j, of length 4.
    await expect(scaled.locator('.eqp-notes')).toContainText('from length 1.00 to 4.00');
    const field = page.locator('.rp-lambda .control-number');
    const range = page.locator('input[name="lambda"]');
    await expect(field).toHaveValue('2.00');
    await field.fill('0');
    await field.press('Enter');
    const refusal = page.locator('.rp-lambda-error');
    await expect(refusal).toBeVisible();
    await expect(refusal).toContainText('λ = 0 is not allowed');
    await expect(refusal).toContainText('Still using λ = 2.');
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    await expect(scaled.locator('.eqp-check')).toContainText('✓ holds');
    await expect(scaled.locator('.eqp-notes')).toContainText('to 4.00');
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('lambda=2');
    // A new value takes the message away.
    await field.fill('0.05');
    await expect(refusal).toBeHidden();
    await field.press('Enter');
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('lambda=0.05');
    // The arrow keys cross 0 without landing on it.
    await range.focus();
    await page.keyboard.press('ArrowLeft');
    await expect(range).toHaveValue('-0.05');
    await expect(refusal).toContainText('steps over it, to λ = −0.05');
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('lambda=-0.05');
    // A step over 0 is a note on a value in use, not an error.
    await expect(refusal).toHaveAttribute('role', 'status');
    await expect(range).not.toHaveAttribute('aria-invalid', 'true');
    // A drag that stays on the 0 step sends 0 again and again: λ keeps the side it stepped to.
    for (let i = 0; i < 3; i += 1)
      await range.evaluate((input: HTMLInputElement) => {
        input.value = '0';
        input.dispatchEvent(new Event('input', { bubbles: true }));
      });
    await expect(range).toHaveValue('-0.05');
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('lambda=-0.05');
    await page.keyboard.press('ArrowLeft');
    await expect(refusal).toBeHidden();
    await expect(range).not.toHaveAttribute('aria-invalid', 'true');
    await expect(scaled.locator('.eqp-check')).toContainText('✓ holds');
    await expect(page.locator('body')).not.toContainText('NaN');
  });

  test('a link with λ = 0 is ignored with a notice, and λ stays 1', async ({ page }) => {
    await openLesson(page, 'rotation-proof', { query: 'lambda=0' });
    await expect(page.locator('.notice-url')).toContainText('Ignored lambda=0');
    await expect(page.locator('input[name="lambda"]')).toHaveValue('1');
    await expect(panel(page, 'p7-scale').locator('.eqp-check')).toContainText('✓ holds');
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

  test('Next step walks through ij = k and then ji = −k, each line checked, with the step in the URL', async ({
    page,
  }) => {
    await openLesson(page, 'algebra');
    const walk = page.locator('.lesson-text .al-walk');
    const next = walk.getByRole('button', { name: 'Next step →' });
    const previous = walk.getByRole('button', { name: '← Previous step' });
    const shown = walk.locator('.al-line:not(.is-hidden)');
    await expect(walk.locator('.al-walk-title')).toHaveText('Derivation 1 of 2: ij = k');
    await expect(shown).toHaveCount(1);
    await expect(previous).toHaveAttribute('aria-disabled', 'true');
    // By keyboard: the button keeps the focus from one step to the next.
    await next.focus();
    await page.keyboard.press('Enter');
    await page.keyboard.press('Enter');
    await expect(shown).toHaveCount(3);
    await expect(walk.locator('.al-line.is-current')).toContainText('associative');
    await expect(next).toBeFocused();
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('step=3');
    for (const line of await shown.all())
      await expect(line.locator('.al-line-check')).toContainText('✓ holds');
    await page.keyboard.press('Enter');
    await page.keyboard.press('Enter');
    await page.keyboard.press('Enter');
    await expect(walk.locator('.al-walk-title')).toHaveText('Derivation 2 of 2: ji = −k');
    await expect(walk.locator('.stepper-count')).toHaveText('Step 6 of 10');
    await previous.click();
    await expect(walk.locator('.al-walk-title')).toHaveText('Derivation 1 of 2: ij = k');
    await expect(shown).toHaveCount(5);
    await expect(shown.last()).toContainText('So ij = k');
  });

  test('a link to the walk’s last step opens ji = −k in full; a step past the end gets a notice', async ({
    page,
  }) => {
    await openLesson(page, 'algebra', { query: 'step=10' });
    const walk = page.locator('.lesson-text .al-walk');
    await expect(walk.locator('.al-line:not(.is-hidden)')).toHaveCount(5);
    await expect(walk.getByRole('button', { name: 'Next step →' })).toHaveAttribute(
      'aria-disabled',
      'true',
    );
    await openLesson(page, 'algebra', { query: 'step=40' });
    await expect(page.locator('.notice-url')).toContainText('step');
    await expect(page.locator('.lesson-text .al-walk .stepper-count')).toHaveText('Step 1 of 10');
  });

  test('picking a Table 1 entry derives it from Eq 1 and draws its factors and product in the figure', async ({
    page,
  }) => {
    await openLesson(page, 'algebra');
    const canvas = page.locator('.lesson-figure canvas');
    await page.locator('.al-cell[data-cell="ji"]').click();
    const table = panel(page, 'table1');
    await expect(table.locator('.eqp-notes')).toContainText('row j, column i is j·i = −k');
    await expect(table.locator('.eqp-math .katex-html')).toContainText('multiply on the left by');
    await expect(table.locator('.eqp-check')).toContainText('✓ holds');
    await expect(canvas).toHaveAttribute('aria-label', /j and i and their product ji = −k/);
    await expect(page.locator('.lesson-figure .al-cell-label.is-product')).toHaveText('ji = −k');
    await expect(page.locator('.lesson-figure .al-sbox')).toBeHidden();
    // The worked product fits its panel at 1280 px: no sideways scrolling.
    const math = table.locator('.eqp-math');
    await expect
      .poll(() => math.evaluate((e) => e.scrollWidth - e.clientWidth))
      .toBeLessThanOrEqual(0);
    // The same unit twice: no vector part, said so.
    await page.locator('.al-cell[data-cell="jj"]').click();
    await expect(page.locator('.lesson-figure .al-cell-label.is-product')).toHaveText(
      'jj = −1: no vector part',
    );
    // Any change to q brings q and r back, with their scalar parts.
    await page.getByLabel('q', { exact: true }).fill('1 + 2i');
    await expect(canvas).toHaveAttribute('aria-label', /The vector parts of q/);
    await expect(page.locator('.lesson-figure .al-sbox')).toBeVisible();
    await expect(page.locator('.lesson-figure .al-sbox')).toContainText('1.00');
  });

  test('focusing an element of Q8 highlights its cycle and spells out its powers', async ({
    page,
  }) => {
    await openLesson(page, 'algebra');
    const node = page.locator('.al-cycle g[data-element="−j"]');
    await node.focus();
    await expect(page.locator('.al-cycle-status')).toHaveText(
      'Powers of −j: −j, (−j)² = −1, (−j)³ = j, (−j)⁴ = 1. −j has order 4: it generates the cycle 1 → −j → −1 → j → 1.',
    );
    await expect(page.locator('.al-cycle path[data-cycle="j"].is-on')).toHaveCount(4);
    await expect(page.locator('.al-cycle path.is-on:not([data-cycle="j"])')).toHaveCount(0);
    await page.keyboard.press('Tab');
    await expect(page.locator('.al-cycle-status')).toContainText('Powers of');
    await expect(page.locator('.al-cycle-status')).not.toContainText('−j:');
  });

  test('the calculator shows S q, V q, q + r, q* and q⁻¹, and says q = 0 has no inverse', async ({
    page,
  }) => {
    await openLesson(page, 'algebra');
    const readout = page.locator('.al-readout');
    await expect(readout).toContainText('2i + 3j + 4k');
    await expect(readout).toContainText('−1 + 5i + 2j + 8k');
    await expect(readout).toContainText('1 − 2i − 3j − 4k');
    await page.getByLabel('q', { exact: true }).fill('0');
    await expect(readout).toContainText('none: q = 0 has no inverse');
    await expect(page.locator('body')).not.toContainText('NaN');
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
