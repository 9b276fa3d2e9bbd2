/**
 * The slerp lesson in Chromium: play/pause, the t slider, the shortest-path switch on the long arc,
 * degenerate keys, the MATLAB listing's iteration control, active switch and run, and the copy
 * buttons.
 */
import type { Locator, Page } from '@playwright/test';
import { expect, openLesson, settledHash, test } from './fixtures';

/** Sets a range input as a drag would, without moving the focus. */
async function setSlider(slider: Locator, value: number): Promise<void> {
  await slider.evaluate((el, v) => {
    const input = el as HTMLInputElement;
    input.value = String(v);
    input.dispatchEvent(new Event('input', { bubbles: true }));
  }, value);
}

const setRange = (page: Page, testid: string, value: number): Promise<void> =>
  setSlider(page.getByTestId(testid), value);

const tValue = (page: Page) =>
  page.getByTestId('slerp-t').evaluate((el) => Number((el as HTMLInputElement).value));

test.describe('slerp lesson', () => {
  test('play moves t forward and pause stops it where it is, and the URL keeps t', async ({
    page,
  }) => {
    await openLesson(page, 'slerp', { query: 't=0.1' });
    const play = page.getByTestId('slerp-play');
    await expect(play).toHaveAttribute('aria-pressed', 'false');
    const before = await tValue(page);
    await play.click();
    await expect(play).toHaveAttribute('aria-pressed', 'true');
    await expect.poll(() => tValue(page)).toBeGreaterThan(before + 0.05);
    await play.click();
    await expect(play).toHaveAttribute('aria-pressed', 'false');
    const paused = await tValue(page);
    await page.waitForTimeout(400);
    expect(await tValue(page)).toBe(paused);
    const hash = await settledHash(page);
    expect(Number(new URLSearchParams(hash.split('?')[1]).get('t'))).toBeCloseTo(paused, 3);
  });

  test('the t slider moves the chart cursor and updates the Eq 5 panel and the lerp norm', async ({
    page,
  }) => {
    await openLesson(page, 'slerp');
    const cursor = page.locator('.slerp-chart-cursor');
    const cursorX = async () => Number(await cursor.getAttribute('x1'));
    const x0 = await cursorX();
    await setRange(page, 'slerp-t', 0.5);
    // Below the fold, the chart and the readout catch up once the slider rests.
    await expect.poll(cursorX).toBeGreaterThan(x0);
    await expect(page.locator('.slerp-readout')).toContainText('t = 0.500');
    await expect(page.locator('[data-eq="eq5"]')).toContainText('0.500');
    // Raw lerp's norm dips below 1 in the middle, and the text shows it live.
    const text = await page.locator('[data-live="lerp-now"]').textContent();
    const norm = Number(/\|q\| = ([\d.]+)/.exec(text ?? '')![1]);
    expect(norm).toBeLessThan(0.95);
    expect(norm).toBeGreaterThan(0.5);
  });

  test('a chart on screen moves its cursor with every step of t, not only when the slider rests', async ({
    page,
  }) => {
    await openLesson(page, 'slerp');
    const chart = page.locator('.slerp-chart');
    await chart.scrollIntoViewIfNeeded();
    // Two frames: the visibility observer has answered by then.
    await page.evaluate(
      () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))),
    );
    for (const t of [0.2, 0.8]) {
      // Set and read in one task: nothing here waits for the slider to rest.
      const now = await page.getByTestId('slerp-t').evaluate((el, v) => {
        const input = el as HTMLInputElement;
        input.value = String(v);
        input.dispatchEvent(new Event('input', { bubbles: true }));
        return Number(document.querySelector('.slerp-chart-cursor')!.getAttribute('x1'));
      }, t);
      // The plot spans x = 54 to 346 in the chart's viewBox.
      expect(now).toBeCloseTo(54 + 292 * t, 1);
    }
  });

  test('the long-arc preset turns the shortest path off and shows the 250° arc; switching it on takes the 110° way', async ({
    page,
  }) => {
    await openLesson(page, 'slerp');
    await page.locator('[data-preset="long-arc"]').click();
    const shortest = page.getByTestId('slerp-shortest');
    await expect(shortest).toHaveAttribute('aria-pressed', 'false');
    const status = page.getByTestId('slerp-arc-status');
    await expect(status).toContainText('long arc, 250°');
    await expect(status).toHaveAttribute('data-long', 'true');
    await expect(page.locator('.slerp-swept-label')).toHaveText('250° the long way');
    await expect(page.locator('.slerp-swept-label')).toBeVisible();
    // The chart's y axis reaches past 180° for the long arc, and its slerp line ends at 250°.
    await expect(page.locator('.slerp-chart-grid text', { hasText: '270°' })).toHaveCount(1);
    const chartTitle = page.locator('.slerp-chart-svg > title');
    await expect(chartTitle).toContainText('slerp ends at 250°');
    const hash = await settledHash(page);
    expect(hash).toContain('short=0');

    await shortest.click();
    await expect(shortest).toHaveAttribute('aria-pressed', 'true');
    await expect(status).toContainText('turns 110°');
    await expect(status).toHaveAttribute('data-long', 'false');
    await expect(page.locator('.slerp-swept-label')).toBeHidden();
    await expect(chartTitle).toContainText('slerp ends at 110°');
  });

  test('flipping q1 to −q1 keeps the orientation but fixes the literal long arc', async ({
    page,
  }) => {
    await openLesson(page, 'slerp');
    await page.locator('[data-preset="long-arc"]').click();
    await expect(page.getByTestId('slerp-arc-status')).toContainText('long arc');
    await page.getByTestId('slerp-flip').click();
    await expect(page.getByTestId('slerp-arc-status')).toContainText('≥ 0');
    await expect(page.getByTestId('slerp-arc-status')).toContainText('110°');
  });

  test('a key axis that is not three numbers says which part is wrong and keeps the key', async ({
    page,
  }) => {
    await openLesson(page, 'slerp', { query: 'q1=0,1,0,0' });
    await page.locator('.slerp-keys summary').click();
    const axis = page.getByLabel('q₁ axis');
    await axis.fill('abc');
    const error = page.locator('.control-axis .control-error:visible');
    await expect(error).toHaveText(
      '“abc” is not a number. Use digits, a point and a minus sign, like −0.5. Still using 1, 0, 0.',
    );
    await expect(axis).toHaveAttribute('aria-invalid', 'true');
    // The field keeps the text and its message while the lesson redraws the keys' editors
    // around it (q₀'s angle moves with the focus still here).
    await setSlider(page.getByRole('slider', { name: 'q₀ angle', exact: true }), 60);
    await expect(axis).toBeFocused();
    await expect(axis).toHaveValue('abc');
    await expect(error).toBeVisible();
    expect(new URLSearchParams((await settledHash(page)).split('?')[1]).get('q1')).toBe('0,1,0,0');
    await axis.fill('0, 0, 1');
    await expect(error).toHaveCount(0);
    await expect(axis).not.toHaveAttribute('aria-invalid', 'true');
  });

  test('a typed key of any non-zero size is taken as its direction, and zero is refused with the fix', async ({
    page,
  }) => {
    await openLesson(page, 'slerp');
    await page.locator('.slerp-keys summary').click();
    const field = page.getByTestId('slerp-q0');
    const error = page.locator('.control-quat .control-error:visible');
    await field.fill('1e-300 + 0i + 0j + 0k');
    await expect(field).not.toHaveAttribute('aria-invalid', 'true');
    await expect(error).toHaveCount(0);
    expect(new URLSearchParams((await settledHash(page)).split('?')[1]).get('q0')).toBe('1,0,0,0');
    await field.fill('0');
    await expect(error).toContainText('A rotation needs a non-zero quaternion');
    await expect(error).toContainText('Make one part non-zero');
    expect(new URLSearchParams((await settledHash(page)).split('?')[1]).get('q0')).toBe('1,0,0,0');
  });

  test('near-equal and opposite keys show no NaN anywhere and explain the stable form', async ({
    page,
  }) => {
    await openLesson(page, 'slerp');
    for (const preset of ['near-equal', 'opposite']) {
      for (const shortestOn of [true, false]) {
        await page.locator(`[data-preset="${preset}"]`).click();
        const shortest = page.getByTestId('slerp-shortest');
        if ((await shortest.getAttribute('aria-pressed')) !== String(shortestOn))
          await shortest.click();
        await setRange(page, 'slerp-t', 0.5);
        const body = await page.locator('article[data-lesson="slerp"]').innerText();
        expect(body).not.toMatch(/NaN|Infinity/);
      }
    }
    await page.locator('[data-preset="near-equal"]').click();
    await expect(page.locator('[data-live="degenerate-text"]')).toContainText('atan2');
    await page.locator('[data-preset="opposite"]').click();
    await expect(page.locator('[data-live="degenerate-text"]')).toContainText('q₁ = −q₀');
  });

  test('the trail toggles hide and show a method in the chart, and the URL remembers them', async ({
    page,
  }) => {
    await openLesson(page, 'slerp');
    const euler = page.locator('.slerp-method-toggle[data-method="euler"]');
    await euler.click();
    await expect(euler).toHaveAttribute('aria-pressed', 'false');
    await expect(page.locator('.line-euler')).toBeHidden();
    const hash = await settledHash(page);
    expect(decodeURIComponent(hash)).toContain('show=slerp,nlerp,lerp');
    await euler.click();
    await expect(page.locator('.line-euler')).toBeVisible();
  });

  test('the iteration control redraws every vector of the loop: 2 iterations draw the 3 vectors of Figure 6', async ({
    page,
  }) => {
    await openLesson(page, 'slerp');
    const plot = page.locator('.slerp-matlab-svg');
    await expect(plot).toHaveAttribute('data-vectors', '101');
    await setRange(page, 'matlab-iterations', 2);
    await expect(plot).toHaveAttribute('data-vectors', '3');
    await expect(page.locator('.slerp-line[data-line="1"]')).toHaveText('iterations = 2;');
    await expect(page.locator('.slerp-matlab-caption')).toContainText(
      '2 iterations draw 3 vectors',
    );
    await expect(page.locator('.slerp-matlab-output')).toContainText('−1.0000    0.5000    1.0000');
    expect(await settledHash(page)).toContain('n=2');
    await setRange(page, 'matlab-iterations', 37);
    await expect(plot).toHaveAttribute('data-vectors', '38');
  });

  test('the active switch turns the loop the other way, ending at (1, 0.5, −1)', async ({
    page,
  }) => {
    await openLesson(page, 'slerp');
    await page.getByTestId('matlab-active').click();
    await expect(page.getByTestId('matlab-active')).toHaveAttribute('aria-pressed', 'true');
    await expect(page.locator('.slerp-matlab-output')).toContainText('1.0000    0.5000   −1.0000');
    await expect(page.locator('.slerp-line[data-line="14"]')).toContainText('quatconj(qi)');
  });

  test('running the listing highlights the executing line and ends on rotate3d', async ({
    page,
  }) => {
    await openLesson(page, 'slerp', { query: 'n=5' });
    await page.getByTestId('matlab-run').click();
    const current = page.locator('.slerp-line.is-current');
    await expect(current).toHaveCount(1);
    await expect(current).toHaveAttribute('aria-current', 'step');
    await expect(page.getByTestId('matlab-run')).toHaveAttribute('aria-pressed', 'false', {
      timeout: 8000,
    });
    await expect(current).toContainText('rotate3d');
    // Stepping back to the first statement shows no vectors yet.
    await setRange(page, 'matlab-step', 0);
    await expect(page.locator('.slerp-matlab-svg')).toHaveAttribute('data-vectors', '0');
    await expect(current).toContainText('v = [1 .5 1]');
  });

  test('the copy buttons put runnable MATLAB and NumPy code with the current keys and loop on the clipboard', async ({
    page,
    context,
  }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await openLesson(page, 'slerp', { query: 'n=7&q1=0,0,1,0' });
    await page.getByTestId('copy-matlab').click();
    await expect(page.locator('.slerp-copy-status')).toContainText('MATLAB');
    const matlab = await page.evaluate(() => navigator.clipboard.readText());
    expect(matlab).toContain('iterations = 7;');
    expect(matlab).toContain("qi = quatinterp(pn,qn,1/iterations,'slerp');");
    expect(matlab).toContain('q1 = quatnormalize([0 0 1 0]);');
    expect(matlab).toContain('r = quatrotate(qi, r);');
    await page.getByTestId('copy-python').click();
    await expect(page.locator('.slerp-copy-status')).toContainText('NumPy/SciPy');
    const python = await page.evaluate(() => navigator.clipboard.readText());
    expect(python).toContain('import numpy as np');
    expect(python).toContain('iterations = 7');
    expect(python).toContain('q1 = quatnormalize([0, 0, 1, 0])');
  });

  test('"Show the exported code" shows the MATLAB export for the loop on screen before any copy', async ({
    page,
  }) => {
    await openLesson(page, 'slerp', { query: 'n=5' });
    await page.locator('.slerp-export-details summary').click();
    const code = page.locator('.slerp-export-code');
    await expect(code).toContainText('iterations = 5;');
    await expect(code).toContainText('quatrotate');
  });
});
