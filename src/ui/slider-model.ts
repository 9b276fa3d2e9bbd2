/**
 * The arithmetic of a slider with a number field beside it (./controls): how far a key press
 * moves it, how many decimals its value needs, and what a typed value means. Pure: no DOM.
 */

/** The decimals of a step such as 0.001 (3). */
export function decimalsOf(step: number): number {
  const text = String(step);
  const exp = /e-(\d+)$/.exec(text);
  if (exp) return Number(exp[1]);
  const dot = text.indexOf('.');
  return dot < 0 ? 0 : text.length - dot - 1;
}

/**
 * How far one arrow key moves a slider: its own step while a range has at most 400 of them (1°
 * on a 360° dial, 0.1 on −5…5), else a round hundredth of the range (0.01 for t in 0…1, where
 * the step is 0.001 and twenty presses used to move t by 0.02). Shift moves a tenth as far.
 */
export function keyStep(min: number, max: number, step: number, fine: boolean): number {
  const span = max - min;
  let base = step;
  if (span / step > 400) {
    const rough = span / 100;
    const power = 10 ** Math.floor(Math.log10(rough));
    const nice = [1, 2, 5, 10].map((m) => m * power).find((c) => c >= rough * 0.999) ?? rough;
    base = Math.max(step, nice);
  }
  return fine ? base / 10 : base;
}

/**
 * Decimals to show `value` with: the step's, or up to two more when the value lies between two
 * steps (a typed 89.9 on a 1° slider, an axis at 56.31°), so that what a slider says is what the
 * lesson computes with.
 */
export function displayDecimals(value: number, step: number): number {
  const base = decimalsOf(step);
  for (let d = base; d < base + 2; d++) {
    if (Math.abs(Number(value.toFixed(d)) - value) <= 1e-9 * Math.max(1, Math.abs(value))) return d;
  }
  return base + 2;
}

/** `value` moved by `delta` and rounded to a tenth of the key step, so 0.1 + 0.2 reads 0.3. */
export function stepBy(value: number, delta: number): number {
  const d = decimalsOf(Math.abs(delta)) + 1;
  return Number((value + delta).toFixed(Math.min(12, d)));
}

export type TypedValue =
  { readonly ok: true; readonly value: number } | { readonly ok: false; readonly message: string };

/**
 * What a student typed into a slider's number field: a number, perhaps with a proper minus, a
 * decimal comma or the unit after it (`89.9°`, `−0,5`). Refused, with a message that names the
 * fix: text that is not a number, and a number outside the slider's range.
 */
export function parseTyped(text: string, min: number, max: number, unit = ''): TypedValue {
  const range = `a number from ${formatBound(min)} to ${formatBound(max)}`;
  let t = text.trim().replace(/\u2212/g, '-');
  if (unit.trim() && t.endsWith(unit.trim())) t = t.slice(0, -unit.trim().length).trim();
  t = t.replace(/°$/, '').trim();
  if (/^-?\d+,\d+$/.test(t)) t = t.replace(',', '.');
  if (t === '') return { ok: false, message: `Type ${range}.` };
  const value = Number(t);
  if (!Number.isFinite(value) || !/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(t))
    return { ok: false, message: `“${text.trim()}” is not a number: type ${range}.` };
  if (value < min || value > max)
    return { ok: false, message: `${formatBound(value)} is outside the slider: type ${range}.` };
  return { ok: true, value };
}

function formatBound(x: number): string {
  return String(Number(x.toPrecision(6))).replace(/^-/, '\u2212');
}
