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

/**
 * Runs in the page: presses the gimbal's "Pitch up (W)" `clicks` times, `gap` ms apart (focusing
 * γ's number field right after the last when `focus`), and reads γ's readout, range and field
 * then and again `settle` ms later.
 */
async function flightSteps({
  clicks,
  gap,
  focus,
  settle,
}: {
  clicks: number;
  gap: number;
  focus: boolean;
  settle: number;
}) {
  const button = [...document.querySelectorAll('button')].find(
    (b) => b.textContent?.trim() === 'Pitch up (W)',
  )!;
  const box = [...document.querySelectorAll<HTMLElement>('.control-slider')].find((c) =>
    /γ: inner ring/.test(c.textContent ?? ''),
  )!;
  const field = box.querySelector<HTMLInputElement>('.control-number')!;
  const read = () => ({
    readout: box.querySelector('.control-value')!.textContent,
    range: box.querySelector<HTMLInputElement>('input[type="range"]')!.value,
    field: field.value,
  });
  for (let i = 0; i < clicks; i += 1) {
    button.click();
    if (i < clicks - 1 || !focus) await new Promise((resolve) => setTimeout(resolve, gap));
  }
  if (focus) field.focus();
  const during = read();
  await new Promise((resolve) => setTimeout(resolve, settle));
  return [during, read()] as const;
}

test('a slider that another control moves shows its value at once, and its field catches up when the input pauses or is focused', async ({
  page,
}) => {
  await openLesson(page, 'gimbal', { query: 'fly=1' });
  const slider = page.locator('.control-slider', {
    has: page.getByRole('slider', { name: /γ: inner ring/ }),
  });
  const before = {
    field: await slider.getByRole('textbox').inputValue(),
    readout: await slider.locator('.control-value').textContent(),
    range: await slider.getByRole('slider').inputValue(),
  };
  // Three flight steps in a row, faster than the field's pause: the readout and the thumb follow
  // each one; the field is written once, after the last.
  const [during, after] = await page.evaluate(flightSteps, {
    clicks: 3,
    gap: 60,
    focus: false,
    settle: 400,
  });
  expect(during.range).not.toBe(before.range);
  expect(during.readout).not.toBe(before.readout);
  expect(during.field).toBe(before.field);
  expect(after.field).not.toBe(before.field);
  const number = (text: string | null) => Number.parseFloat(text!.replace('−', '-'));
  expect(Math.abs(number(during.readout) - number(after.field))).toBeLessThan(0.06);
  expect(after).toMatchObject({ readout: during.readout, range: during.range });

  // Focused before the pause is over, the field shows the value in use at once.
  const [focused] = await page.evaluate(flightSteps, { clicks: 1, gap: 0, focus: true, settle: 0 });
  expect(focused.field).not.toBe(after.field);
  expect(Math.abs(number(focused.readout) - number(focused.field))).toBeLessThan(0.06);
});
