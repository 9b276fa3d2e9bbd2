/**
 * Every slider has a number field for an exact value, and arrow keys that move it by a step a
 * person can use; what a slider shows is the value the lesson computes with.
 */
import { expect, openLesson, settledHash, test } from './fixtures';

const param = async (page: Parameters<typeof settledHash>[0], key: string) =>
  new URLSearchParams((await settledHash(page)).split('?')[1] ?? '').get(key);

test('typing 89.9 into gimbal’s pitch field sets β = 89.9°, 0.1° from lock', async ({ page }) => {
  await openLesson(page, 'gimbal');
  const field = page.getByRole('textbox', {
    name: 'β: middle ring about y′ (pitch) (exact value)',
  });
  await field.fill('89.9');
  await field.press('Enter');
  expect(await param(page, 'beta')).toBe('89.9');
  await expect(page.locator('.lock-meter-value')).toHaveText('0.1°');
  await expect(
    page.locator('.control-slider', { has: field }).locator('.control-value'),
  ).toContainText('89.9°');
  await expect(field).toHaveValue('89.9');
});

test('a word or an out-of-range number in a slider’s field gets a message there and changes nothing', async ({
  page,
}) => {
  await openLesson(page, 'gimbal');
  const field = page.getByRole('textbox', {
    name: 'β: middle ring about y′ (pitch) (exact value)',
  });
  await field.fill('abc');
  await field.press('Enter');
  await expect(field).toHaveAttribute('aria-invalid', 'true');
  const message = page.locator('.control-slider', { has: field }).getByRole('alert');
  await expect(message).toHaveText('“abc” is not a number: type a number from −180 to 180.');
  await field.fill('200');
  await field.press('Enter');
  await expect(message).toHaveText('200 is outside the slider: type a number from −180 to 180.');
  // Longer than the URL's rest delay (250 ms): nothing was written, the link is still bare.
  await page.waitForTimeout(400);
  expect(await page.evaluate(() => location.hash)).toBe('#/gimbal');
  await expect(page.locator('.lesson-text')).not.toContainText('NaN');
  // Escape puts the value in use back, and the message goes.
  await field.press('Escape');
  await expect(field).toHaveValue('30');
  await expect(message).toBeHidden();
});

test('slerp’s t moves 0.01 a key press, and 0.001 with Shift', async ({ page }) => {
  await openLesson(page, 'slerp', { query: 't=0.35' });
  const t = page.getByTestId('slerp-t');
  await t.focus();
  await t.press('ArrowRight');
  expect(await param(page, 't')).toBe('0.36');
  await t.press('Shift+ArrowRight');
  expect(await param(page, 't')).toBe('0.361');
  await t.press('ArrowLeft');
  await t.press('ArrowLeft');
  expect(await param(page, 't')).toBe('0.341');
  await expect(page.locator('.slerp-t .control-number')).toHaveValue('0.341');
});

test('a slider that another control moves shows its value at once, and its field catches up when the input pauses', async ({
  page,
}) => {
  await openLesson(page, 'gimbal', { query: 'fly=1' });
  const gamma = page.locator('.control-slider', {
    has: page.getByRole('slider', { name: /γ: inner ring/ }),
  });
  const field = gamma.getByRole('textbox');
  const before = await field.inputValue();
  // Three flight steps in a row, faster than the field's pause: the readout and the thumb follow
  // each one; the field is written once, after the last.
  const pitchUp = page.getByRole('button', { name: 'Pitch up (W)' });
  const [during, after] = await page.evaluate(async () => {
    const button = [...document.querySelectorAll('button')].find(
      (b) => b.textContent?.trim() === 'Pitch up (W)',
    )!;
    const slider = [...document.querySelectorAll<HTMLElement>('.control-slider')].find((c) =>
      /γ: inner ring/.test(c.textContent ?? ''),
    )!;
    const read = () => ({
      readout: slider.querySelector('.control-value')!.textContent,
      range: slider.querySelector<HTMLInputElement>('input[type="range"]')!.value,
      field: slider.querySelector<HTMLInputElement>('.control-number')!.value,
    });
    for (let i = 0; i < 3; i += 1) {
      button.click();
      await new Promise((resolve) => setTimeout(resolve, 60));
    }
    const during = read();
    await new Promise((resolve) => setTimeout(resolve, 400));
    return [during, read()];
  });
  await expect(pitchUp).toBeVisible();
  // The readout already says the new angle; the field still has the old one, then the new.
  expect(during.field).toBe(before);
  expect(after.field).not.toBe(before);
  const number = (text: string | null) => Number.parseFloat(text!.replace('−', '-'));
  expect(Math.abs(number(during.readout) - number(after.field))).toBeLessThan(0.06);
  expect(after.readout).toBe(during.readout);
});
