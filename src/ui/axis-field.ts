/**
 * A labelled text field for an axis `x, y, z` (commas or spaces). Bad input shows a message under
 * the field (`aria-invalid`, `aria-describedby`) and keeps the last valid axis: the lesson never
 * sees NaN or the zero vector. Shared by the lessons that take an axis (§3's β, the slerp keys), so
 * the same typo gets the same message everywhere.
 */
import type { Vec3 } from '../math';
import { createTextField } from './text-field';

export interface AxisField {
  readonly element: HTMLElement;
  readonly input: HTMLInputElement;
  readonly error: string | null;
  set(value: Vec3): void;
}

const RANGE = 'Keep each component between −100 and 100 (only the direction matters).';

/** Parses `0, 0, 1`, `0 0 1` or `(0, 0, 1)`; returns an axis or the message to show. */
export function parseAxis(text: string): { ok: true; value: Vec3 } | { ok: false; error: string } {
  const body = text
    .trim()
    .replace(/^[([⟨<]\s*|\s*[)\]⟩>]$/g, '')
    .replace(/\u2212/g, '-');
  if (body === '')
    return { ok: false, error: 'Type three numbers for the axis, for example 0, 0, 1.' };
  const parts = body.split(/\s*[,;]\s*|\s+/).filter((p) => p !== '');
  const numeric = (p: string) => /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(p);
  const nums = parts.map((p) => (numeric(p) ? Number(p) : Number.NaN));
  // A number too large for a double is still a number: say what range to keep to.
  const huge = parts.find((p, i) => numeric(p) && !Number.isFinite(nums[i]!));
  if (huge !== undefined) return { ok: false, error: `“${huge}” is too large. ${RANGE}` };
  // A word first: "abc" is one part, and "you typed 1" would not say what is wrong with it.
  const bad = parts.find((_, i) => !Number.isFinite(nums[i]!));
  if (bad !== undefined)
    return {
      ok: false,
      error: `“${bad}” is not a number. Use digits, a point and a minus sign, like −0.5.`,
    };
  if (parts.length !== 3) {
    return {
      ok: false,
      error: `An axis has three components; you typed ${parts.length}. Try 0, 0, 1.`,
    };
  }
  const [x, y, z] = nums as [number, number, number];
  const largest = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (largest > 100) return { ok: false, error: RANGE };
  if (x === 0 && y === 0 && z === 0) {
    return {
      ok: false,
      error:
        'The zero vector has no direction, so it cannot be an axis. Make one component non-zero.',
    };
  }
  // The axis is shown, and kept in a link, to 4 decimals: smaller, it would read back as zero.
  if (largest < 1e-4) {
    return {
      ok: false,
      error:
        'Every component is below 0.0001, which rounds to 0 in the link. Make the largest one at least 0.0001 (only the direction matters).',
    };
  }
  return { ok: true, value: { x, y, z } };
}

const show = (v: Vec3): string =>
  [v.x, v.y, v.z].map((c) => String(Number(c.toFixed(4))).replace(/^-/, '\u2212')).join(', ');

export function createAxisField(options: {
  label: string;
  value: Vec3;
  onChange: (value: Vec3) => void;
}): AxisField {
  const field = createTextField({
    kind: 'axis',
    label: options.label,
    hint: 'three numbers x, y, z; normalised for you',
  });
  const { element, input } = field;
  let last = options.value;
  const set = (value: Vec3): void => {
    last = value;
    input.value = show(value);
    field.showMessage(null);
  };
  input.addEventListener('input', () => {
    const parsed = parseAxis(input.value);
    if (parsed.ok) {
      field.showMessage(null);
      last = parsed.value;
      options.onChange(parsed.value);
    } else {
      field.showMessage(`${parsed.error} Still using ${show(last)}.`);
    }
  });
  set(options.value);
  return {
    element,
    input,
    get error() {
      return field.message;
    },
    set,
  };
}
