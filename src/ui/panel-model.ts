/**
 * The DOM-free half of the equation panel, unit-tested in Node: the check line's text, and the
 * "number slots" that let a panel update a rendered equation in place when only its numbers changed.
 */
import { residualText, type Check } from '../equations';

export interface CheckLine {
  readonly status: Check['status'];
  /** Always starts with its symbol (✓, ✗ or –), so colour is never the only signal. */
  readonly text: string;
}

/** `✓ holds (|lhs − rhs| = 2.2e−16)`, `✗ fails by 0.73`, or `– does not apply: sin Ω = 0`. */
export function checkLine(check: Check): CheckLine {
  switch (check.status) {
    case 'holds':
      return { status: 'holds', text: `✓ holds (|lhs − rhs| = ${residualText(check.residual)})` };
    case 'fails':
      return { status: 'fails', text: `✗ fails by ${residualText(check.residual)}` };
    default:
      return {
        status: 'undefined',
        text: `– does not apply here${check.reason ? `: ${check.reason}` : ''}`,
      };
  }
}

/**
 * A decimal number the formatter wrote (`0.500`, `12.3`), not part of a TeX dimension (`0.5em`).
 * Symbolic digits (`x_1`, `^2`, `\tfrac{\alpha}{2}`) have no decimal point and are never matched.
 */
const NUMBER = /(?<![\w.\\])\d+\.\d+(?![\d.]|\s*(?:em|ex|pt|mu|px|cm|mm|in)\b)/g;

/** Attribute that tags a live number in KaTeX's HTML (`\htmlData{qn=3}{…}` gives `data-qn="3"`). */
export const SLOT_ATTRIBUTE = 'data-qn';

export interface PreparedTex {
  /** The TeX with every live number replaced by `#`: equal shapes differ only in their numbers. */
  readonly shape: string;
  /** The live numbers, in TeX order. */
  readonly values: readonly string[];
  /** The TeX with each live number wrapped in `\htmlData{qn=<index>}{…}`, for rendering. */
  readonly marked: string;
}

export function prepareTex(tex: string): PreparedTex {
  const values: string[] = [];
  const marked = tex.replace(NUMBER, (m) => {
    const i = values.length;
    values.push(m);
    return `\\htmlData{qn=${i}}{${m}}`;
  });
  const shape = tex.replace(NUMBER, '#');
  return { shape, values, marked };
}

/** Indices of the numbers that differ between two prepared forms of the same shape. */
export function changedSlots(previous: PreparedTex, next: PreparedTex): number[] {
  const out: number[] = [];
  for (let i = 0; i < next.values.length; i++)
    if (previous.values[i] !== next.values[i]) out.push(i);
  return out;
}
