/**
 * Browser checks specific to the §3 (euler-matrices) and §4.1 (gimbal) lessons: the drawn airplane
 * is the math module's rotation, −q does not move it, gimbal lock makes α and γ do the same thing,
 * and every errata deep link into these lessons opens on its case with the panel showing it.
 */
import type { Page } from '@playwright/test';
import { deepLink, ERRATA } from '../../src/equations';
import { fromEuler, toMatrix } from '../../src/math';
import type { EulerSequence } from '../../src/math';
import { expect, openLesson, seriousA11yViolations, settledHash, test } from './fixtures';

const DEG = Math.PI / 180;

async function drawnMatrix(page: Page): Promise<number[]> {
  const text = await page.locator('.lesson-figure .stage').getAttribute('data-model-matrix');
  expect(text, 'the figure reports the drawn model matrix').toBeTruthy();
  return text!.split(',').map(Number);
}

function expectMatrix(actual: readonly number[], expected: readonly number[], tol = 1e-6): void {
  expect(actual).toHaveLength(9);
  const worst = Math.max(...actual.map((v, i) => Math.abs(v - expected[i]!)));
  expect(worst, `|drawn − expected| = ${worst}`).toBeLessThan(tol);
}

const reference = (angles: readonly number[], seq: EulerSequence) =>
  toMatrix(
    fromEuler(
      angles.map((a) => a * DEG),
      seq,
    ),
  );

test.describe('lesson euler-matrices', () => {
  test('a ZYX link names its angles yaw, pitch, roll, and an older phi/theta2/psi link is read in order, with a note', async ({
    page,
  }) => {
    await openLesson(page, 'euler-matrices', { query: 'seq=ZYX&phi=10&theta2=80&psi=-20' });
    const note = page.locator('.euler-link-note');
    await expect(note).toContainText('ψ = 10°, θ = 80°, φ = −20°');
    const yaw = page.getByRole('slider', { name: 'ψ about z', exact: true });
    await expect(yaw).toHaveValue('10');
    await expect(page.getByRole('slider', { name: 'θ about y′', exact: true })).toHaveValue('80');
    expectMatrix(await drawnMatrix(page), reference([10, 80, -20], 'ZYX'));
    await yaw.focus();
    await page.keyboard.press('ArrowRight');
    await expect(note).toHaveCount(0);
    const hash = await settledHash(page);
    const params = new URLSearchParams(hash.split('?')[1]);
    expect([params.get('yaw'), params.get('pitch'), params.get('roll')]).toEqual([
      '11',
      '80',
      '-20',
    ]);
    expect(params.has('phi') || params.has('theta2') || params.has('psi')).toBe(false);
  });

  test('draws the airplane with the math module’s matrix for each sequence', async ({ page }) => {
    await openLesson(page, 'euler-matrices', { query: 'phi=30&theta2=50&psi=70' });
    expectMatrix(await drawnMatrix(page), reference([30, 50, 70], 'ZXZ'));
    await page.getByLabel('Order of the three turns').selectOption('XYZ');
    await expect(page.locator('.lesson-controls label', { hasText: 'α about x' })).toBeVisible();
    expectMatrix(await drawnMatrix(page), reference([30, 50, 70], 'XYZ'));
    const first = page.locator('.lesson-controls input[type="range"]').first();
    await first.focus();
    for (let i = 0; i < 5; i += 1) await page.keyboard.press('ArrowRight');
    await expect(first).toHaveValue('35');
    expectMatrix(await drawnMatrix(page), reference([35, 50, 70], 'XYZ'));
  });

  test('applying −q leaves the airplane exactly where it was (E12)', async ({ page }) => {
    await openLesson(page, 'euler-matrices', { query: 'phi=30&theta2=50&psi=70' });
    const before = await drawnMatrix(page);
    const toggle = page.getByRole('button', { name: 'Apply −q' });
    await toggle.click();
    await expect(toggle).toHaveAttribute('aria-pressed', 'true');
    await expect(page.locator('.lesson-status')).toContainText('has not moved');
    expectMatrix(await drawnMatrix(page), before, 1e-12);
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('neg=1');
    const neg = page.locator('[data-eq="s33-neg"]');
    await expect(neg.locator('.eqp-check')).toContainText('✓ holds');
    await neg.getByRole('button', { name: 'Show as printed' }).click();
    await expect(neg.locator('.eqp-check')).toContainText('✗ fails');
  });

  test('opens R_z as printed at 30° from the E7 link and shows it failing there but not at 180°', async ({
    page,
  }) => {
    await openLesson(page, 'euler-matrices', { query: 'theta=30&eq=s31-rz&printed=1' });
    const rz = page.locator('[data-eq="s31-rz"]');
    await expect(rz).toHaveClass(/is-printed/);
    await expect(rz.locator('.eqp-check')).toContainText('✗ fails');
    // The note under the panel says what the check shows, not that it always fails.
    const note = rz.locator('.eqp-erratum');
    await expect(note).toContainText('the check shows it failing for these numbers');
    await page.getByRole('button', { name: 'θ = 180° (the paper’s example)' }).click();
    await expect(rz.locator('.eqp-check')).toContainText('✓ holds');
    await expect(note).not.toContainText('failing');
    await expect(note).toContainText('happens to hold for these numbers');
  });

  test('the “See E7 at θ = 30°” link keeps the airplane’s angles and opens R_z as printed', async ({
    page,
  }) => {
    await openLesson(page, 'euler-matrices', { query: 'theta=180&phi=10&theta2=20&psi=30' });
    await page.getByRole('link', { name: 'See E7 at θ = 30°' }).click();
    const rz = page.locator('[data-eq="s31-rz"]');
    await expect(rz).toHaveClass(/is-printed/);
    await expect(rz.locator('.eqp-check')).toContainText('✗ fails');
    expectMatrix(await drawnMatrix(page), reference([10, 20, 30], 'ZXZ'));
  });

  test('a zero axis shows a message at the field and keeps the last valid axis', async ({
    page,
  }) => {
    await openLesson(page, 'euler-matrices', { query: 'alpha=90&axis=1,0,0' });
    const field = page.getByLabel('Axis β');
    await field.fill('0, 0, 0');
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    await expect(page.locator('.control-axis .control-error')).toContainText('no direction');
    await expect(page.locator('.control-axis .control-error')).toContainText(
      'Still using 1, 0, 0.',
    );
    const panel = page.locator('[data-eq="s31-axis-angle"]');
    await expect(panel.locator('.eqp-check')).toContainText('✓ holds');
    await expect(panel).not.toContainText('NaN');
    await field.fill('0, 1, 0');
    await expect(field).not.toHaveAttribute('aria-invalid', 'true');
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('axis=0,1,0');
  });

  test('“Use the airplane’s rotation” fills in the axis–angle of the model', async ({ page }) => {
    await openLesson(page, 'euler-matrices', { query: 'seq=XYZ&phi=0&theta2=0&psi=90' });
    await page.getByRole('button', { name: 'Use the airplane’s rotation' }).click();
    await expect(page.getByLabel('Axis β')).toHaveValue('0, 0, 1');
    await expect(page.getByRole('slider', { name: 'Angle α', exact: true })).toHaveValue('90');
  });

  test('offers all 12 orders, the paper’s ZXZ and XYZ first', async ({ page }) => {
    await openLesson(page, 'euler-matrices');
    const options = await page
      .getByLabel('Order of the three turns')
      .locator('option')
      .evaluateAll((els) => els.map((el) => (el as HTMLOptionElement).value));
    expect(options).toHaveLength(12);
    expect(options.slice(0, 2)).toEqual(['ZXZ', 'XYZ']);
    expect(new Set(options).size).toBe(12);
  });

  test('switching to extrinsic keeps the airplane still, rewrites the angles and says zyx in the link', async ({
    page,
  }) => {
    await openLesson(page, 'euler-matrices', { query: 'seq=XYZ&phi=30&theta2=50&psi=70' });
    const before = await drawnMatrix(page);
    await page.getByLabel('Turn about').selectOption('extrinsic');
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('seq=xyz');
    await expect(
      page.locator('.lesson-controls label', { hasText: 'α about fixed x' }),
    ).toBeVisible();
    // The same orientation, to the 0.01° the link keeps.
    expectMatrix(await drawnMatrix(page), before, 5e-4);
    const first = page.locator('.lesson-controls input[type="range"]').first();
    expect(Number(await first.inputValue())).not.toBe(30);
    // The identity panel holds for the new reading.
    const panel = page.locator('[data-eq="convention"]');
    await expect(panel.locator('.eqp-check')).toContainText('✓ holds');
    await expect(panel).toContainText('xyz');
  });

  test('passive turns the frame and not the airplane, and the matrix beside it is Rᵀ', async ({
    page,
  }) => {
    await openLesson(page, 'euler-matrices', { query: 'phi=30&theta2=50&psi=70' });
    await page.getByLabel('What turns').selectOption('passive');
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('passive=1');
    expectMatrix(await drawnMatrix(page), [1, 0, 0, 0, 1, 0, 0, 0, 1], 1e-9);
    const key = page.locator('.lesson-keypanels [data-eq="key-r"]');
    await expect(key).toContainText('passive');
    await expect(key.locator('.eqp-check')).toContainText('✓ holds');
  });

  test('Next turn makes the turns one at a time, and the link keeps the step', async ({ page }) => {
    await openLesson(page, 'euler-matrices', { query: 'phi=30&theta2=50&psi=70&step=0' });
    expectMatrix(await drawnMatrix(page), [1, 0, 0, 0, 1, 0, 0, 0, 1], 1e-9);
    await expect(page.locator('.euler-turns .stepper-count')).toHaveText('Turns made: 0 of 3');
    await page.getByRole('button', { name: 'Next turn →' }).click();
    expectMatrix(await drawnMatrix(page), reference([30, 0, 0], 'ZXZ'));
    await page.getByRole('button', { name: 'Next turn →' }).click();
    expectMatrix(await drawnMatrix(page), reference([30, 50, 0], 'ZXZ'));
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('step=2');
    await expect(page.locator('.scene-label.turn-axis-label')).toContainText('turn 3: ψ about z″');
    await page.getByRole('button', { name: 'Next turn →' }).click();
    expectMatrix(await drawnMatrix(page), reference([30, 50, 70], 'ZXZ'));
  });

  test('changing the order mid-walk keeps the turns shown one by one', async ({ page }) => {
    await openLesson(page, 'euler-matrices', { query: 'step=1' });
    await page.getByLabel('Order of the three turns').selectOption('XYZ');
    await expect(page.locator('.scene-label.turn-axis-label')).toContainText('turn 2: β about y′');
  });

  test('playing the three turns ends on the whole rotation, at once under reduced motion too', async ({
    browser,
  }) => {
    const context = await browser.newContext({ reducedMotion: 'reduce' });
    const page = await context.newPage();
    await openLesson(page, 'euler-matrices', { query: 'phi=30&theta2=50&psi=70' });
    await page.getByRole('button', { name: '▶ Play the three turns' }).click();
    await expect(page.locator('.euler-turns .stepper-count')).toHaveText('Turns made: 1 of 3');
    await expect(page.locator('.euler-turns .stepper-count')).toHaveText('Turns made: 3 of 3', {
      timeout: 5000,
    });
    expectMatrix(await drawnMatrix(page), reference([30, 50, 70], 'ZXZ'));
    await context.close();
  });

  test('swapping the first two turns shows both matrices, their difference and a second airplane', async ({
    page,
  }) => {
    await openLesson(page, 'euler-matrices', { query: 'phi=30&theta2=50&psi=70' });
    await page.getByRole('button', { name: 'Swap the first two turns' }).click();
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('swap=1');
    const order = page.locator('[data-eq="order"]');
    await expect(order.locator('.eqp-check')).toContainText('✓ holds');
    await expect(order).toContainText('away from where it was');
    await expect(page.locator('.scene-label.ghost-plane-label')).toContainText(
      'first two turns swapped',
    );
  });

  test('moving the §3.1 θ turns a ghost airplane by R_z(θ), and another matrix can be picked', async ({
    page,
  }) => {
    await openLesson(page, 'euler-matrices');
    const label = page.locator('.scene-label.ghost-plane-label', { hasText: 'R' });
    await expect(label).toBeHidden();
    const slider = page.getByRole('slider', { name: 'θ, the angle of each one-axis matrix' });
    await slider.focus();
    await page.keyboard.press('ArrowRight');
    await expect(label).toHaveText('Rz(θ), θ = 31°');
    await page.getByLabel('Ghost in the figure').selectOption('x');
    await expect(label).toHaveText('Rx(θ), θ = 31°');
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('focus=x');
  });

  test('a typed matrix or quaternion sets the angles, and one that is not a rotation says why', async ({
    page,
  }) => {
    await openLesson(page, 'euler-matrices', { query: 'seq=XYZ' });
    await page.getByText('Type a rotation matrix or a quaternion').click();
    const field = page.getByLabel('Matrix (9 numbers, row by row) or quaternion (w, x, y, z)');
    await field.fill('0 -1 0, 1 0 0, 0 0 1');
    await field.press('Enter');
    expectMatrix(await drawnMatrix(page), [0, -1, 0, 1, 0, 0, 0, 0, 1], 1e-6);
    await expect(page.locator('.euler-typed-note')).toContainText('γ = 90°');
    await field.fill('1 0 0, 0 1 0, 0 0 -1');
    await field.press('Enter');
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    await expect(page.locator('.control-rotation .control-error')).toContainText('det R = −1.000');
    // The airplane keeps the last rotation that was one.
    expectMatrix(await drawnMatrix(page), [0, -1, 0, 1, 0, 0, 0, 0, 1], 1e-6);
    await field.fill('0.7071, 0, 0.7071, 0');
    await field.press('Enter');
    await expect(field).not.toHaveAttribute('aria-invalid', 'true');
    await expect(page.locator('.euler-typed-note')).toContainText('gimbal lock');
    await expect(page.locator('body')).not.toContainText('NaN');
  });

  test('§3.3’s table links go to their live panel on the page and keep the angles', async ({
    page,
  }) => {
    await openLesson(page, 'euler-matrices', { query: 'phi=11&theta2=22&psi=33' });
    await page.getByRole('link', { name: 'R Rᵀ = I, live' }).click();
    await expect(page.locator('[data-eq="s33-inverse"]')).toBeFocused();
    expectMatrix(await drawnMatrix(page), reference([11, 22, 33], 'ZXZ'));
  });
});

test.describe('lesson gimbal', () => {
  test('a link with yaw and no order opens in ZYX with a note, and one mixing the names says what it left unread', async ({
    page,
  }) => {
    await openLesson(page, 'gimbal', { query: 'yaw=30&pitch=-10' });
    const note = page.locator('.gimbal-link-note');
    await expect(note).toHaveText(/^Read as the aircraft’s order ZYX/);
    const yaw = page.getByRole('slider', { name: /ψ: outer ring/ });
    await expect(yaw).toHaveValue('30');
    await expect(page.getByRole('slider', { name: /θ: middle ring/ })).toHaveValue('-10');
    await yaw.focus();
    await page.keyboard.press('ArrowRight');
    await expect(note).toHaveCount(0);
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('order=ZYX');

    await page.goto('about:blank');
    await openLesson(page, 'gimbal', { query: 'order=XYZ&yaw=30' });
    await expect(page.locator('.gimbal-link-note')).toHaveText(
      'This link’s yaw is not read: in XYZ the rings are alpha, beta, gamma (add order=ZYX for yaw, pitch, roll).',
    );
    await expect(page.getByRole('slider', { name: /α: outer ring/ })).toHaveValue('20');
  });

  test('locked at β = 90°: two degrees of freedom, the status names α and γ, the margin is stated', async ({
    page,
  }) => {
    await openLesson(page, 'gimbal', { query: 'beta=90' });
    const meter = page.locator('.lock-meter');
    await expect(meter.locator('.lock-meter-freedom strong')).toHaveText('2');
    await expect(meter).toContainText('α (the red outer ring) and γ (the blue inner ring)');
    await expect(meter).toContainText('within 0.5° of β = ±90°');
    await page.getByRole('slider', { name: /β: middle ring/ }).focus();
    await page.keyboard.press('ArrowLeft');
    await expect(meter.locator('.lock-meter-freedom strong')).toHaveText('3');
  });

  test('under reduced motion the lost-axis demo steps once there and back, then stops', async ({
    browser,
  }) => {
    const context = await browser.newContext({ reducedMotion: 'reduce' });
    const page = await context.newPage();
    await openLesson(page, 'gimbal', { query: 'beta=80' });
    const demo = page.getByRole('button', { name: 'Turn about the lost axis' });
    await demo.click();
    await expect(demo).toHaveAttribute('aria-pressed', 'true');
    await expect(demo).toHaveAttribute('aria-pressed', 'false', { timeout: 8000 });
    await context.close();
  });

  test('draws the airplane in the gimbal as R_x(α) R_y(β) R_z(γ), scipy “XYZ”', async ({
    page,
  }) => {
    await openLesson(page, 'gimbal', { query: 'alpha=20&beta=30&gamma=40' });
    expectMatrix(await drawnMatrix(page), reference([20, 30, 40], 'XYZ'));
  });

  test('the aircraft order rebuilds the rings as yaw, pitch, roll and keeps the airplane where it was', async ({
    page,
  }) => {
    await openLesson(page, 'gimbal', { query: 'alpha=20&beta=30&gamma=40' });
    const before = await drawnMatrix(page);
    await page.getByLabel('Convention (the outer ring is the first turn)').selectOption('ZYX');
    await expect(page.getByRole('slider', { name: /ψ: outer ring about z \(yaw\)/ })).toBeVisible();
    await expect(
      page.getByRole('slider', { name: /θ: middle ring about y′ \(pitch\)/ }),
    ).toBeVisible();
    await expect(
      page.getByRole('slider', { name: /φ: inner ring about x″ \(roll\)/ }),
    ).toBeVisible();
    await expect(page.locator('[data-eq="key-r"]')).toContainText('ψ');
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('order=ZYX');
    const hash = await page.evaluate(() => location.hash);
    expect(hash).toMatch(/yaw=/);
    expect(hash).not.toMatch(/alpha=/);
    // The same airplane, now held by rings in the other order.
    expectMatrix(await drawnMatrix(page), before, 2e-4);
    const params = new URLSearchParams(hash.split('?')[1]);
    const angles = ['yaw', 'pitch', 'roll'].map((k) => Number(params.get(k) ?? 'NaN'));
    expectMatrix(before, reference(angles, 'ZYX'), 2e-4);
  });

  test('in the aircraft order the gimbal locks at θ = 90°, where ψ and φ turn about one axis', async ({
    page,
  }) => {
    await openLesson(page, 'gimbal', { query: 'order=ZYX&yaw=20&pitch=90&roll=30' });
    expectMatrix(await drawnMatrix(page), reference([20, 90, 30], 'ZYX'));
    const meter = page.locator('.lock-meter');
    await expect(meter.locator('.lock-meter-freedom strong')).toHaveText('2');
    await expect(meter).toContainText('ψ (the red outer ring) and φ (the blue inner ring)');
    await expect(meter).toContainText('within 0.5° of θ = ±90°');
    await expect(page.getByRole('button', { name: 'Lock: θ = 90°' })).toHaveAttribute(
      'aria-pressed',
      'true',
    );
  });

  test('at β = 90° turning α or γ by the same amount does the same thing', async ({ page }) => {
    await openLesson(page, 'gimbal', { query: 'alpha=20&beta=90&gamma=30' });
    const start = await drawnMatrix(page);
    const [alpha, , gamma] = await page.locator('.lesson-controls input[type="range"]').all();
    await alpha!.focus();
    for (let i = 0; i < 10; i += 1) await page.keyboard.press('ArrowRight');
    await expect(alpha!).toHaveValue('30');
    const afterAlpha = await drawnMatrix(page);
    await gamma!.focus();
    for (let i = 0; i < 10; i += 1) await page.keyboard.press('ArrowLeft');
    await expect(gamma!).toHaveValue('20');
    // +10° on α then −10° on γ: the airplane is back where it started, because only α + γ counts.
    expectMatrix(await drawnMatrix(page), start, 1e-6);
    // …while the +10° on α alone did move it.
    expect(Math.max(...afterAlpha.map((v, i) => Math.abs(v - start[i]!)))).toBeGreaterThan(0.05);
  });

  test('the lock button sets β = 90° and the meter reads locked; unlocking restores β', async ({
    page,
  }) => {
    await openLesson(page, 'gimbal', { query: 'alpha=20&beta=30&gamma=40' });
    const meter = page.getByRole('meter', { name: 'Distance from gimbal lock' });
    const reading = async () => Number(await meter.getAttribute('aria-valuenow'));
    // The canvas covers the bar's inside, and the share of it filled is read from its pixels.
    const [bar, canvas] = await Promise.all([
      meter.evaluate((m) => [m.clientWidth, m.clientHeight]),
      meter.locator('canvas').evaluate((c) => [c.clientWidth, c.clientHeight]),
    ]);
    expect(canvas).toEqual(bar);
    expect(bar[0]).toBeGreaterThan(100);
    const filled = () =>
      meter.locator('canvas').evaluate((canvas: HTMLCanvasElement) => {
        const row = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, 1).data;
        let n = 0;
        for (let i = 3; i < row.length; i += 4) if (row[i]! > 0) n += 1;
        return n / canvas.width;
      });
    expect(await reading()).toBeCloseTo(60, 9);
    await expect(meter).toHaveAttribute('aria-valuetext', '60°');
    expect(await filled()).toBeCloseTo(60 / 90, 2);
    const lock = page.getByRole('button', { name: 'Lock: β = 90°' });
    await lock.click();
    await expect(lock).toHaveAttribute('aria-pressed', 'true');
    await expect(page.locator('.lock-meter')).toHaveAttribute('data-state', 'locked');
    await expect(page.locator('.lock-meter-text')).toContainText('Locked');
    expect(await reading()).toBeLessThan(1e-6);
    expect(await filled()).toBe(0);
    await expect(page.locator('[data-eq="s41-lock"] .eqp-notes')).toContainText(
      'only α + γ changes',
    );
    await lock.click();
    await expect(page.locator('.lesson-controls input[type="range"]').nth(1)).toHaveValue('30');
  });

  test('the lost-axis demo turns the airplane and swings the rings, and pauses', async ({
    page,
  }) => {
    await openLesson(page, 'gimbal', { query: 'alpha=20&beta=85&gamma=30' });
    const demo = page.getByRole('button', { name: 'Turn about the lost axis' });
    await demo.click();
    await expect(demo).toHaveAttribute('aria-pressed', 'true');
    await expect(page.locator('.lock-meter-text')).toContainText('swung');
    const alpha = page.locator('.lesson-controls input[type="range"]').first();
    await expect.poll(() => alpha.inputValue(), { timeout: 5000 }).not.toBe('20');
    await demo.click();
    await expect(demo).toHaveAttribute('aria-pressed', 'false');
    const paused = await alpha.inputValue();
    await page.waitForTimeout(400);
    await expect(alpha).toHaveValue(paused);
  });

  test('at the lock the demo swings the rings at their motors’ speed instead of jumping', async ({
    page,
  }) => {
    await openLesson(page, 'gimbal', { query: 'alpha=20&beta=90&gamma=30' });
    const alpha = page.locator('.lesson-controls input[type="range"]').first();
    await page.getByRole('button', { name: 'Turn about the lost axis' }).click();
    await expect(page.locator('.lock-meter-text')).toContainText('as fast as their motors can');
    // Sampled every 100 ms, α moves by at most 240°/s · 0.1 s (plus a frame), never 90° at once.
    let last = Number(await alpha.inputValue());
    let biggest = 0;
    for (let i = 0; i < 8; i += 1) {
      await page.waitForTimeout(100);
      const now = Number(await alpha.inputValue());
      const step = Math.abs(((now - last + 540) % 360) - 180);
      biggest = Math.max(biggest, step);
      last = now;
    }
    expect(biggest).toBeGreaterThan(0);
    expect(biggest).toBeLessThan(60);
  });

  test('does not start the demo by itself under reduced motion', async ({ browser }) => {
    const context = await browser.newContext({ reducedMotion: 'reduce' });
    const page = await context.newPage();
    await openLesson(page, 'gimbal');
    await expect(page.getByRole('button', { name: 'Turn about the lost axis' })).toHaveAttribute(
      'aria-pressed',
      'false',
    );
    // From the first frame on (its shaders take a software renderer a while to compile).
    await page.locator('.lesson-figure .stage[data-frames]').waitFor();
    await page.waitForTimeout(500);
    const frames = await page.locator('.lesson-figure .stage').getAttribute('data-frames');
    await page.waitForTimeout(500);
    await expect(page.locator('.lesson-figure .stage')).toHaveAttribute('data-frames', frames!);
    await context.close();
  });
});

test.describe('errata deep links into §3 and §4.1', () => {
  const entries = ERRATA.filter(
    (e) => e.link.lesson === 'euler-matrices' || e.link.lesson === 'gimbal',
  );
  for (const entry of entries) {
    test(`${entry.id} opens ${entry.link.lesson} on its case with no ignored settings`, async ({
      page,
    }) => {
      const hash = deepLink(entry.link);
      await page.goto(`./${hash}`);
      await expect(page.locator(`article[data-lesson="${entry.link.lesson}"]`)).toHaveAttribute(
        'data-ready',
        'true',
      );
      await expect(page.locator('.notice-url')).toHaveCount(0);
      const panel = page.locator(`.lesson-text [data-eq="${entry.link.equation}"]`);
      await expect(panel).toBeVisible();
      await expect(panel).toBeInViewport();
      await expect(panel.locator('.eqp-check')).toContainText(
        entry.link.printed ? '✗ fails' : '✓ holds',
      );
    });
  }
});

test('the §3 and §4.1 lessons have no serious accessibility violations in their locked or printed states', async ({
  page,
}) => {
  await openLesson(page, 'gimbal', { query: 'beta=90&eq=s41-lock&printed=1' });
  expect(await seriousA11yViolations(page)).toEqual([]);
  await openLesson(page, 'euler-matrices', { query: 'theta=30&neg=1&eq=s31-rz&printed=1' });
  expect(await seriousA11yViolations(page)).toEqual([]);
});

test.describe('gimbal: quaternion mode and presets', () => {
  test('flies through the lock by quaternion while the read-back angles jump, and the link keeps the mode', async ({
    page,
  }) => {
    await openLesson(page, 'gimbal', { query: 'alpha=17&beta=-80&gamma=11' });
    await page.getByRole('button', { name: 'Fly by quaternion' }).click();
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('fly=1');
    const up = page.getByRole('button', { name: 'Pitch up (W)' });
    const before = await drawnMatrix(page);
    // Two 5° steps carry the nose from 80° up past the vertical.
    await up.click();
    await up.click();
    await up.focus();
    await page.keyboard.press('w');
    const after = await drawnMatrix(page);
    // The nose (first column) has turned 15°. (The rings, and so the drawing, keep the angles to
    // the link's 0.01°, which near the lock moves the drawn nose by a few thousandths of a degree.)
    const noseBefore = [before[0]!, before[3]!, before[6]!];
    const noseAfter = [after[0]!, after[3]!, after[6]!];
    const cos = noseBefore.reduce((s, v, i) => s + v * noseAfter[i]!, 0);
    expect(Math.acos(Math.min(1, cos)) / DEG).toBeCloseTo(15, 1);
    // Shown in place of the angles (the hidden text stays in the page, so visibility is asserted).
    await expect(page.locator('.gimbal-readback').getByText('The rings jumped')).toBeVisible();
    await expect(page.locator('.gimbal-readback').getByText(/^Read back from q:/)).toBeHidden();
    await expect(page.locator('body')).not.toContainText('NaN');
  });

  test('a preset plays to its attitude: the vertical climb ends locked', async ({ page }) => {
    await openLesson(page, 'gimbal');
    await page.getByRole('button', { name: 'Vertical climb (the lock)' }).click();
    await expect(page.locator('.lock-meter-freedom strong')).toHaveText('2', { timeout: 5000 });
    expectMatrix(await drawnMatrix(page), reference([0, -90, 0], 'XYZ'), 1e-6);
  });
});
