/**
 * Number and object formatting for TeX. Pure string functions: no DOM, no KaTeX.
 *
 * Conventions (design/UI.md "Type"):
 * - a fixed number of significant digits (3 by default);
 * - in TeX the hyphen `-` in math mode *is* typeset as a proper minus sign (−), so the TeX strings
 *   here use `-`; plain-text output ({@link formatPlain}, {@link residualText}) uses U+2212 itself;
 * - a sum never shows `+ -0.500`, it shows `- 0.500`;
 * - `-0` is never shown, and neither is float noise below {@link ZERO_BELOW}: both print as `0`;
 * - quaternions print as `a + b\mathbf{i} + c\mathbf{j} + d\mathbf{k}`, vectors and 3×3 matrices as
 *   `bmatrix`.
 */
import type { Mat3, Quat, Vec3 } from '../math';

/** Significant digits used when a caller does not ask for another count. */
export const DEFAULT_DIGITS = 3;

/**
 * Magnitudes below this print as `0`. Panel values are of order 1, so anything this small is the
 * float noise of a computation that is exactly 0 in real arithmetic (e.g. `cos(π/2)` = 6.1e-17).
 */
export const ZERO_BELOW = 1e-12;

/** The proper minus sign (U+2212) for plain text. */
export const MINUS = '\u2212';

/**
 * Magnitudes outside [1e-4, 1e4) print in scientific notation, `1.23 \times 10^{-5}`. The low end
 * is 1e-4, not 1e-3, so a matrix entry dragged through zero reads `0.000872` for a step, in line
 * with its column, rather than flipping to a wider `8.72 \times 10^{-4}` (and re-rendering the panel).
 */
const SCI_LOW = 1e-4;
const SCI_HIGH = 1e4;

function clampDigits(digits: number): number {
  return Math.min(15, Math.max(1, Math.round(digits)));
}

interface Parts {
  readonly negative: boolean;
  /** Mantissa text, always positive, e.g. `0.500`, `12.3`, `1.23`. */
  readonly mantissa: string;
  /** Power of ten for scientific notation, or null. */
  readonly exponent: number | null;
}

function parts(x: number, digits: number, zeroBelow = ZERO_BELOW): Parts | null {
  if (!Number.isFinite(x)) return null;
  const d = clampDigits(digits);
  const a = Math.abs(x);
  if (a === 0 || a < zeroBelow) return { negative: false, mantissa: '0', exponent: null };
  const text = a.toPrecision(d);
  // Decide on the rounded value: 9.9996e-5 prints 0.000100, like 1e-4 (not 1.00 × 10⁻⁴), and
  // rounding can carry into scientific notation (9999.7 -> "1.00e+4").
  const rounded = Number(text);
  if (rounded >= SCI_LOW && rounded < SCI_HIGH && !text.includes('e'))
    return { negative: x < 0, mantissa: text, exponent: null };
  const [m, e] = a.toExponential(d - 1).split('e');
  return { negative: x < 0, mantissa: m ?? '0', exponent: Number(e) };
}

/**
 * A number as TeX with `digits` significant digits: `0.500`, `-12.3`, `1.23 \times 10^{-5}`.
 * Zero, `-0` and noise below {@link ZERO_BELOW} give `0`. Non-finite input gives `\text{—}`, so that
 * a panel never shows NaN (callers should report such states through their check instead).
 */
export function num(x: number, digits = DEFAULT_DIGITS, zeroBelow = ZERO_BELOW): string {
  const p = parts(x, digits, zeroBelow);
  if (!p) return '\\text{—}';
  return (p.negative ? '-' : '') + magnitudeTex(p);
}

function magnitudeTex(p: Parts): string {
  return p.exponent === null ? p.mantissa : `${p.mantissa} \\times 10^{${p.exponent}}`;
}

/** True when `x` prints with a minus sign (so `-0` and noise are not negative). */
export function printsNegative(
  x: number,
  digits = DEFAULT_DIGITS,
  zeroBelow = ZERO_BELOW,
): boolean {
  return parts(x, digits, zeroBelow)?.negative ?? false;
}

/** The absolute value of `x` as TeX, for a caller that writes the sign itself. */
export function magnitude(x: number, digits = DEFAULT_DIGITS, zeroBelow = ZERO_BELOW): string {
  const p = parts(x, digits, zeroBelow);
  return p ? magnitudeTex(p) : '\\text{—}';
}

/**
 * A factor inside a product: negative numbers get parentheses, `(-0.500)`, so that
 * `0.300 \cdot (-0.500)` never reads as a subtraction.
 */
export function factor(x: number, digits = DEFAULT_DIGITS): string {
  return printsNegative(x, digits) ? `(${num(x, digits)})` : num(x, digits);
}

/**
 * A signed term of a sum. `first` terms keep a leading `-` only; later terms read ` + 0.500i` or
 * ` - 0.500i` (never `+ -0.500`). `unit` is TeX appended to the coefficient, e.g. `\mathbf{i}`.
 */
export function term(
  x: number,
  unit: string,
  first: boolean,
  digits = DEFAULT_DIGITS,
  zeroBelow = ZERO_BELOW,
): string {
  const neg = printsNegative(x, digits, zeroBelow);
  const body = magnitude(x, digits, zeroBelow) + unit;
  if (first) return neg ? `-${body}` : body;
  return neg ? ` - ${body}` : ` + ${body}`;
}

/**
 * The noise level for the parts of one object (a quaternion, a vector, a matrix) whose true size
 * is `scale`: below ZERO_BELOW × scale a part prints 0. The default scale is 1, the size of most
 * panel values, so a product that is 0 in real arithmetic prints 0 and not its 1e-17 of noise. A
 * caller that knows an object is tiny says so: q q* for q = 10⁻⁷(1 + i) is 2.00 × 10⁻¹⁴, a value.
 */
function zeroFor(scale: number | undefined): number {
  return scale === undefined || !(scale > 0) ? ZERO_BELOW : ZERO_BELOW * scale;
}

/** The three quaternion units as the paper typesets them (bold). */
export const UNITS = ['\\mathbf{i}', '\\mathbf{j}', '\\mathbf{k}'] as const;

/** A quaternion in the paper's Cartesian form `a + b\mathbf{i} + c\mathbf{j} + d\mathbf{k}`. */
export function quatTex(q: Quat, digits = DEFAULT_DIGITS, scale?: number): string {
  const zero = zeroFor(scale);
  return (
    term(q.w, '', true, digits, zero) +
    term(q.x, UNITS[0], false, digits, zero) +
    term(q.y, UNITS[1], false, digits, zero) +
    term(q.z, UNITS[2], false, digits, zero)
  );
}

/** A pure quaternion `x\mathbf{i} + y\mathbf{j} + z\mathbf{k}` (the paper's point in 3D). */
export function pureTex(v: Vec3, digits = DEFAULT_DIGITS, scale?: number): string {
  const zero = zeroFor(scale);
  return (
    term(v.x, UNITS[0], true, digits, zero) +
    term(v.y, UNITS[1], false, digits, zero) +
    term(v.z, UNITS[2], false, digits, zero)
  );
}

/** A quaternion wrapped in parentheses, for products: `(0.500 + 0.500\mathbf{i} + …)`. */
export function quatParen(q: Quat, digits = DEFAULT_DIGITS): string {
  return `\\left(${quatTex(q, digits)}\\right)`;
}

/** A column vector as a `bmatrix`. */
export function vecTex(v: Vec3, digits = DEFAULT_DIGITS, scale?: number): string {
  const zero = zeroFor(scale);
  return `\\begin{bmatrix} ${num(v.x, digits, zero)} \\\\ ${num(v.y, digits, zero)} \\\\ ${num(v.z, digits, zero)} \\end{bmatrix}`;
}

/** A 3×3 row-major matrix as a `bmatrix`. */
export function matTex(m: Mat3 | readonly number[], digits = DEFAULT_DIGITS): string {
  const rows: string[] = [];
  const zero = zeroFor(undefined);
  for (let r = 0; r < 3; r++) {
    const cells: string[] = [];
    for (let c = 0; c < 3; c++) cells.push(num(m[3 * r + c] ?? Number.NaN, digits, zero));
    rows.push(cells.join(' & '));
  }
  return `\\begin{bmatrix} ${rows.join(' \\\\ ')} \\end{bmatrix}`;
}

/** A 3×3 matrix of TeX cells (symbolic entries), row-major. */
export function matCells(cells: readonly string[]): string {
  const rows: string[] = [];
  for (let r = 0; r < 3; r++)
    rows.push([cells[3 * r], cells[3 * r + 1], cells[3 * r + 2]].join(' & '));
  return `\\begin{bmatrix} ${rows.join(' \\\\ ')} \\end{bmatrix}`;
}

/**
 * A number as plain text (not TeX) with the proper minus sign: `−0.500`, `1.23e−4` style is not
 * used here; scientific notation reads `1.23×10⁻⁵`.
 */
export function formatPlain(x: number, digits = DEFAULT_DIGITS): string {
  const p = parts(x, digits);
  if (!p) return '—';
  const sign = p.negative ? MINUS : '';
  if (p.exponent === null) return sign + p.mantissa;
  return `${sign}${p.mantissa}×10${superscript(p.exponent)}`;
}

const SUPERSCRIPTS: Record<string, string> = {
  '0': '⁰',
  '1': '¹',
  '2': '²',
  '3': '³',
  '4': '⁴',
  '5': '⁵',
  '6': '⁶',
  '7': '⁷',
  '8': '⁸',
  '9': '⁹',
  '-': '⁻',
};

function superscript(n: number): string {
  return String(n)
    .split('')
    .map((ch) => SUPERSCRIPTS[ch] ?? ch)
    .join('');
}

/**
 * A residual for the check line, two significant digits: `0`, `0.73`, `2.2e−16` (with the proper
 * minus in the exponent). Residuals are non-negative; exact zero prints as `0` (not hidden by
 * {@link ZERO_BELOW}: a check line reports the float noise it measured).
 */
export function residualText(r: number): string {
  if (Number.isNaN(r)) return '—';
  if (r === Infinity) return '∞';
  const a = Math.abs(r);
  if (a === 0) return '0';
  if (a >= 1e-3 && a < 1e4) {
    const text = a.toPrecision(2);
    if (!text.includes('e')) return text;
  }
  const [m, e] = a.toExponential(1).split('e');
  const exp = Number(e);
  return `${m}e${exp < 0 ? MINUS + String(-exp) : String(exp)}`;
}

/** Degrees from radians, for labels; exact multiples of π print cleanly thanks to rounding. */
export function degrees(rad: number): number {
  return (rad * 180) / Math.PI;
}

/** An angle as TeX in degrees with a radian gloss: `45.0^\circ` (design/UI.md: degrees in, radians alongside). */
export function angleTex(rad: number, digits = DEFAULT_DIGITS): string {
  const n = num(degrees(rad), digits);
  // `1.00 \times 10^{-5}^\circ` is a double superscript, which KaTeX rejects. Braces would put the
  // degree sign on the exponent's shoulder, where it reads as 10^{-5°}: bracket the number.
  // Only then, so that an ordinary angle stays a live number (ui/panel-model.ts).
  return n.includes('\\times') ? `(${n})^\\circ` : `${n}^\\circ`;
}

/**
 * A quaternion as plain text for a text field, `0.7071 + 0i − 0.7071j + 1k`: at most `decimals`
 * decimal places with trailing zeros dropped, the proper minus sign, and every unit present, so
 * that `parseQuaternion` reads it back.
 */
export function quatPlain(q: Quat, decimals = 4): string {
  const one = (x: number): string => {
    const r = Number(x.toFixed(decimals));
    return String(Math.abs(r) < ZERO_BELOW ? 0 : Math.abs(r));
  };
  const sign = (x: number): boolean => Number(x.toFixed(decimals)) < 0;
  let out = (sign(q.w) ? MINUS : '') + one(q.w);
  for (const [x, u] of [
    [q.x, 'i'],
    [q.y, 'j'],
    [q.z, 'k'],
  ] as const) {
    out += `${sign(x) ? ` ${MINUS} ` : ' + '}${one(x)}${u}`;
  }
  return out;
}
